// PGM (P2/P5) and PNG images, then their conversion to a map as map_server would do.
#include "discoverage/io/ros_map.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dc::fuzz::expectParsedOrInputError([&] {
    const dc::io::Image8 image = dc::io::decodeImage(dc::fuzz::bytes(data, size), "fuzz.img");
    dc::io::RosMapMetadata metadata;
    dc::io::rosImageToTruthMap(image, metadata);
  });
}
