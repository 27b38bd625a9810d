#pragma once
// Turning the rows of a CSV table into chart series (`discoverage plot`): filter rows, group them
// by the values of some columns, read x and y as numbers (log10 on log axes) and sort by x.
// Lives in io because its errors name the file and line of the offending row.

#include <cstddef>
#include <string>
#include <vector>

#include "discoverage/core/geometry.hpp"
#include "discoverage/io/csv_table.hpp"

namespace dc::io {

/// Most series one chart may have: 3 per plot colour (render::kRobotColourCount = 6), which the
/// chart tells apart by dash and marker shape.
inline constexpr std::size_t kMaxTableSeries = 18;

/// Largest magnitude of an x or y value (larger ones are an error: axis spans would overflow).
inline constexpr double kMaxTableValue = 1e300;

/// Keep only rows whose `column` equals `value`: as numbers when both parse as numbers
/// ("2" matches "2.0"), otherwise as text after trimming spaces and tabs.
struct ColumnEquals {
  std::string column;
  std::string value;
};

struct TableSeriesSpec {
  std::string x;                    ///< column of the x values (numbers)
  std::string y;                    ///< column of the y values (numbers)
  std::vector<std::string> series;  ///< one series per distinct tuple of these columns' values
  std::vector<ColumnEquals> where;  ///< a row must pass all of them
  bool log_x = false;               ///< x values become log10(x); x <= 0 is an error
  bool log_y = false;               ///< y values become log10(y); y <= 0 is an error
};

/// One series: its legend name and its points (data units, log10 on log axes), sorted by x
/// (rows with equal x keep their file order).
struct NamedPoints {
  std::string name;  ///< "col=value, col=value" in spec.series order; empty without series columns
  std::vector<Vec2> points;
};

struct TableSeries {
  /// Ordered by their tuples, column by column: numbers before text, numbers by value, text
  /// by bytes (so team sizes 2, 4, 16 come in that order).
  std::vector<NamedPoints> series;
  int filtered_rows = 0;  ///< rows failing a `where` filter
  int missing_rows = 0;   ///< rows passing the filters whose x or y is empty or NaN (skipped)
};

/// The series of `table` described by `spec`. A value is missing when its field is empty or
/// "nan" (any case) after trimming. Throws InputError naming table.name and:
/// - line 1 (the header) when a column of `spec` is not in the header (the message lists the
///   header), or the series columns give more than kMaxTableSeries series;
/// - the row's line when x or y is not a finite number, larger than kMaxTableValue in
///   magnitude, or not > 0 on a log axis (the message names the column and the field);
/// - no line when no row is left to plot (the message says how many were filtered or missing).
TableSeries tableSeries(const CsvTable& table, const TableSeriesSpec& spec);

}  // namespace dc::io
