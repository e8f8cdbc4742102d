// libFuzzer harness: the trc reader on arbitrary bytes (tests/fuzz/fuzz_support.hpp).
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return papilio::fuzz::verdict(papilio::fuzz::fuzz_harness("trc", papilio::fuzz::as_bytes(data, size)));
}
