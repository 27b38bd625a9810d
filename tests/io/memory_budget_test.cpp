// The memory budget: sizes as written, the machine's memory, and the refusal of a run that would
// not fit, naming the estimate, the limit and the flag.

#include "discoverage/io/memory_budget.hpp"

#include <gtest/gtest.h>

#include "discoverage/explore/registry.hpp"
#include "discoverage/io/errors.hpp"
#include "io_test_util.hpp"

namespace dc::io {
namespace {

TEST(MemoryBudget, ParsesSizesWithBinaryUnits) {
  EXPECT_EQ(parseMemorySize("4G", "--memory-limit"), std::uint64_t{4} << 30);
  EXPECT_EQ(parseMemorySize("512M", "--memory-limit"), std::uint64_t{512} << 20);
  EXPECT_EQ(parseMemorySize("1.5GiB", "--memory-limit"), std::uint64_t{3} << 29);
  EXPECT_EQ(parseMemorySize("64k", "--memory-limit"), std::uint64_t{64} << 10);
  EXPECT_EQ(parseMemorySize("1000", "--memory-limit"), 1000u);
  EXPECT_EQ(parseMemorySize("2T", "--memory-limit"), std::uint64_t{2} << 40);
  for (const char* bad : {"", "G", "0", "-1G", "4X", "4 G", "inf", "nan", "1e30T"})
    test::expectInputError([&] { parseMemorySize(bad, "--memory-limit"); },
                           {"--memory-limit", "expected a size such as 4G"});
}

TEST(MemoryBudget, FormatsSizesForMessages) {
  EXPECT_EQ(formatBytes(12), "12 B");
  EXPECT_EQ(formatBytes(std::uint64_t{512} << 20), "512 MiB");
  EXPECT_EQ(formatBytes(std::uint64_t{3} << 29), "1.50 GiB");
  EXPECT_EQ(formatBytes(std::uint64_t{20} << 30), "20.0 GiB");
}

TEST(MemoryBudget, DefaultIsAShareOfPhysicalMemory) {
  const std::uint64_t physical = physicalMemoryBytes();
  ASSERT_GT(physical, 0u);  // Linux always says
  EXPECT_EQ(defaultMemoryBudget(),
            static_cast<std::uint64_t>(kDefaultMemoryShare * static_cast<double>(physical)));
}

TEST(MemoryBudget, RefusesARunAboveTheLimitNamingEstimateLimitAndFlag) {
  SimConfig config;
  config.robot_count = 4;
  auto strategy = makeStrategy("discoverage", {});
  ASSERT_TRUE(strategy.ok());
  const GridGeometry huge{16384, 16384, 0.05, {0.0, 0.0}};
  const std::uint64_t estimate = estimateRunMemory(huge, config, *strategy.value()).total();
  EXPECT_NO_THROW(checkRunMemory(huge, config, *strategy.value(), estimate, 1, "m.png", "--flag"));
  EXPECT_NO_THROW(checkRunMemory(huge, config, *strategy.value(), 0, 1, "m.png", "--flag"));
  test::expectInputError(
      [&] { checkRunMemory(huge, config, *strategy.value(), std::uint64_t{4} << 30, 1, "m.png", "--flag"); },
      {"m.png: a run on 16384 x 16384 cells with 4 robots needs about ", formatBytes(estimate),
       "(estimate), more than the memory limit 4.00 GiB; raise the limit with --flag SIZE"});
  // Parallel runs count together.
  test::expectInputError(
      [&] { checkRunMemory(huge, config, *strategy.value(), estimate, 2, "m.png", "--flag"); },
      {"2 parallel runs on 16384 x 16384", formatBytes(2 * estimate), "--jobs"});
}

TEST(MemoryBudget, DeclaredGeometryNeverEstimatesMoreThanTheLoadedMap) {
  auto strategy = makeStrategy("discoverage", {});
  ASSERT_TRUE(strategy.ok());
  for (const int cap : {0, 5000, 300000}) {  // 0: the automatic cap, which grows with the map's area
    SimConfig config;
    config.max_iterations = cap;
    for (const double res : {0.01, 0.05, 1.0, 30.0}) {
      const GridGeometry loaded{3000, 2000, res, {0.0, 0.0}};
      // As the loaders check: the declared size with no explorable area, the loaded map with its free area.
      for (const double free_fraction : {0.0, 0.3, 1.0}) {
        const double free_m2 = free_fraction * 3000.0 * 2000.0 * res * res;
        EXPECT_LE(estimateRunMemory(declaredGeometry(3000, 2000), config, *strategy.value(), 0.0).total(),
                  estimateRunMemory(loaded, config, *strategy.value(), free_m2).total())
            << "cap " << cap << ", resolution " << res << ", free fraction " << free_fraction;
      }
    }
  }
}

}  // namespace
}  // namespace dc::io
