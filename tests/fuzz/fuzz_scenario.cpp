// Scenario files, and what a parsed scenario is written back as (which must read back).
#include "discoverage/io/scenario.hpp"
#include "fuzz_input.hpp"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dc::fuzz::expectParsedOrInputError([&] {
    const dc::io::Scenario s = dc::io::parseScenario(dc::fuzz::text(data, size), "fuzz.yaml", "/base");
    const std::string written = dc::io::formatScenario(s);
    const dc::io::Scenario back = dc::io::parseScenario(written, "written.yaml", "/base");
    if (dc::io::formatScenario(back) != written) std::abort();  // the writer is the reader's inverse
  });
}
