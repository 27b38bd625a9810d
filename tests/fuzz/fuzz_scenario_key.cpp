// Command-line values: `--start x,y;x,y`, and `--set KEY=VALUE` (first line the key, the rest
// the value), applied to a scenario as `discoverage run` does.
#include "discoverage/io/scenario.hpp"
#include "discoverage/sim/config.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all = dc::fuzz::text(data, size);
  dc::io::Scenario s;
  dc::fuzz::expectParsedOrInputError(
      [&] { dc::io::setScenarioKey(s, "robots.starts", dc::io::startListYaml(all), "--start"); });
  const std::size_t nl = std::min(all.find('\n'), all.size());
  const std::string_view key = all.substr(0, nl);
  const std::string_view value = nl < all.size() ? all.substr(nl + 1) : std::string_view();
  dc::fuzz::expectParsedOrInputError([&] { dc::io::setScenarioKey(s, key, value, "--set", "/base"); });
  static_cast<void>(dc::validateConfig(s.config));
  return 0;
}
