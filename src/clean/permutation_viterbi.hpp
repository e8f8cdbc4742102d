#pragma once
// The label decoder of the clean stage: over a range of frames, which permutation of K observed
// marker columns (K = 2 or 3) holds which true trajectory, decided for all frames at once (a
// Viterbi dynamic programme), so that ambiguous frames follow their neighbours.
//
// State s is a permutation: true track k is observed column perm(s)[k] (state 0 = as labelled).
// The cost of a path (nats, lower is better) sums, per frame,
//   emission:   a caller-given cost of each true track being each column's sample (side of the body,
//               distance to the thorax, ...), 0 where the sample is missing;
//   continuity: per true track, the velocity-prediction residual |x(f) - 2 x(f-1) + x(f-2)| over its
//               scale, squared and halved, capped (a spike costs the same under every labelling);
//               where x(f-2) is missing, the step |x(f) - x(f-1)| over the step scale; x(f-2) comes
//               from the best path into the previous state; a track seen at f but not at f-1 pays
//               the cap (a fresh start), so no labelling hides a sample in a track missing around it;
//   switching:  a fixed cost for every change of state.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <papilio/core/capture.hpp>

namespace papilio::clean::detail {

struct LabelProblem {
  std::vector<std::size_t> columns;  // marker indices, K = 2 or 3
  std::vector<double> accel_mm;      // per true track: scale of the velocity-prediction residual
  std::vector<double> step_mm;       // per true track: scale of the frame-to-frame step
  double continuity_cap = 12.0;      // per track and frame, nats
  double switch_cost = 6.0;          // nats per change of state
  // emission[(f - first) * K * K + k * K + c]: cost of true track k being column c at frame f.
  std::vector<float> emission;
};

int n_states(std::size_t k);                              // 2 for K = 2, 6 for K = 3
const std::array<std::uint8_t, 3>& permutation(int state);  // perm(s); only the first K entries used for K = 2

// The best state per frame of [first, last) (size last - first). Frames where every column is
// missing take the state of the path through them (no cost either way).
std::vector<std::uint8_t> decode_labels(const Capture& capture, const LabelProblem& problem, std::size_t first,
                                        std::size_t last);

// Emission cost of a path through the states `states` over [first, last): the sum for each frame
// (for the evidence lines of the report).
double path_emission(const LabelProblem& problem, const std::vector<std::uint8_t>& states, std::size_t begin,
                     std::size_t end, int forced_state = -1);

}  // namespace papilio::clean::detail
