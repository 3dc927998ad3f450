// SPDX-License-Identifier: Apache-2.0
#include "ssr/reasoning/cache_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "ssr/core/error.hpp"
#include "ssr/core/file_io.hpp"
#include "support/test_support.hpp"

namespace ssr::reasoning {
namespace {

using namespace std::chrono_literals;

struct CacheFileTest : ::testing::Test {
  std::filesystem::path path =
      test_support::scratch_dir("cache_file_test") /
      (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".jsonl");
  FakeClock clock;
  void SetUp() override { std::filesystem::remove(path); }
  void TearDown() override { std::filesystem::remove(path); }
};

TEST_F(CacheFileTest, MissingFileIsEmpty) {
  CacheFile f(path);
  const auto c = f.load(clock, 24h);
  EXPECT_TRUE(c.records.empty());
  EXPECT_EQ(c.garbage_lines, 0u);
}

TEST_F(CacheFileTest, AppendedRecordsReloadWithTheirTimestamps) {
  {
    CacheFile f(path);
    f.append({"k1", {{"category", "bed"}}, clock.now()});
    f.append({"k2", {{"score", 0.5}, {"reason", "r"}}, clock.now() - 1h});
  }
  CacheFile f(path);
  const auto c = f.load(clock, 24h);
  ASSERT_EQ(c.records.size(), 2u);
  EXPECT_EQ(c.records[0].key, "k1");
  EXPECT_EQ(c.records[0].value["category"], "bed");
  EXPECT_EQ(c.records[1].stored_at, clock.now() - 1h);
  EXPECT_EQ(c.records[1].value["score"], 0.5);
}

TEST_F(CacheFileTest, ExpiredRecordsAreDroppedOnLoad) {
  {
    CacheFile f(path);
    f.append({"old", {{"category", "bed"}}, clock.now()});
  }
  clock.advance(25h);
  CacheFile f(path);
  const auto c = f.load(clock, 24h);
  EXPECT_TRUE(c.records.empty());
  EXPECT_EQ(c.expired, 1u);
}

TEST_F(CacheFileTest, TornLastLineAndGarbageAreSkippedAndCounted) {
  {
    CacheFile f(path);
    f.append({"good", {{"category", "bed"}}, clock.now()});
  }
  {
    std::ofstream out(path, std::ios::app);
    out << "this is not json\n";
    out << "{\"key\": 5, \"time_ms\": 1, \"value\": 1}\n";  // wrong types
    out << "[1, 2]\n";
    out << "{\"key\": \"torn\", \"time_ms\": 864";        // interrupted write, no newline
  }
  CacheFile f(path);
  const auto c = f.load(clock, 24h);
  ASSERT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.records[0].key, "good");
  EXPECT_EQ(c.garbage_lines, 4u);
  EXPECT_TRUE(c.torn_tail);
  // The next append starts on a fresh line, so it survives the next reload.
  f.append({"after", {{"category", "sofa"}}, clock.now()});
  CacheFile again(path);
  const auto d = again.load(clock, 24h);
  ASSERT_EQ(d.records.size(), 2u);
  EXPECT_EQ(d.records[1].key, "after");
  EXPECT_EQ(d.garbage_lines, 4u);
  EXPECT_FALSE(d.torn_tail);
}

TEST_F(CacheFileTest, AppendWithoutLoadAlsoRepairsATornTail) {
  write_file_atomic(path, "{\"key\": \"x\"");
  CacheFile f(path);
  f.append({"k", {{"category", "bed"}}, clock.now()});
  const auto c = CacheFile(path).load(clock, 24h);
  ASSERT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.garbage_lines, 1u);
}

TEST_F(CacheFileTest, RefusesAFileThatIsNotACacheAndLeavesItUntouched) {
  const std::string scene = "{\n  \"format\": \"ssr-scene/1\",\n  \"name\": \"house\"\n}\n";
  write_file_atomic(path, scene);
  CacheFile loader(path);
  try {
    loader.load(clock, 24h);
    FAIL() << "a scene file was accepted as a cache";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a reasoning cache"), std::string::npos) << e.what();
  }
  CacheFile appender(path);
  EXPECT_THROW(appender.append({"k", {{"category", "bed"}}, clock.now()}), Error);
  EXPECT_EQ(read_file(path), scene);
}

TEST_F(CacheFileTest, ADirectoryIsRefusedWithItsRealCause) {
  std::filesystem::create_directories(path);
  try {
    CacheFile(path).load(clock, 24h);
    FAIL() << "a directory was accepted as a cache";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read: a directory, not a regular file"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(path);
}

TEST_F(CacheFileTest, DeeplyNestedLinesAreGarbageNotACrash) {
  {
    CacheFile f(path);
    f.append({"good", {{"category", "bed"}}, clock.now()});
  }
  append_line(path, "{\"key\":\"deep\",\"time_ms\":1,\"value\":" + std::string(100000, '[') + "}");
  const auto c = CacheFile(path).load(clock, 24h);
  ASSERT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.garbage_lines, 1u);
}

TEST_F(CacheFileTest, ATimeTheClockCannotHoldIsGarbageNotAnOverflow) {
  // fuzz_cache (UBSan): time_ms 1.7e18 overflowed the conversion to the clock's nanoseconds.
  {
    CacheFile f(path);
    f.append({"good", {{"category", "bed"}}, clock.now()});
  }
  append_line(path, R"({"key":"far","time_ms":1700000000000000000,"value":{"category":"bed"}})");
  append_line(path, R"({"key":"far","time_ms":18000000000000000000,"value":{"category":"bed"}})");
  append_line(path, R"({"key":"far","time_ms":-1700000000000000000,"value":{"category":"bed"}})");
  const auto c = CacheFile(path).load(clock, 24h);
  ASSERT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.garbage_lines, 3u);
}

}  // namespace
}  // namespace ssr::reasoning
