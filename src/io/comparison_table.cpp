#include "discoverage/io/comparison_table.hpp"

#include <charconv>

#include "discoverage/io/run_output.hpp"

namespace dc::io {
namespace {

// std::to_chars: the same text whatever the C locale says about decimal points.
std::string fixed(double value, int decimals) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  return std::string(buf, r.ptr);
}

std::string milestone(int iteration, const char* never) {
  return iteration < 0 ? std::string(never) : std::to_string(iteration);
}

}  // namespace

ComparisonRow comparisonRow(const Simulation& sim, std::string strategy, double wall_time_s) {
  ComparisonRow row;
  row.strategy = std::move(strategy);
  row.status = std::string(toString(sim.status()));
  row.iterations = sim.iteration();
  row.to90 = iterationsTo(sim, 0.90);
  row.to99 = iterationsTo(sim, 0.99);
  row.to100 = iterationsTo(sim, 1.0);
  row.path_length_m = sim.history().back().path_length_m;
  row.wall_time_s = wall_time_s;
  return row;
}

std::string comparisonCsv(std::span<const ComparisonRow> rows) {
  std::string out =
      "strategy,status,iterations,iterations_to_90,iterations_to_99,iterations_to_100,path_length_"
      "m,wall_time_s\n";
  for (const ComparisonRow& r : rows) {
    out += r.strategy + ',' + r.status + ',' + std::to_string(r.iterations) + ',' +
           milestone(r.to90, "") + ',' + milestone(r.to99, "") + ',' + milestone(r.to100, "") +
           ',' + fixed(r.path_length_m, 2) + ',' + fixed(r.wall_time_s, 3) + '\n';
  }
  return out;
}

std::string comparisonMarkdown(std::span<const ComparisonRow> rows) {
  std::string out =
      "| strategy | status | iterations | to 90 % | to 99 % | to 100 % | path length [m] | wall "
      "time [s] |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (const ComparisonRow& r : rows) {
    out += "| " + r.strategy + " | " + r.status + " | " + std::to_string(r.iterations) + " | " +
           milestone(r.to90, "-") + " | " + milestone(r.to99, "-") + " | " +
           milestone(r.to100, "-") + " | " + fixed(r.path_length_m, 2) + " | " +
           fixed(r.wall_time_s, 3) + " |\n";
  }
  return out;
}

}  // namespace dc::io
