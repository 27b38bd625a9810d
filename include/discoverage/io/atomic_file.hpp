#pragma once
// Atomic file replacement: readers see either the old file or the complete new one, never a
// partially written file, even if the process dies mid-write.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

namespace dc::io {

/// Writes `bytes` to `path` atomically: the data goes to a new temporary file in the same
/// directory (so the rename cannot cross file systems), is flushed to disk (fsync), renamed over
/// `path`, and the directory is flushed too, so the new entry survives a crash (this is
/// AtomicFileStream of file_stream.hpp written in one piece: one write path). The new file gets the usual permissions (0666 minus the umask).
/// On any failure the temporary file is removed, `path` is left as it was, and OutputError
/// naming `path` and the system error is thrown. The parent directory must exist.
void writeFileAtomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

/// Text overload of writeFileAtomic (bytes written verbatim, no newline translation).
void writeFileAtomic(const std::filesystem::path& path, std::string_view text);

}  // namespace dc::io
