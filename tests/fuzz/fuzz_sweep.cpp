// Sweep files of `discoverage batch`.
#include "discoverage/io/sweep.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dc::fuzz::expectParsedOrInputError([&] { dc::io::parseSweep(dc::fuzz::text(data, size), "fuzz.yaml", "/base"); });
}
