// libFuzzer harness: a layout guessed from arbitrary bytes, its JSON, and the layout reader on the
// same bytes (tests/fuzz/fuzz_support.hpp).
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return papilio::fuzz::verdict(papilio::fuzz::fuzz_harness("layout", papilio::fuzz::as_bytes(data, size)));
}
