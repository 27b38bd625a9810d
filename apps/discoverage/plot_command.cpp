// `discoverage plot DATA.csv --x COL --y COL ... --out FILE`: a chart of two CSV columns.

#include <cctype>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "option_checks.hpp"
#include "discoverage/io/atomic_file.hpp"
#include "discoverage/io/csv_table.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/file_stream.hpp"
#include "discoverage/io/table_series.hpp"
#include "discoverage/render/chart.hpp"

namespace dc::app {
namespace {

namespace fs = std::filesystem;

struct PlotOptions {
  std::string data, x, y, title, x_label, y_label, out;
  std::vector<std::string> series, where;
  bool log_x = false, log_y = false, lines = false, points = false, lines_points = false,
       quiet = false;
  int width = 800, height = 500;
};

render::ImageFormat outputFormat(const fs::path& out) {
  std::string ext = out.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const auto f = ext.empty() ? std::nullopt : render::parseImageFormat(ext.substr(1));
  if (!f)
    throw io::InputError(
        "--out", "expected a file name ending in .png, .svg or .pdf, got '" + out.string() + "'");
  return *f;
}

io::ColumnEquals parseWhere(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw io::InputError("--where", "expected COLUMN=VALUE, got '" + text + "'");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

int executePlot(const PlotOptions& o) {
  const fs::path out = o.out;
  const render::ImageFormat format = outputFormat(out);
  io::TableSeriesSpec spec{o.x, o.y, o.series, {}, o.log_x, o.log_y};
  for (const std::string& w : o.where) spec.where.push_back(parseWhere(w));

  const io::TableSeries data = io::tableSeries(io::readCsvTable(o.data), spec);
  if (data.missing_rows > 0)
    std::fprintf(stderr, "discoverage: skipped %d row%s without a value\n", data.missing_rows,
                 data.missing_rows == 1 ? "" : "s");

  std::vector<render::Series> series;
  std::size_t points = 0;
  for (const io::NamedPoints& s : data.series) {
    render::Series r;
    r.name = s.name;
    r.points = s.points;
    points += s.points.size();
    series.push_back(std::move(r));
  }
  render::ChartOptions chart;
  chart.title = o.title;
  chart.x_label = o.x_label.empty() ? o.x : o.x_label;
  chart.y_label = o.y_label.empty() ? o.y : o.y_label;
  chart.log_x = o.log_x;
  chart.log_y = o.log_y;
  chart.marks = o.lines    ? render::ChartMarks::Lines
                : o.points ? render::ChartMarks::Points
                           : render::ChartMarks::LinesPoints;
  const render::PlotStyle style{o.width, o.height, 15.0};
  const render::EncodedImage image =
      render::renderLinePlot(render::chartPlot(std::move(series), chart), format, style);
  if (out.has_parent_path()) io::createDirectories(out.parent_path());
  io::writeFileAtomic(out, image.bytes);
  if (!o.quiet)
    std::printf("wrote %s (%zu series, %zu points)\n", out.string().c_str(), data.series.size(),
                points);
  return 0;
}

}  // namespace

std::function<int()> addPlotCommand(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot",
      "Chart two columns of a CSV file (e.g. a batch's runs.csv): one series per distinct value of "
      "the\n"
      "--series columns, points sorted by x. The first line must be a header naming the columns;\n"
      "fields may be quoted (\"a,b\"). Rows whose x or y is empty or NaN are skipped (and counted "
      "on\n"
      "stderr); any other non-number, or a value <= 0 on a log axis, is an error naming the line.");
  cmd->add_option("data", o->data, "CSV file with a header row")->required();
  cmd->add_option("--x", o->x, "Column of the x values (numbers)")->required();
  cmd->add_option("--y", o->y, "Column of the y values (numbers)")->required();
  cmd->add_option("--series", o->series,
                  "Column whose values split the rows into series (repeatable: one series per "
                  "distinct tuple,\n"
                  "legend 'col=value, col=value'; at most 18 series)")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_option("--where", o->where,
                  "Keep only rows whose COLUMN equals VALUE (COLUMN=VALUE; repeatable, a row must "
                  "pass all;\n"
                  "numbers compare by value, so 2 matches 2.0)")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_flag("--log-x", o->log_x,
                "Logarithmic x axis: ticks at powers of ten (0.01, 0.1, 1, 10, 100, 1k, 10k, 1M, "
                "...; over at most\n"
                "2 decades also at 2 and 5 times them); every x must be > 0");
  cmd->add_flag("--log-y", o->log_y, "Logarithmic y axis (as --log-x); every y must be > 0");
  cmd->add_option("--title", o->title, "Title above the chart (default: none)");
  cmd->add_option("--x-label", o->x_label, "x axis label (default: the --x column name)");
  cmd->add_option("--y-label", o->y_label, "y axis label (default: the --y column name)");
  auto* lines = cmd->add_flag("--lines", o->lines, "Lines through the points, no markers");
  auto* points = cmd->add_flag("--points", o->points, "Markers only, no lines");
  auto* both = cmd->add_flag("--lines-points", o->lines_points, "Lines and markers (the default)");
  lines->excludes(points)->excludes(both);
  points->excludes(both);
  cmd->add_option("--width", o->width,
                  "Image width [px] (default 800; 200..8000; a pdf page is measured in pt)")
      ->check(wholeBetween(200, 8000));
  cmd->add_option("--height", o->height, "Image height [px] (default 500; 200..8000)")
      ->check(wholeBetween(200, 8000));
  cmd->add_option("--out", o->out,
                  "Output file; its extension picks the format: .png, .svg or .pdf (missing "
                  "directories are\n"
                  "created; the file is replaced atomically)")
      ->required();
  cmd->add_flag("--quiet,-q", o->quiet,
                "Print nothing on success (skipped rows are still reported)");
  return [o] { return executePlot(*o); };
}

}  // namespace dc::app
