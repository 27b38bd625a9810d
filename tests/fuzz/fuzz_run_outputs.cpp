// A run directory as `discoverage render` reads it back: summary.json, metrics.csv and
// trajectories.csv, given as one input split at the first two NUL bytes.
#include "discoverage/io/run_reader.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all = dc::fuzz::text(data, size);
  const std::size_t a = std::min(all.find('\0'), all.size());
  const std::size_t b = a < all.size() ? std::min(all.find('\0', a + 1), all.size()) : all.size();
  const std::string_view summary = all.substr(0, a);
  const std::string_view metrics = a < all.size() ? all.substr(a + 1, b - a - 1) : std::string_view();
  const std::string_view trajectories = b < all.size() ? all.substr(b + 1) : std::string_view();
  return dc::fuzz::expectParsedOrInputError(
      [&] { dc::io::parseRunOutputs(summary, metrics, trajectories, "/fuzz/run"); });
}
