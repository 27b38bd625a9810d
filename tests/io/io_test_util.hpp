#pragma once
// Helpers for the io tests: scratch directories, file writing and error-message checks.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

#include "discoverage/io/errors.hpp"

namespace dc::test {

/// A fresh directory under the system temp dir, removed with everything in it on destruction.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string leaf = "discoverage_io_";
    if (info) leaf += std::string(info->test_suite_name()) + "_" + info->name();
    leaf += "_" + std::to_string(::getpid());
    path_ = std::filesystem::temp_directory_path() / leaf;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline void writeFile(const std::filesystem::path& p, std::string_view content) {
  std::ofstream out(p, std::ios::binary);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
}
inline void writeFile(const std::filesystem::path& p, const std::vector<std::uint8_t>& content) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(content.data()),
            static_cast<std::streamsize>(content.size()));
}

inline std::vector<std::uint8_t> bytesOf(std::string_view s) {
  return std::vector<std::uint8_t>(s.begin(), s.end());
}

/// Runs `f`, expects an InputError whose message contains every string in `parts`; returns it.
inline std::string expectInputError(const std::function<void()>& f,
                                    std::initializer_list<std::string_view> parts) {
  try {
    f();
  } catch (const io::InputError& e) {
    const std::string what = e.what();
    for (std::string_view p : parts)
      EXPECT_NE(what.find(p), std::string::npos) << "message \"" << what << "\" lacks \"" << p
                                                  << "\"";
    return what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return {};
}

/// Directory holding the checked-in io test data (tests/data/io).
inline std::filesystem::path ioTestData() {
  const char* env = std::getenv("DISCOVERAGE_TEST_DATA");
  return std::filesystem::path(env ? env : "tests/data") / "io";
}

/// Directory of the bundled maps (data/maps), found next to tests/data.
inline std::filesystem::path bundledMaps() {
  const char* env = std::getenv("DISCOVERAGE_TEST_DATA");
  std::filesystem::path data = std::filesystem::path(env ? env : "tests/data").lexically_normal();
  if (!data.has_filename()) data = data.parent_path();  // trailing '/'
  return data.parent_path().parent_path() / "data" / "maps";
}

}  // namespace dc::test
