#include "discoverage/io/run_reader.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdlib>
#include <string_view>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/read_file.hpp"
#include "csv_line.hpp"

namespace dc::io {
namespace {

// Splits CSV text into rows of fields (no quoting: run outputs never quote).
struct Csv {
  std::string name;
  std::string text;  // owns what the rows view
  std::vector<std::vector<std::string_view>> rows;  // without the header
};

Csv readCsv(const std::filesystem::path& path, std::string_view header) {
  Csv csv{path.string(), readFileText(path), {}};
  std::string_view rest = csv.text;
  int line = 0;
  bool first = true;
  while (!rest.empty()) {
    const std::string_view row = detail::takeLine(rest);
    ++line;
    if (first) {
      if (row != header) throw InputError(csv.name, "expected the header '" + std::string(header) + "'", line);
      first = false;
      continue;
    }
    if (row.empty()) continue;
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    for (;;) {
      const auto comma = row.find(',', start);
      fields.push_back(row.substr(start, comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    csv.rows.push_back(std::move(fields));
  }
  if (first) throw InputError(csv.name, "empty file (expected the header '" + std::string(header) + "')");
  return csv;
}

double number(const Csv& csv, std::size_t row, std::size_t col) {
  const std::string s(csv.rows[row][col]);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    throw InputError(csv.name, "expected a number in column " + std::to_string(col + 1) + ", got '" + s + "'",
                     static_cast<int>(row) + 2, 0);
  return v;
}

int integer(const Csv& csv, std::size_t row, std::size_t col) {
  const double v = number(csv, row, col);
  if (v != static_cast<double>(static_cast<int>(v)))
    throw InputError(csv.name, "expected an integer in column " + std::to_string(col + 1), static_cast<int>(row) + 2);
  return static_cast<int>(v);
}

void checkColumns(const Csv& csv, std::size_t row, std::size_t count) {
  if (csv.rows[row].size() != count)
    throw InputError(csv.name, "expected " + std::to_string(count) + " fields, got " +
                                   std::to_string(csv.rows[row].size()), static_cast<int>(row) + 2);
}

SimConfig parseConfig(const nlohmann::json& j, const std::string& name, std::filesystem::path& map) {
  SimConfig c;
  map = j.at("map").get<std::string>();
  const auto& r = j.at("robots");
  c.robot_count = r.at("count").get<int>();
  for (const auto& s : r.at("starts")) {
    c.starts.push_back({s.at(0).get<double>(), s.at(1).get<double>()});
    c.start_headings.push_back(s.size() > 2 ? s.at(2).get<double>() : 0.0);
  }
  const std::string dyn = r.at("dynamics").get<std::string>();
  if (dyn != "integrator" && dyn != "unicycle") throw InputError(name, "unknown robots.dynamics '" + dyn + "'");
  c.dynamics = dyn == "unicycle" ? DynamicsKind::Unicycle : DynamicsKind::Integrator;
  c.sensor_range = r.at("range").get<double>();
  c.speed = r.at("speed").get<double>();
  c.robot_radius = r.at("radius").get<double>();
  if (r.contains("unicycle")) {
    const auto& u = r.at("unicycle");
    c.unicycle = {u.at("turn_rate").get<double>(), u.at("heading_tolerance").get<double>(),
                  u.at("gain").get<double>(), u.at("heading_noise").get<double>(),
                  u.at("position_noise").get<double>()};
  }
  const auto& s = j.at("strategy");
  c.strategy = s.at("name").get<std::string>();
  for (const auto& [key, value] : s.items())
    if (key != "name") c.strategy_parameters.emplace_back(key, value.get<double>());
  c.distance_mode = j.at("geodesic").get<std::string>() == "any-angle" ? DistanceMode::AnyAngle : DistanceMode::Octile;
  c.seed = j.at("seed").get<std::uint64_t>();
  const auto& l = j.at("limits");
  c.max_iterations = l.at("max_iterations").get<int>();
  c.stall_iterations = l.at("stall_iterations").get<int>();
  c.coverage_iterations = l.at("coverage_iterations").get<int>();
  return c;
}

RobotMode parseMode(const Csv& csv, std::size_t row) {
  const std::string_view m = csv.rows[row][5];
  if (m == "explore") return RobotMode::Explore;
  if (m == "cover") return RobotMode::Cover;
  if (m == "idle") return RobotMode::Idle;
  throw InputError(csv.name, "expected mode explore, cover or idle, got '" + std::string(m) + "'",
                   static_cast<int>(row) + 2);
}

}  // namespace

RunOutputs loadRunOutputs(const std::filesystem::path& dir) {
  RunOutputs out;
  const std::filesystem::path summary_path = dir / "summary.json";
  if (!std::filesystem::exists(summary_path))
    throw InputError(summary_path.string(), "not found: is " + dir.string() + " the output directory of a finished run?");
  {
    const std::string text = readFileText(summary_path);
    try {
      const nlohmann::json j = nlohmann::json::parse(text);
      out.status = j.at("status").get<std::string>();
      out.config = parseConfig(j.at("config"), summary_path.string(), out.map_path);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(summary_path.string(), std::string("not a run summary: ") + e.what());
    }
  }
  out.robot_count = out.config.robot_count;
  if (out.robot_count <= 0 || out.config.starts.size() != static_cast<std::size_t>(out.robot_count))
    throw InputError(summary_path.string(), "robots.count does not match robots.starts");

  const std::filesystem::path metrics_path = dir / "metrics.csv";
  const Csv m = readCsv(metrics_path,
                        "iteration,explored_m2,explored_fraction,optimum_m2,frontier_cells,unemployed_robots,path_length_m");
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    checkColumns(m, i, 7);
    IterationMetrics im;
    im.iteration = integer(m, i, 0);
    if (im.iteration != static_cast<int>(i))
      throw InputError(m.name, "expected iteration " + std::to_string(i), static_cast<int>(i) + 2);
    im.explored_m2 = number(m, i, 1);
    im.explored_fraction = number(m, i, 2);
    im.optimum_m2 = number(m, i, 3);
    im.frontier_cells = integer(m, i, 4);
    im.unemployed_robots = integer(m, i, 5);
    im.path_length_m = number(m, i, 6);
    out.metrics.push_back(im);
  }
  if (out.metrics.empty()) throw InputError(m.name, "no rows");

  const std::filesystem::path traj_path = dir / "trajectories.csv";
  const Csv t = readCsv(traj_path, "iteration,robot,x,y,heading,mode");
  const auto n = static_cast<std::size_t>(out.robot_count);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    checkColumns(t, i, 6);
    if (integer(t, i, 0) != static_cast<int>(i / n) || integer(t, i, 1) != static_cast<int>(i % n))
      throw InputError(t.name, "expected iteration " + std::to_string(i / n) + ", robot " + std::to_string(i % n),
                       static_cast<int>(i) + 2);
    RobotState r;
    r.position = {number(t, i, 2), number(t, i, 3)};
    r.heading = number(t, i, 4);
    r.mode = parseMode(t, i);
    out.trajectory.push_back(r);
  }
  if (out.trajectory.size() != out.metrics.size() * n)
    throw InputError(t.name, "expected " + std::to_string(out.metrics.size() * n) + " rows (" +
                                 std::to_string(out.metrics.size()) + " iterations of metrics.csv x " +
                                 std::to_string(n) + " robots), got " + std::to_string(out.trajectory.size()));
  return out;
}

}  // namespace dc::io
