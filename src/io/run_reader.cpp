#include "discoverage/io/run_reader.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdlib>
#include <string_view>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/read_file.hpp"
#include "discoverage/io/run_output.hpp"
#include "discoverage/io/scenario.hpp"
#include "csv_line.hpp"

namespace dc::io {
namespace {

// Splits CSV text into rows of fields (no quoting: run outputs never quote).
struct Csv {
  std::string name;
  std::string text;  // owns what the rows view
  std::vector<std::vector<std::string_view>> rows;  // without the header
};

Csv readCsv(std::string name, std::string_view text, std::string_view header) {
  Csv csv{std::move(name), std::string(text), {}};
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
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
    throw InputError(csv.name, "expected a finite number in column " + std::to_string(col + 1) + ", got '" + s + "'",
                     static_cast<int>(row) + 2, 0);
  return v;
}

int integer(const Csv& csv, std::size_t row, std::size_t col) {
  const double v = number(csv, row, col);
  // Range first: converting a double outside int's range is undefined.
  if (!(v >= 0.0 && v <= 2147483647.0) || v != std::floor(v))
    throw InputError(csv.name, "expected a whole number >= 0 in column " + std::to_string(col + 1),
                     static_cast<int>(row) + 2);
  return static_cast<int>(v);
}

void checkColumns(const Csv& csv, std::size_t row, std::size_t count) {
  if (csv.rows[row].size() != count)
    throw InputError(csv.name, "expected " + std::to_string(count) + " fields, got " +
                                   std::to_string(csv.rows[row].size()), static_cast<int>(row) + 2);
}

RobotMode parseMode(const Csv& csv, std::size_t row) {
  const std::string_view m = csv.rows[row][5];
  if (const std::optional<RobotMode> mode = parseRobotMode(m)) return *mode;
  throw InputError(csv.name, "expected mode " + kRobotModeNames.alternatives() + ", got '" + std::string(m) + "'",
                   static_cast<int>(row) + 2);
}

}  // namespace

RunOutputs loadRunOutputs(const std::filesystem::path& dir) {
  const std::filesystem::path summary_path = dir / "summary.json";
  if (!std::filesystem::exists(summary_path))
    throw InputError(summary_path.string(), "not found: is " + dir.string() + " the output directory of a finished run?");
  const std::string summary = readFileText(summary_path);
  const std::string metrics = readFileText(dir / "metrics.csv");
  const std::string trajectories = readFileText(dir / "trajectories.csv");
  return parseRunOutputs(summary, metrics, trajectories, dir);
}

RunOutputs parseRunOutputs(std::string_view summary, std::string_view metrics, std::string_view trajectories,
                           const std::filesystem::path& dir) {
  RunOutputs out;
  const std::filesystem::path summary_path = dir / "summary.json";
  {
    const std::string_view text = summary;
    try {
      const nlohmann::json j = nlohmann::json::parse(text);
      out.status = j.at("status").get<std::string>();
      if (!j.contains("config")) throw InputError(summary_path.string(), "not a run summary: no \"config\"");
    } catch (const nlohmann::json::exception& e) {
      throw InputError(summary_path.string(), std::string("not a run summary: ") + e.what());
    }
    if (!parseRunStatus(out.status))
      throw InputError(summary_path.string(), "unknown status '" + out.status + "' (expected " +
                                                  kRunStatusNames.alternatives() + ")");
    // The configuration is read by the scenario reader, the one reader of configurations; a
    // relative map path stays relative (to where the run was started).
    const Scenario scenario = parseScenario(text, summary_path.string(), std::filesystem::path());
    out.config = scenario.config;
    out.map_path = scenario.map_path;
  }
  out.robot_count = out.config.robot_count;
  if (out.robot_count <= 0 || out.config.starts.size() != static_cast<std::size_t>(out.robot_count))
    throw InputError(summary_path.string(), "robots.count does not match robots.starts");

  const std::filesystem::path metrics_path = dir / "metrics.csv";
  const std::string header = metricsCsvHeader(out.config.comm.model, out.robot_count);
  const Csv m = readCsv(metrics_path.string(), metrics, header);
  // Only the first 7 columns are read; the communication columns of a limited run follow them.
  const auto columns = static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    checkColumns(m, i, columns);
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
  const Csv t = readCsv(traj_path.string(), trajectories, "iteration,robot,x,y,heading,mode");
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
