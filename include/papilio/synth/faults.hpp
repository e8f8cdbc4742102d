#pragma once
// Synthetic tracker faults with their truth (docs/synth.md, "Faults"): what an optical system does
// to a flapping insect, injected into a capture so the clean stage can be measured against it.
//   swaps      the right/left forewing labels exchanged from a clap (a local minimum of the
//              wings' distance) for 15-80 frames;
//   spikes     a sample replaced by a reflection: 1-2 frames, offset 8-40 mm in a random direction;
//   fragments  a wing's stretch after a gap (the tracker lost it and found it again) exported as a
//              separate unlabelled trajectory "Unlabeled 1000+i" (Motive's naming).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

namespace papilio::synth {

struct FaultOptions {
  std::size_t swaps = 0;
  std::size_t min_swap_frames = 15, max_swap_frames = 80;
  double wing_spike_rate = 0.0;    // fraction of each wing's samples where a spike starts, [0, 0.2]
  double thorax_spike_rate = 0.0;  // the same for the thorax
  double min_spike_mm = 8.0, max_spike_mm = 40.0;
  std::size_t max_spike_frames = 2;
  std::size_t fragments = 0;
  std::uint64_t seed = 1;  // mt19937_64
  // Fails (usage) naming the option.
  Status validate() const;
};

// Parses "swaps=N,spikes=RATE,fragments=N" (any subset, any order); spikes=RATE sets the wing
// rate and 0.3 x RATE for the thorax. Fails (usage) naming the bad item.
Expected<FaultOptions> parse_fault_spec(std::string_view spec, FaultOptions base = {});

struct InjectedSwap {
  std::string first_marker, second_marker;  // right, left
  std::size_t first_frame = 0, n_frames = 0;
};
struct InjectedSpike {
  std::string marker;
  std::size_t first_frame = 0, n_frames = 0;
  Eigen::Vector3d offset_mm = Eigen::Vector3d::Zero();
};
struct InjectedFragment {
  std::string name;    // the new unlabelled marker
  std::string source;  // the labelled marker the samples came from
  std::size_t first_frame = 0, n_frames = 0;
};

// What was injected where (frames 0-based, inclusive first, n_frames long).
struct FaultLog {
  std::uint64_t seed = 0;
  std::vector<InjectedSwap> swaps;
  std::vector<InjectedSpike> spikes;
  std::vector<InjectedFragment> fragments;
  std::vector<std::string> notes;  // faults asked for that did not fit (too few claps, no stretch)
};

// Injects faults into `capture` (which needs thorax, right_wing and left_wing roles): fragments
// first (they take measured wing samples out), then swaps, then spikes on measured samples of the
// labelled markers. Faults never overlap and keep 5 frames apart. Records the seed and counts in metadata
// ("faults.*"). Fails (bad_data) when the roles are absent.
Expected<FaultLog> inject_faults(Capture& capture, const FaultOptions& options);

// {"seed", "swaps": [{"markers": [r, l], "first_frame", "n_frames"}], "spikes": [{"marker",
// "first_frame", "n_frames", "offset_mm": [x, y, z]}], "fragments": [{"name", "source",
// "first_frame", "n_frames"}], "notes": [...]}
nlohmann::json to_json(const FaultLog& log);

}  // namespace papilio::synth
