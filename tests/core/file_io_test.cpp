// SPDX-License-Identifier: Apache-2.0
#include "ssr/core/file_io.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <functional>
#include <future>

#include "ssr/core/error.hpp"
#include "support/test_support.hpp"

namespace ssr {

TEST(FileIo, AtomicWriteReplacesContentAndLeavesNoTempFile) {
  const auto dir = test_support::absent_scratch_path("file_io_atomic");
  const auto file = dir / "nested" / "out.txt";
  write_file_atomic(file, "first");
  write_file_atomic(file, "second");
  EXPECT_EQ(read_file(file), "second");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(file.parent_path()))
    ++entries;
  EXPECT_EQ(entries, 1);
  std::filesystem::remove_all(dir);
}

TEST(FileIo, AppendLineAddsNewlines) {
  const auto file = test_support::scratch_dir("file_io_append_lines") / "append.jsonl";
  std::filesystem::remove(file);
  append_line(file, "{\"a\":1}");
  append_line(file, "{\"a\":2}");
  EXPECT_EQ(read_file(file), "{\"a\":1}\n{\"a\":2}\n");
  std::filesystem::remove(file);
}

TEST(FileIo, MissingFileErrorNamesThePath) {
  try {
    read_file("/nonexistent/dir/scene.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/scene.json"), std::string::npos);
  }
}

namespace {

using test_support::error_of;

int entries(const std::filesystem::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace

TEST(FileIo, CharacterDevicesAreWrittenThroughNeverReplaced) {
  write_file_atomic("/dev/null", "discarded");
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null was replaced by a regular file";
  // A full device reports its real cause instead of success.
  const std::string message = error_of([] { write_file_atomic("/dev/full", "x"); });
  EXPECT_NE(message.find("/dev/full: cannot write: No space left on device"), std::string::npos)
      << message;
  EXPECT_NE(error_of([] { append_line("/dev/full", "x"); }).find("No space left on device"),
            std::string::npos);
}

TEST(FileIo, DirectoriesFifosAndBadParentsAreRefusedAndLeaveNoTempFile) {
  const auto dir = test_support::scratch_dir("file_io_special");
  std::filesystem::create_directories(dir / "sub");
  EXPECT_NE(error_of([&] { write_file_atomic(dir / "sub", "x"); }).find("Is a directory"),
            std::string::npos);
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  EXPECT_NE(error_of([&] { write_file_atomic(dir / "fifo", "x"); }).find("refusing to replace it"),
            std::string::npos);
  write_file_atomic(dir / "file", "x");
  EXPECT_NE(error_of([&] {
              write_file_atomic(dir / "file" / "child.json", "x");
            }).find("Not a directory"),
            std::string::npos);
  EXPECT_NE(error_of([&] { make_directories(dir / "file"); }).find("cannot create directory"),
            std::string::npos);
  EXPECT_EQ(entries(dir), 3);  // sub, fifo, file: no *.tmp.* left behind
  struct stat st {};
  ASSERT_EQ(::stat((dir / "fifo").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  std::filesystem::remove_all(dir);
}

TEST(FileIo, ASymbolicLinkKeepsPointingAtTheNewContent) {
  const auto dir = test_support::scratch_dir("file_io_link");
  write_file_atomic(dir / "target.json", "old");
  std::filesystem::create_symlink("target.json", dir / "link.json");
  write_file_atomic(dir / "link.json", "new");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.json"));
  EXPECT_EQ(read_file(dir / "target.json"), "new");
  EXPECT_EQ(entries(dir), 2);
  std::filesystem::remove_all(dir);
}

TEST(FileIo, AppendWritesALargeRecordWhole) {
  const auto dir = test_support::scratch_dir("file_io_append");
  const std::string big(3 << 20, 'r');
  append_line(dir / "r.jsonl", "a");
  append_line(dir / "r.jsonl", big);
  EXPECT_EQ(read_file(dir / "r.jsonl"), "a\n" + big + "\n");
  std::filesystem::remove_all(dir);
}

TEST(FileIo, OnlyRegularFilesAreReadAndTheirKindIsNamed) {
  const auto dir = test_support::scratch_dir("file_io_read_kinds");
  EXPECT_EQ(error_of([&] { read_file(dir); }),
            dir.string() + ": cannot read: a directory, not a regular file");
  // /dev/zero read until std::bad_alloc (exit 3).
  EXPECT_EQ(error_of([&] { read_file("/dev/zero"); }),
            "/dev/zero: cannot read: a character device, not a regular file");
  // A FIFO with no writer blocked the open forever; if it blocks again, a writer opened after
  // 5 s releases it so that the test fails instead of hanging.
  const auto fifo = dir / "pipe.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto reading = std::async(std::launch::async, [&] { return error_of([&] { read_file(fifo); }); });
  if (reading.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
    ADD_FAILURE() << "read_file blocked on a FIFO";
    const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) ::close(fd);
  }
  EXPECT_EQ(reading.get(), fifo.string() + ": cannot read: a FIFO, not a regular file");
  std::filesystem::remove_all(dir);
}

TEST(FileIo, ANameThatFitsIsWrittenHoweverLongTheTempSuffix) {
  // A 250-byte output name was refused: its temporary file's name exceeded 255 bytes.
  const auto dir = test_support::scratch_dir("file_io_long_name");
  const auto file = dir / (std::string(245, 'n') + ".json");
  write_file_atomic(file, "x");
  EXPECT_EQ(read_file(file), "x");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);  // no temporary file left
  std::filesystem::remove_all(dir);
}

TEST(FileIo, AFileLargerThanItsCapIsRefusedBeforeItIsRead) {
  const auto dir = test_support::scratch_dir("file_io_read_cap");
  write_file_atomic(dir / "f", "12345678901");
  EXPECT_EQ(read_file(dir / "f", 11), "12345678901");
  EXPECT_EQ(error_of([&] { read_file(dir / "f", 10); }),
            (dir / "f").string() + ": larger than 10 bytes, the most this input may have");
  std::filesystem::remove_all(dir);
}

}  // namespace ssr
