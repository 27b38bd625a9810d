#include "discoverage/io/atomic_file.hpp"

#include "discoverage/io/file_stream.hpp"

namespace dc::io {

// One write path for whole files and streams alike: temporary file, fsync, rename, fsync of the
// directory (AtomicFileStream::commit).
void writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  AtomicFileStream out(path);
  out.write(bytes);
  out.commit();
}

void writeFileAtomic(const std::filesystem::path& path, std::string_view text) {
  writeFileAtomic(path, std::span<const std::uint8_t>(
                            reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace dc::io
