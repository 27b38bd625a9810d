#include "discoverage/io/read_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "discoverage/io/errors.hpp"

namespace dc::io {
namespace {

template <class Buffer>
Buffer readWhole(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(name, "file does not exist");
  if (!std::filesystem::is_regular_file(status)) throw InputError(name, "not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(name, "cannot determine file size: " + ec.message());
  if (size > static_cast<std::uintmax_t>(kMaxFileBytes))
    throw InputError(name, "file is larger than the limit of " + std::to_string(kMaxFileBytes) +
                               " bytes");

  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name, std::string("cannot open file: ") + std::strerror(errno));
  Buffer buffer(static_cast<std::size_t>(size), {});
  in.read(reinterpret_cast<char*>(buffer.data()), static_cast<std::streamsize>(buffer.size()));
  // The size came from a stat; a file shrinking underneath us is a read error, not a short map.
  if (in.gcount() != static_cast<std::streamsize>(buffer.size()))
    throw InputError(name, "read error (file changed while reading?)");
  return buffer;
}

}  // namespace

std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path) {
  return readWhole<std::vector<std::uint8_t>>(path);
}

std::string readFileText(const std::filesystem::path& path) { return readWhole<std::string>(path); }

}  // namespace dc::io
