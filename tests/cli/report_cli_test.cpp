// SPDX-License-Identifier: Apache-2.0
// `ssrzson report DIR` end to end: regenerates the files, exit code 2 with a clear message on bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/cli_runner.hpp"
#include "ssr/core/file_io.hpp"
#include "eval/report_fixtures.hpp"
#include "support/test_support.hpp"

namespace {

using ssr::testing::CliRun;
using ssr::testing::run_cli;

namespace fs = std::filesystem;

ssr::eval::EpisodeResult result(const std::string& planner, int episode, bool success) {
  return ssr::eval::testing::make_result(planner, ssr::eval::testing::episode_name(episode), success,
                                         success ? 0.9 : 0.0, "chair", 1.0 + episode);
}

TEST(ReportCli, RegeneratesSummaryAndPlots) {
  const fs::path dir = ssr::test_support::scratch_dir("report_cli");
  std::string lines;
  for (int i = 0; i < 12; ++i) {
    lines += ssr::eval::result_to_json_line(result("ssr", i, i < 9)) + "\n";
    lines += ssr::eval::result_to_json_line(result("random", i, i < 3)) + "\n";
  }
  ssr::write_file_atomic(dir / "episodes.jsonl", lines);
  const auto run = run_cli(std::string("report ").append(dir.string()).append(" --bootstrap 300 --seed 4"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("| ssr | 12 (12) | 75.0 ["), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("| random | 12 (12) | +50.0 ["), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("ssr better (CI excludes 0)"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("300 resamples"), std::string::npos);
  EXPECT_NE(run.output.find("bootstrap over houses"), std::string::npos) << run.output;
  const auto by_episode = run_cli(std::string("report ").append(dir.string()).append(" --resample episodes --no-plots"));
  ASSERT_EQ(by_episode.exit_code, 0) << by_episode.output;
  EXPECT_NE(by_episode.output.find("bootstrap over episodes"), std::string::npos) << by_episode.output;
  EXPECT_EQ(run_cli(std::string("report ").append(dir.string()).append(" --resample scenes")).exit_code, 2);
  for (const char* f : {"summary.md", "summary.json", "sr_spl.png", "success_vs_distance.png", "per_category_sr.png"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  }
  fs::remove_all(dir);
}

TEST(ReportCli, MissingOrCorruptInputExitsWithTwo) {
  const fs::path dir = ssr::test_support::scratch_dir("report_cli_bad");
  auto run = run_cli(std::string("report ").append(dir.string()));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("episodes.jsonl not found"), std::string::npos) << run.output;
  ssr::write_file_atomic(dir / "episodes.jsonl", "garbage\n{}\n");
  run = run_cli(std::string("report ").append(dir.string()));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("episodes.jsonl:1: malformed result line"), std::string::npos) << run.output;
  fs::remove_all(dir);
}

}  // namespace
