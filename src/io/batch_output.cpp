#include "discoverage/io/batch_output.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <limits>
#include <cstring>
#include <numeric>
#include <system_error>
#include <unordered_set>

#include "discoverage/io/atomic_file.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/file_stream.hpp"
#include "discoverage/io/read_file.hpp"
#include "csv_line.hpp"
#include "number_text.hpp"

namespace dc::io {
namespace {

constexpr std::string_view kHeader =
    "run_id,index,map,strategy,strategy_name,team_size,range_m,speed_m_per_it,robot_radius_m,"
    "dynamics,"
    "start_index,seed,starts,status,iterations,it50,it90,it95,it99,it100,explored_fraction,path_"
    "length_m,"
    "unemployed_robot_iterations,wall_time_s,comm_model,comm_range_m,comm_loss,comm_latency_it,"
    "team_known_iteration,messages_sent";
constexpr std::size_t kColumns = 30;
// runs.csv before communication became a sweep axis: the first 24 columns; read as ideal runs.
constexpr std::string_view kHeaderWithoutComm = kHeader.substr(0, kHeader.find(",comm_model"));
constexpr std::size_t kColumnsWithoutComm = 24;

std::string rangeText(double metres) {
  return std::isinf(metres) ? std::string("inf") : detail::formatDouble(metres);
}
std::optional<double> parseRange(std::string_view text) {
  if (text == "inf") return std::numeric_limits<double>::infinity();
  const auto v = detail::parseFiniteDouble(text);
  if (!v || *v < 0.0) return std::nullopt;
  return v;
}

void appendField(std::string& out, std::string_view field) {
  if (field.find_first_of(",\"\n") == std::string_view::npos) {
    out += field;
    return;
  }
  out += '"';
  for (const char ch : field) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
}

template <class T>
std::optional<T> parseWhole(std::string_view t) {
  T v{};
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) return std::nullopt;
  return v;
}

std::string startsText(const std::vector<Vec2>& starts) {
  std::string out;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    if (i > 0) out += ';';
    out += detail::formatDouble(starts[i].x) + " " + detail::formatDouble(starts[i].y);
  }
  return out;
}

std::optional<std::vector<Vec2>> parseStarts(std::string_view text) {
  std::vector<Vec2> out;
  if (text.empty()) return out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find(';', pos), text.size());
    const std::string_view item = text.substr(pos, end - pos);
    const std::size_t space = item.find(' ');
    if (space == std::string_view::npos) return std::nullopt;
    const auto x = detail::parseFiniteDouble(item.substr(0, space));
    const auto y = detail::parseFiniteDouble(item.substr(space + 1));
    if (!x || !y) return std::nullopt;
    out.push_back({*x, *y});
    pos = end + 1;
  }
  return out;
}

[[noreturn]] void systemFail(const std::filesystem::path& path, const char* what, int err) {
  throw OutputError(path.string() + ": " + what + ": " + std::strerror(err));
}

bool isEmptyOrMissing(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return true;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(dir.string(), "exists and is not a directory");
  return std::filesystem::is_empty(dir, ec);
}

void createFresh(const std::filesystem::path& dir, std::string_view sweep_text) {
  std::error_code ec;
  std::filesystem::create_directories(dir / "curves", ec);
  if (ec) throw OutputError(dir.string() + ": cannot create the output directory: " + ec.message());
  writeFileAtomic(runsCsvPath(dir), std::string(kHeader) + "\n");
  // Written last: a directory with sweep.yaml is a complete (if empty) batch directory.
  writeFileAtomic(sweepCopyPath(dir), sweep_text);
}

void writeRuns(const std::filesystem::path& path, std::span<const RunRecord> records) {
  std::string text = std::string(kHeader) + "\n";
  for (const RunRecord& r : records) text += runsCsvRow(r);
  writeFileAtomic(path, text);
}

// A kill during writeFileAtomic leaves its temporary file (".<name>.tmp.<pid>.<n>") behind; a
// resumed batch is the only writer of its directory, so any such file is stale.
void removeStaleTemporaries(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos)
      std::filesystem::remove(entry.path(), ec);
  }
}

// What createFresh() leaves when killed before it wrote sweep.yaml: at most an empty curves/,
// a header-only runs.csv and temporaries.
bool startedButEmpty(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool temporary =
        name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos;
    const bool empty_curves = name == "curves" && std::filesystem::is_directory(entry.path(), ec) &&
                              std::filesystem::is_empty(entry.path(), ec);
    const bool header_only =
        name == "runs.csv" && std::filesystem::file_size(entry.path(), ec) <= kHeader.size() + 1;
    if (!temporary && !empty_curves && !header_only) return false;
  }
  return !ec;
}

}  // namespace

std::filesystem::path sweepCopyPath(const std::filesystem::path& dir) {
  return dir / "sweep.yaml";
}
std::filesystem::path runsCsvPath(const std::filesystem::path& dir) {
  return dir / "runs.csv";
}
std::filesystem::path curvePath(const std::filesystem::path& dir, std::string_view run_id) {
  return dir / "curves" / (std::string(run_id) + ".csv");
}

std::string runsCsvHeader() {
  return std::string(kHeader) + "\n";
}

std::string runsCsvRow(const RunRecord& r) {
  std::string out;
  auto field = [&](std::string_view f) {
    if (!out.empty()) out += ',';
    appendField(out, f);
  };
  field(r.id);
  field(std::to_string(r.index));
  field(r.map);
  field(r.strategy);
  field(r.strategy_name);
  field(std::to_string(r.team_size));
  field(detail::formatDouble(r.range));
  field(detail::formatDouble(r.speed));
  field(detail::formatDouble(r.robot_radius));
  field(r.dynamics);
  field(std::to_string(r.start));
  field(std::to_string(r.seed));
  field(startsText(r.starts));
  field(toString(r.outcome));
  field(std::to_string(r.iterations));
  for (const int it : r.iterations_to) field(it < 0 ? std::string() : std::to_string(it));
  field(detail::formatDouble(r.explored_fraction));
  field(detail::formatDouble(r.path_length_m));
  field(std::to_string(r.unemployed_robot_iterations));
  field(detail::formatDouble(r.wall_time_s));
  field(toString(r.comm_model));
  field(rangeText(r.comm_range));
  field(detail::formatDouble(r.comm_loss));
  field(std::to_string(r.comm_latency));
  field(r.team_known_iteration < 0 ? std::string() : std::to_string(r.team_known_iteration));
  field(std::to_string(r.messages_sent));
  return out + "\n";
}

namespace {

std::optional<RunRecord> parseRow(std::string_view line, std::size_t columns) {
  const auto fields = detail::splitCsvLine(line);
  if (!fields || fields->size() != columns) return std::nullopt;
  const std::vector<std::string>& f = *fields;
  RunRecord r;
  r.id = f[0];
  r.map = f[2];
  r.strategy = f[3];
  r.strategy_name = f[4];
  r.dynamics = f[9];
  const auto index = parseWhole<std::size_t>(f[1]);
  const auto team = parseWhole<int>(f[5]);
  const auto range = detail::parseFiniteDouble(f[6]);
  const auto speed = detail::parseFiniteDouble(f[7]);
  const auto radius = detail::parseFiniteDouble(f[8]);
  const auto start = parseWhole<int>(f[10]);
  const auto seed = parseWhole<std::uint64_t>(f[11]);
  const auto starts = parseStarts(f[12]);
  const auto outcome = parseRunOutcome(f[13]);
  const auto iterations = parseWhole<int>(f[14]);
  const auto explored = detail::parseFiniteDouble(f[20]);
  const auto path = detail::parseFiniteDouble(f[21]);
  const auto unemployed = parseWhole<long long>(f[22]);
  const auto wall = detail::parseFiniteDouble(f[23]);
  if (r.id.empty() || !index || !team || !range || !speed || !radius || !start || !seed ||
      !starts || !outcome || !iterations || !explored || !path || !unemployed || !wall)
    return std::nullopt;
  for (std::size_t i = 0; i < r.iterations_to.size(); ++i) {
    if (f[15 + i].empty()) {
      r.iterations_to[i] = -1;
      continue;
    }
    const auto it = parseWhole<int>(f[15 + i]);
    if (!it || *it < 0) return std::nullopt;
    r.iterations_to[i] = *it;
  }
  r.index = *index;
  r.team_size = *team;
  r.range = *range;
  r.speed = *speed;
  r.robot_radius = *radius;
  r.start = *start;
  r.seed = *seed;
  r.starts = *starts;
  r.outcome = *outcome;
  r.iterations = *iterations;
  r.explored_fraction = *explored;
  r.path_length_m = *path;
  r.unemployed_robot_iterations = *unemployed;
  r.wall_time_s = *wall;
  if (columns == kColumnsWithoutComm) {
    r.team_known_iteration = r.iterations_to[3];
    return r;
  }
  const auto model = parseCommModel(f[24]);
  const auto comm_range = parseRange(f[25]);
  const auto loss = detail::parseFiniteDouble(f[26]);
  const auto latency = parseWhole<int>(f[27]);
  const auto known = f[28].empty() ? std::optional<int>(-1) : parseWhole<int>(f[28]);
  const auto messages = parseWhole<long long>(f[29]);
  if (!model || !comm_range || !loss || *loss < 0.0 || *loss > 1.0 || !latency || *latency < 0 ||
      !known || !messages)
    return std::nullopt;
  r.comm_model = *model;
  r.comm_range = *comm_range;
  r.comm_loss = *loss;
  r.comm_latency = *latency;
  r.team_known_iteration = *known;
  r.messages_sent = *messages;
  return r;
}

}  // namespace

std::optional<RunRecord> parseRunsCsvRow(std::string_view line) {
  return parseRow(line, kColumns);
}

RunsTable readRunsCsv(const std::filesystem::path& path) {
  RunsTable table;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return table;
  const std::string text = readFileText(path);
  std::size_t pos = 0;
  bool header = true;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      table.partial_last_line = true;
      break;
    }
    const std::string_view line(text.data() + pos, nl - pos);
    pos = nl + 1;
    if (header) {
      if (line == kHeaderWithoutComm)
        table.without_comm = true;
      else if (line != kHeader)
        throw InputError(path.string(), "not a runs.csv of this version (unexpected header)", 1);
      header = false;
      continue;
    }
    if (auto r = parseRow(line, table.without_comm ? kColumnsWithoutComm : kColumns))
      table.records.push_back(std::move(*r));
    else
      ++table.malformed_lines;
  }
  if (header && !text.empty() && !table.partial_last_line)
    throw InputError(path.string(), "not a runs.csv of this version (no header)", 1);
  return table;
}

std::string curveCsv(std::span<const double> curve) {
  std::string out = "explored_fraction\n";
  for (const double v : curve) out += detail::formatDouble(v) + "\n";
  return out;
}

std::vector<double> readCurveCsv(const std::filesystem::path& path) {
  const std::string text = readFileText(path);
  constexpr std::string_view kCurveHeader = "explored_fraction";
  std::vector<double> out;
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    const std::size_t nl = std::min(text.find('\n', pos), text.size());
    const std::string_view line(text.data() + pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (line_no == 1) {
      if (line != kCurveHeader)
        throw InputError(path.string(),
                         "not a curve file: expected the header 'explored_fraction'", 1, 1);
      continue;
    }
    const auto v = detail::parseFiniteDouble(line);
    if (!v || *v < 0.0 || *v > 1.0)
      throw InputError(path.string(),
                       "expected the explored fraction of iteration " +
                           std::to_string(line_no - 2) + " (a number in [0, 1]), got '" +
                           std::string(line.substr(0, 40)) + "'",
                       line_no, 1);
    out.push_back(*v);
  }
  if (line_no == 0)
    throw InputError(path.string(), "empty curve file: expected the header 'explored_fraction'");
  return out;
}

std::vector<RunRecord> openBatchDirectory(const std::filesystem::path& dir,
                                          std::string_view sweep_text, bool resume, int* repaired) {
  if (repaired) *repaired = 0;
  if (isEmptyOrMissing(dir)) {
    createFresh(dir, sweep_text);
    return {};
  }
  if (!resume)
    throw InputError(dir.string(),
                     "the output directory is not empty; pass --resume to continue that batch, "
                     "or choose a new directory (results are never overwritten)");
  std::error_code ec;
  if (!std::filesystem::exists(sweepCopyPath(dir), ec)) {
    if (!startedButEmpty(dir))
      throw InputError(dir.string(),
                       "not a batch directory (no sweep.yaml); choose a new directory");
    createFresh(dir, sweep_text);  // killed while it was being created: nothing to keep
    return {};
  }
  if (readFileText(sweepCopyPath(dir)) != sweep_text)
    throw InputError(sweepCopyPath(dir).string(),
                     "this batch was started with a different sweep file; resume with that file or "
                     "use a new --out");
  std::filesystem::create_directories(dir / "curves", ec);
  if (ec) throw OutputError((dir / "curves").string() + ": cannot create: " + ec.message());
  removeStaleTemporaries(dir);
  removeStaleTemporaries(dir / "curves");

  RunsTable table = readRunsCsv(runsCsvPath(dir));
  std::vector<RunRecord> kept;
  std::unordered_set<std::string> ids;
  int dropped = table.malformed_lines + (table.partial_last_line ? 1 : 0);
  for (RunRecord& r : table.records) {
    if (!std::filesystem::exists(curvePath(dir, r.id), ec) || !ids.insert(r.id).second) {
      ++dropped;
      continue;
    }
    kept.push_back(std::move(r));
  }
  const bool missing_file = !std::filesystem::exists(runsCsvPath(dir), ec);
  // Rows are appended in the current format, so an older file is rewritten in it first.
  if (dropped > 0 || missing_file || table.without_comm) writeRuns(runsCsvPath(dir), kept);
  if (repaired) *repaired = dropped;
  return kept;
}

BatchLock::BatchLock(const std::filesystem::path& dir) {
  createDirectories(dir);
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) systemFail(dir, "cannot open the output directory", errno);
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw InputError(dir.string(),
                       "another batch is writing this directory; wait for it to finish (then "
                       "--resume if needed) or choose another --out");
    unavailable_ = std::strerror(err);  // e.g. a network file system without flock
  }
}

BatchLock::~BatchLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the lock
}

void appendLineDurably(const std::filesystem::path& path, std::string_view line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) systemFail(path, "cannot open for appending", errno);
  // One write(2) normally writes the whole line; a short write (disk full, signal) is completed
  // or reported, and a line left incomplete by a crash is dropped on resume.
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      systemFail(path, "append failed", err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fdatasync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    systemFail(path, "fdatasync failed", err);
  }
  if (::close(fd) != 0) systemFail(path, "close failed", errno);
}

void appendRun(const std::filesystem::path& dir, const RunResult& result) {
  writeFileAtomic(curvePath(dir, result.record.id), curveCsv(result.curve));
  appendLineDurably(runsCsvPath(dir), runsCsvRow(result.record));
}

BatchDirectory readBatchDirectory(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::exists(sweepCopyPath(dir), ec))
    throw InputError(dir.string(), "not a batch directory (no sweep.yaml)");
  BatchDirectory out;
  out.sweep_text = readFileText(sweepCopyPath(dir));
  out.runs = readRunsCsv(runsCsvPath(dir));
  for (const RunRecord& r : out.runs.records)
    if (!std::filesystem::exists(curvePath(dir, r.id), ec)) out.missing_curves.push_back(r.id);
  return out;
}

void writeMergedDirectory(const std::filesystem::path& dir, std::string_view sweep_text,
                          std::span<const RunRecord> records,
                          std::span<const std::filesystem::path> sources) {
  if (!isEmptyOrMissing(dir))
    throw InputError(dir.string(),
                     "the merge output directory is not empty (results are never overwritten)");
  createFresh(dir, sweep_text);
  std::vector<std::size_t> order(records.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return records[a].index < records[b].index; });
  std::vector<RunRecord> sorted;
  for (const std::size_t i : order) {
    writeFileAtomic(curvePath(dir, records[i].id),
                    readFileBytes(curvePath(sources[i], records[i].id)));
    sorted.push_back(records[i]);
  }
  writeRuns(runsCsvPath(dir), sorted);
}

}  // namespace dc::io
