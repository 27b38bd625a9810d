#pragma once
// Output that is produced piece by piece (e.g. an animation encoded frame by frame) yet must still
// appear atomically, and creating output directories.

#include <cstdint>
#include <filesystem>
#include <span>

namespace dc::io {

/// Creates `dir` and its parents if needed. Throws OutputError naming the directory.
void createDirectories(const std::filesystem::path& dir);

/// A file written in pieces to a temporary file next to `path` and renamed over `path` by commit()
/// (after fsync of the file; the directory is fsynced after the rename), so readers never see a
/// partial file and a committed file survives a crash. Destroyed without commit(), the temporary
/// file is removed and `path` stays as it was. Throws OutputError naming `path` on any failure.
class AtomicFileStream {
 public:
  explicit AtomicFileStream(const std::filesystem::path& path);
  ~AtomicFileStream();
  AtomicFileStream(const AtomicFileStream&) = delete;
  AtomicFileStream& operator=(const AtomicFileStream&) = delete;

  void write(std::span<const std::uint8_t> bytes);
  void commit();
  std::uint64_t bytesWritten() const { return written_; }

 private:
  std::filesystem::path path_, tmp_;
  int fd_ = -1;
  bool committed_ = false;
  std::uint64_t written_ = 0;
};

}  // namespace dc::io
