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

// Reads every path; a flight with missing samples is cut to its longest complete stretch and a
// warning says so ("flight06.txt: 11 frames with missing markers; using frames 0-167 (168 of 179)").
// Flights are named by file name, or by the path as given when two file names coincide.
// Fails as io::read_capture does, naming the file.
Expected<std::vector<tune::TruthFlight>> load_truth_flights(const std::vector<std::filesystem::path>& paths,
                                                            const io::ReadOptions& read,
                                                            std::vector<std::string>& warnings);

// load_truth_flights, then tune::run_bench.
Expected<tune::BenchResult> bench_fill_files(const std::vector<std::filesystem::path>& paths,
                                             const io::ReadOptions& read, const tune::BenchOptions& options,
                                             std::vector<std::string>& warnings);

}  // namespace papilio::pipeline
