#include "discoverage/io/file_stream.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include "discoverage/io/errors.hpp"

namespace dc::io {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const char* what, int err) {
  throw OutputError(path.string() + ": " + what + ": " + std::strerror(err));
}

}  // namespace

void createDirectories(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError(dir.string() + ": cannot create the directory: " + ec.message());
}

AtomicFileStream::AtomicFileStream(const std::filesystem::path& path) : path_(path) {
  if (path.filename().empty()) throw OutputError(path.string() + ": not a file name");
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; fd_ < 0; ++attempt) {
    tmp_ = dir / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                  std::to_string(counter.fetch_add(1)));
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && (errno != EEXIST || attempt > 100)) {
      const int err = errno;
      tmp_.clear();
      fail(path, "cannot create temporary file", err);
    }
  }
}

AtomicFileStream::~AtomicFileStream() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
}

void AtomicFileStream::write(std::span<const std::uint8_t> bytes) {
  if (committed_ || fd_ < 0) throw OutputError(path_.string() + ": write after commit");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path_, "write failed", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  written_ += bytes.size();
}

void AtomicFileStream::commit() {
  if (committed_ || fd_ < 0) throw OutputError(path_.string() + ": committed twice");
  if (::fsync(fd_) != 0) fail(path_, "fsync failed", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(path_, "close failed", errno);
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail(path_, "rename failed", errno);
  committed_ = true;
  // The new directory entry must survive a crash too. The file is already visible under its
  // name, so a failure here is reported but undoes nothing.
  const std::filesystem::path dir = path_.has_parent_path() ? path_.parent_path() : ".";
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd < 0) fail(dir, "cannot open the directory to fsync it", errno);
  const int synced = ::fsync(dir_fd);
  const int err = errno;
  ::close(dir_fd);
  if (synced != 0) fail(dir, "fsync of the directory failed", err);
}

}  // namespace dc::io
