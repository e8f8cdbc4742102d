// libFuzzer harness: the dltdv reader on arbitrary bytes, with --rate 100 since the format states
// none (tests/fuzz/fuzz_support.hpp).
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return papilio::fuzz::verdict(papilio::fuzz::fuzz_harness("dltdv", papilio::fuzz::as_bytes(data, size)));
}
