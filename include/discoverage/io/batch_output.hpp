#pragma once
// The output directory of `discoverage batch`:
//   sweep.yaml        verbatim copy of the sweep file; resume and merge check it
//   runs.csv          header + one row per finished run (runsCsvHeader()), in completion order
//   curves/<id>.csv   that run's explored fraction per iteration: header "explored_fraction",
//                     then one value per line, line k + 2 = iteration k
//   report.md, report.csv  (io/batch_report.hpp)
//
// Durability (a kill -9 at any moment loses at most the runs in progress): for each finished run,
// appendRun() first writes the curve file atomically (writeFileAtomic), then appends the complete
// row to runs.csv with a single write(2) and fdatasync. A run counts as done when its row ends in
// a newline, parses, and its curve file exists. What a crash can leave behind, and how
// openBatchDirectory(resume) repairs it: a curve without a row (killed between the two writes):
// the run is redone and the curve replaced; a last line without newline (killed inside write(2),
// or power loss): dropped. Repairs rewrite runs.csv atomically with the rows kept.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "discoverage/study/batch.hpp"

namespace dc::io {

std::filesystem::path sweepCopyPath(const std::filesystem::path& dir);
std::filesystem::path runsCsvPath(const std::filesystem::path& dir);
std::filesystem::path curvePath(const std::filesystem::path& dir, std::string_view run_id);

/// First line of runs.csv, with newline. Columns: run_id, index, map, strategy (variant label),
/// strategy_name, team_size, range_m, speed_m_per_it, robot_radius_m, dynamics, start_index, seed,
/// starts ("x y;x y" [m]), status (complete|max_iterations|stalled|invalid_start), iterations,
/// it50, it90, it95, it99, it100 (empty = never reached), explored_fraction, path_length_m,
/// unemployed_robot_iterations, wall_time_s, comm_model (ideal|limited), comm_range_m ("inf" =
/// unlimited), comm_loss, comm_latency_it, team_known_iteration (first iteration at which every
/// robot's own map held 99 % of the reachable free area; empty = never), messages_sent. Readers
/// should find columns by header name. Fields holding ',' or '"' are quoted as in RFC 4180.
std::string runsCsvHeader();
/// One row with newline; numbers in shortest round-trip form, so rows read back identically.
std::string runsCsvRow(const RunRecord& record);
/// Parses one row (without newline); nullopt when it is malformed.
std::optional<RunRecord> parseRunsCsvRow(std::string_view line);

struct RunsTable {
  std::vector<RunRecord> records;  ///< complete, well-formed rows in file order
  int malformed_lines = 0;         ///< complete lines that did not parse (left out)
  bool partial_last_line = false;  ///< the file ended without newline (that line left out)
  /// The file has the columns of the version before the communication columns (the first 24):
  /// its rows read as ideal runs (comm_range infinite, team_known_iteration = it99).
  bool without_comm = false;
};
/// Reads runs.csv; a missing file reads as empty. Throws InputError when the header is neither
/// runsCsvHeader() nor that of the version before the communication columns (e.g. the file is
/// from another program). Resuming a batch rewrites an older runs.csv in the current format.
RunsTable readRunsCsv(const std::filesystem::path& path);

/// Text of a curve file (see the file comment).
std::string curveCsv(std::span<const double> curve);
/// Reads a curve file written by curveCsv(): one explored fraction per iteration. Throws
/// InputError naming the file (and the line) when it is missing, does not start with the header
/// line, or a line is not a number in [0, 1]. A last line without newline is accepted.
std::vector<double> readCurveCsv(const std::filesystem::path& path);

/// Opens `dir` for a batch of the sweep whose file text is `sweep_text` and returns the runs
/// already done there (see the file comment; first occurrence kept when an id appears twice).
/// A missing or empty `dir` is created with sweep.yaml, a header-only runs.csv and curves/.
/// Otherwise, without `resume`: InputError (results are never overwritten); with `resume`:
/// InputError when its sweep.yaml differs from `sweep_text`, else runs.csv is repaired if needed.
/// `repaired` (optional) receives how many rows were dropped. Throws OutputError on write errors.
std::vector<RunRecord> openBatchDirectory(const std::filesystem::path& dir,
                                          std::string_view sweep_text, bool resume,
                                          int* repaired = nullptr);

/// Exclusive hold of a batch directory by one writer, so that two batches (say a --resume started
/// while the first still runs) cannot both append to it: flock(2) on the directory itself, which
/// the kernel releases when the holder exits in any way, kill -9 included (nothing stale to clean
/// up). Creates `dir` when missing. Throws InputError when another holder has it, OutputError when
/// the directory cannot be created or opened. On a file system without flock support the batch
/// still runs: held() is false and unavailable() says why, for a warning.
class BatchLock {
 public:
  explicit BatchLock(const std::filesystem::path& dir);
  ~BatchLock();
  BatchLock(const BatchLock&) = delete;
  BatchLock& operator=(const BatchLock&) = delete;
  bool held() const { return fd_ >= 0; }
  const std::string& unavailable() const { return unavailable_; }

 private:
  int fd_ = -1;
  std::string unavailable_;
};

/// Records a finished run durably: curve file, then its runs.csv row. Throws OutputError.
void appendRun(const std::filesystem::path& dir, const RunResult& result);

/// Appends `line` (which must end in '\n') to `path` with one write(2) call and fdatasync, so
/// the file never holds a partial line unless the process dies inside write(2). Throws OutputError.
void appendLineDurably(const std::filesystem::path& path, std::string_view line);

/// A finished or partial batch directory, as merge reads it.
struct BatchDirectory {
  std::string sweep_text;
  RunsTable runs;
  std::vector<std::string> missing_curves;  ///< ids with a row but no curve file
};
/// Reads sweep.yaml and runs.csv of `dir` and checks the curve files. Throws InputError.
BatchDirectory readBatchDirectory(const std::filesystem::path& dir);

/// Writes a merged directory: `dir` must be missing or empty (InputError otherwise); gets
/// sweep.yaml, runs.csv with `records` sorted by run index, and the curve file of each record
/// copied from its source directory `sources[i]` (parallel to `records`).
void writeMergedDirectory(const std::filesystem::path& dir, std::string_view sweep_text,
                          std::span<const RunRecord> records,
                          std::span<const std::filesystem::path> sources);

}  // namespace dc::io
