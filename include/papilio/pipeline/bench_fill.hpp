#pragma once
// File-level orchestration of `papilio bench-fill` and `papilio tune`: read flights in any format,
// cut each to its longest fully captured stretch, and hand them to the tune stage.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/capture_io.hpp>
#include <papilio/tune/bench.hpp>
#include <papilio/tune/grid.hpp>

namespace papilio::pipeline {

// The longest run of frames where the thorax and both wings are all present; ties go to the
// earliest. Fails (bad_data) when the roles are absent or no frame is complete.
struct Stretch {
  std::size_t first_frame = 0;
  std::size_t n_frames = 0;
};
Expected<Stretch> longest_complete_stretch(const Capture& capture);

// Each flight (name, capture) cut to its longest complete stretch; a warning says so for each cut
// ("flight06.txt: 11 frames with missing markers; using frames 0-167 (168 of 179)"). Fails
// (bad_data) naming the capture's source (else its name) when the roles are absent or no frame
// is complete.
Expected<std::vector<tune::TruthFlight>> complete_flights(std::vector<tune::TruthFlight> flights,
                                                          std::vector<std::string>& warnings);

// Flight names for reports: each path's file name, or the paths as given when two file names
// coincide.
std::vector<std::string> flight_names(const std::vector<std::filesystem::path>& paths);

// Reads every path; a flight with missing samples is cut to its longest complete stretch and a
// warning says so ("flight06.txt: 11 frames with missing markers; using frames 0-167 (168 of 179)").
// Flights are named by file name, or by the path as given when two file names coincide.
// Fails as io::read_capture does, naming the file.
Expected<std::vector<tune::TruthFlight>> load_truth_flights(const std::vector<std::filesystem::path>& paths,
                                                            const io::ReadOptions& read,
                                                            std::vector<std::string>& warnings);

// What `papilio bench-fill` (and Python's papilio.bench_fill) is asked, as plain values.
struct BenchSettings {
  std::string protocol = "random30";  // tune::protocol_from_string
  std::size_t n_seeds = 5;            // seeds first_seed, first_seed + 1, ...
  std::uint64_t first_seed = 1;
  std::vector<std::string> methods;   // empty = every registered method
  std::size_t step_m = 8, sg_window = 19, sg_order = 13;  // the paper's method, then its smoothing
  bool smooth_paper = true;
  std::size_t n_threads = 0;          // 0 = all cores
};
// Fails (usage) on an unknown protocol (listing them) or as BenchOptions::validate.
Expected<tune::BenchOptions> make_bench_options(const BenchSettings& settings);

// first, first + 1, ... (n of them).
std::vector<std::uint64_t> seed_list(std::uint64_t first, std::size_t n);

// complete_flights, then tune::run_bench (flights named and read by the caller).
Expected<tune::BenchResult> bench_fill_flights(std::vector<tune::TruthFlight> flights,
                                               const tune::BenchOptions& options, std::vector<std::string>& warnings);

// load_truth_flights, then tune::run_bench.
Expected<tune::BenchResult> bench_fill_files(const std::vector<std::filesystem::path>& paths,
                                             const io::ReadOptions& read, const tune::BenchOptions& options,
                                             std::vector<std::string>& warnings);

}  // namespace papilio::pipeline
