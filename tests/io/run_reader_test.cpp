#include "discoverage/io/run_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "discoverage/io/atomic_file.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/file_stream.hpp"
#include "discoverage/io/read_file.hpp"
#include "discoverage/io/run_output.hpp"
#include "test_maps.hpp"

namespace dc::io {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const char* name) {
  const fs::path dir = fs::temp_directory_path() / ("discoverage_" + std::string(name) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(RunReader, ReadsBackWhatARunWrote) {
  const TruthMap truth = test::drawTruth({"##########", "#........#", "#...##...#", "#........#", "##########"}, 0.1);
  SimConfig c;
  c.sensor_range = 0.3;
  c.robot_radius = 0.0;
  c.strategy_parameters = {{"theta", 0.4}};
  auto b = makeStrategy("discoverage", c.strategy_parameters);
  Simulation sim(truth, c, {{0.15, 0.15}, {0.85, 0.35}}, std::move(b).value());
  sim.run();
  const fs::path dir = freshDir("run_reader");
  writeRunOutputs(dir, sim, {"some/map.txt", 0.0});
  const RunOutputs r = loadRunOutputs(dir);
  EXPECT_EQ(r.map_path, fs::absolute("some/map.txt").lexically_normal());  // recorded absolute
  EXPECT_EQ(r.status, "complete");
  EXPECT_EQ(r.robot_count, 2);
  EXPECT_EQ(r.config.sensor_range, 0.3);
  EXPECT_EQ(r.config.strategy, "discoverage");
  ASSERT_EQ(r.metrics.size(), sim.history().size());
  ASSERT_EQ(r.trajectory.size(), sim.trajectory().size());
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    EXPECT_EQ(r.trajectory[i].position, sim.trajectory()[i].position);  // bit-exact
    EXPECT_EQ(r.trajectory[i].heading, sim.trajectory()[i].heading);
    EXPECT_EQ(r.trajectory[i].mode, sim.trajectory()[i].mode);
  }
  EXPECT_EQ(r.metrics.back().explored_m2, sim.history().back().explored_m2);
  EXPECT_EQ(r.metrics.back().optimum_m2, sim.history().back().optimum_m2);

  // A truncated trajectory file is reported with the file name.
  writeFileAtomic(dir / "trajectories.csv", std::string_view("iteration,robot,x,y,heading,mode\n0,0,0.15,0.15,0,idle\n"));
  try {
    loadRunOutputs(dir);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trajectories.csv"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(RunReader, ReadsALimitedRunWithItsCommunicationColumns) {
  const TruthMap truth = test::drawTruth({"##########", "#........#", "#...##...#", "#........#", "##########"}, 0.1);
  SimConfig c;
  c.sensor_range = 0.3;
  c.robot_radius = 0.0;
  c.comm.model = CommModel::Limited;
  c.comm.range = 0.4;
  auto b = makeStrategy("discoverage", {});
  Simulation sim(truth, c, {{0.15, 0.15}, {0.85, 0.35}}, std::move(b).value());
  sim.run();
  const fs::path dir = freshDir("run_reader_limited");
  writeRunOutputs(dir, sim, {"some/map.txt", 0.0});
  const RunOutputs r = loadRunOutputs(dir);
  EXPECT_EQ(r.config.comm, sim.config().comm);
  ASSERT_EQ(r.metrics.size(), sim.history().size());
  EXPECT_EQ(r.metrics.back().explored_m2, sim.history().back().explored_m2);
  EXPECT_EQ(r.metrics.back().path_length_m, sim.history().back().path_length_m);
  // The communication columns belong to limited runs: an ideal summary with them is refused.
  const std::string summary = readFileText(dir / "summary.json");
  const std::string metrics = readFileText(dir / "metrics.csv");
  const std::string trajectories = readFileText(dir / "trajectories.csv");
  std::string ideal = summary;
  const auto at = ideal.find("\"limited\"");
  ASSERT_NE(at, std::string::npos);
  ideal.replace(at, 9, "\"ideal\"");
  EXPECT_THROW(parseRunOutputs(ideal, metrics, trajectories, dir), InputError);
  fs::remove_all(dir);
}

TEST(RunReader, NumbersOutsideTheirTypesAreErrorsNotConversions) {
  const std::string summary = R"({"status": "complete", "config": {"robots": {"starts": [[0.15, 0.15]]}}})";
  const std::string header = "iteration,explored_m2,explored_fraction,optimum_m2,frontier_cells,unemployed_robots,path_length_m\n";
  const std::string trajectories = "iteration,robot,x,y,heading,mode\n0,0,0.15,0.15,0,idle\n";
  auto errorOf = [&](const std::string& metrics_row) {
    try {
      parseRunOutputs(summary, header + metrics_row, trajectories, "/run");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(errorOf("0,1,0.5,1,3,0,0\n"), "");
  EXPECT_EQ(errorOf("1e300,1,0.5,1,3,0,0\n"), "/run/metrics.csv:2: expected a whole number >= 0 in column 1");
  EXPECT_EQ(errorOf("0,1,0.5,1,-3,0,0\n"), "/run/metrics.csv:2: expected a whole number >= 0 in column 5");
  EXPECT_EQ(errorOf("0,nan,0.5,1,3,0,0\n"), "/run/metrics.csv:2: expected a finite number in column 2, got 'nan'");
}

TEST(RunReader, MissingSummaryNamesTheDirectory) {
  const fs::path dir = freshDir("run_reader_missing");
  createDirectories(dir);
  EXPECT_THROW(loadRunOutputs(dir), InputError);
  fs::remove_all(dir);
}

TEST(FileStream, CommitsAtomicallyAndCleansUpWithoutCommit) {
  const fs::path dir = freshDir("file_stream");
  createDirectories(dir / "a");
  {
    AtomicFileStream s(dir / "a" / "x.bin");
    const std::uint8_t bytes[] = {1, 2, 3};
    s.write(bytes);
    s.write(bytes);
    EXPECT_FALSE(fs::exists(dir / "a" / "x.bin"));
    s.commit();
    EXPECT_EQ(s.bytesWritten(), 6u);
  }
  EXPECT_EQ(fs::file_size(dir / "a" / "x.bin"), 6u);
  { AtomicFileStream s(dir / "a" / "y.bin"); }
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "a")) ++files;
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dc::io
