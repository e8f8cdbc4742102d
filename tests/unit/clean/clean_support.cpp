#include "unit/clean/clean_support.hpp"

#include <stdexcept>

namespace papilio::test {

FaultyFlight faulty_flight(std::uint64_t seed, synth::FaultOptions faults, double missing_fraction, double duration_s) {
  synth::SynthOptions options;
  options.seed = seed;
  options.missing_fraction = missing_fraction;
  options.duration_s = duration_s;
  auto generated = synth::generate(options);
  if (!generated) throw std::runtime_error(generated.error().message);
  FaultyFlight out{generated->truth, generated->observed, generated->observed, {}};
  faults.seed = seed;
  auto log = synth::inject_faults(out.faulty, faults);
  if (!log) throw std::runtime_error(log.error().message);
  out.log = *log;
  return out;
}

bool same_sample(const Capture& a, const Capture& reference, std::size_t frame, std::size_t marker,
                 std::size_t reference_marker) {
  const Eigen::Vector3d p = a.position(frame, marker), q = reference.position(frame, reference_marker);
  return p.allFinite() && q.allFinite() && (p - q).norm() < 1e-9;
}

}  // namespace papilio::test
