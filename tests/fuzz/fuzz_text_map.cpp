// The plain-text map format.
#include "discoverage/io/text_map.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dc::fuzz::expectParsedOrInputError([&] { dc::io::parseTextMap(dc::fuzz::text(data, size), "fuzz.txt"); });
}
