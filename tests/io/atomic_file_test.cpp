#include "discoverage/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/read_file.hpp"
#include "io_test_util.hpp"

namespace dc::io {
namespace {

std::size_t entryCount(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritesAndReplacesWithoutLeftovers) {
  test::ScratchDir dir;
  const auto path = dir / "out.bin";
  writeFileAtomic(path, std::string_view("first"));
  EXPECT_EQ(readFileText(path), "first");
  const std::vector<std::uint8_t> bytes{0, 1, 2, 255};
  writeFileAtomic(path, bytes);
  EXPECT_EQ(readFileBytes(path), bytes);
  writeFileAtomic(path, std::string_view(""));
  EXPECT_EQ(readFileText(path), "");
  EXPECT_EQ(entryCount(dir.path()), 1u);  // no temporary files left behind
}

TEST(AtomicFile, FailureLeavesTargetAndDirectoryUntouched) {
  test::ScratchDir dir;
  // The target is a non-empty directory, so the final rename must fail.
  std::filesystem::create_directories(dir / "target" / "child");
  try {
    writeFileAtomic(dir / "target", std::string_view("data"));
    ADD_FAILURE() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "target").string()), std::string::npos);
  }
  EXPECT_TRUE(std::filesystem::is_directory(dir / "target" / "child"));
  EXPECT_EQ(entryCount(dir.path()), 1u);

  EXPECT_THROW(writeFileAtomic(dir / "missing_dir" / "f.txt", std::string_view("x")), OutputError);
}

TEST(ReadFile, ErrorsNameTheFile) {
  test::ScratchDir dir;
  test::expectInputError([&] { readFileBytes(dir / "absent"); },
                         {(dir / "absent").string(), "does not exist"});
  test::expectInputError([&] { readFileBytes(dir.path()); },
                         {dir.path().string(), "not a regular file"});
}

}  // namespace
}  // namespace dc::io
