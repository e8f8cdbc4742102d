// libFuzzer harness: the vicon reader on arbitrary bytes (tests/fuzz/fuzz_support.hpp).
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return papilio::fuzz::verdict(papilio::fuzz::fuzz_harness("vicon", papilio::fuzz::as_bytes(data, size)));
}
