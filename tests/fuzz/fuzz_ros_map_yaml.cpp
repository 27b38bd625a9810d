// map_server YAML metadata.
#include "discoverage/io/ros_map.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dc::fuzz::expectParsedOrInputError([&] { dc::io::parseRosMapYaml(dc::fuzz::text(data, size), "fuzz.yaml"); });
}
