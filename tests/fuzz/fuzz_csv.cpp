// CSV tables (`discoverage plot`) and rows of a batch's runs.csv.
#include "discoverage/io/batch_output.hpp"
#include "discoverage/io/csv_table.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = dc::fuzz::text(data, size);
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    dc::io::parseRunsCsvRow(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return dc::fuzz::expectParsedOrInputError([&] { dc::io::parseCsvTable(text, "fuzz.csv"); });
}
