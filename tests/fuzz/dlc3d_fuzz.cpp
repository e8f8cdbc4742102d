// libFuzzer harness: the dlc3d reader on arbitrary bytes, with --rate 100 since the format states
// none (tests/fuzz/fuzz_support.hpp).
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return papilio::fuzz::verdict(papilio::fuzz::fuzz_harness("dlc3d", papilio::fuzz::as_bytes(data, size)));
}
