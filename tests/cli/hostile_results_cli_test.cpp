// SPDX-License-Identifier: Apache-2.0
// A hostile results folder end to end: a missing scene fails only its own episodes, a replay that
// cannot be written keeps its result, and a folder holding a link to a file elsewhere is refused
// by eval, report and merge without that file changing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli/cli_runner.hpp"
#include "ssr/core/file_io.hpp"
#include "support/test_support.hpp"

namespace hostile_results_cli {

namespace fs = std::filesystem;
using ssr::testing::CliRun;
using ssr::testing::run_cli;

const std::string kScene = std::string(SSR_SOURCE_DIR) + "/tests/data/scenes/two_rooms.json";

std::size_t lines_of(const fs::path& file) {
  const std::string text = ssr::read_file(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// Two episodes of the test scene, a third whose scene file does not exist.
fs::path episodes_with_a_missing_scene(const fs::path& dir) {
  const auto file = dir / "e.jsonl";
  EXPECT_EQ(run_cli("episodes --scenes " + kScene + " --per-scene 2 --out " + file.string()).exit_code, 0);
  std::string text = ssr::read_file(file);
  std::string missing = text.substr(0, text.find('\n'));
  missing.replace(missing.find("\"id\":\"") + 6, 0, "gone-");
  const auto scene_at = missing.find("\"scene\":\"") + 9;
  missing.replace(scene_at, missing.find('"', scene_at) - scene_at, (dir / "gone.json").string());
  ssr::write_file_atomic(file, text + missing + "\n");
  return file;
}

TEST(HostileResultsCli, AMissingSceneFailsOnlyItsOwnEpisodes) {
  // One missing scene aborted the whole eval before any episode ran.
  const auto dir = ssr::test_support::scratch_dir("hostile_cli_missing_scene");
  const auto episodes = episodes_with_a_missing_scene(dir);
  const CliRun run = run_cli("eval --planners random --max-steps 20 --jobs 1 --episodes " + episodes.string() +
                             " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("1 episode(s) failed"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("gone.json"), std::string::npos) << run.output;
  EXPECT_EQ(lines_of(dir / "out" / "episodes.jsonl"), 2u);
  fs::remove_all(dir);
}

TEST(HostileResultsCli, AReplayThatCannotBeWrittenKeepsItsResult) {
  const auto dir = ssr::test_support::scratch_dir("hostile_cli_replay_fail");
  ASSERT_EQ(run_cli("episodes --scenes " + kScene + " --per-scene 2 --out " + (dir / "e.jsonl").string()).exit_code, 0);
  ssr::write_file_atomic(dir / "not_a_folder", "x");  // --html names a file: no replay can be written
  const CliRun run = run_cli("eval --planners random --max-steps 20 --jobs 1 --episodes " + (dir / "e.jsonl").string() +
                             " --html " + (dir / "not_a_folder").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("replay(s) could not be written"), std::string::npos) << run.output;
  EXPECT_EQ(lines_of(dir / "out" / "episodes.jsonl"), 2u);
  fs::remove_all(dir);
}

TEST(HostileResultsCli, AFolderHoldingALinkIsRefusedAndTheLinkedFileUnchanged) {
  const auto dir = ssr::test_support::scratch_dir("hostile_cli_linked");
  ASSERT_EQ(run_cli("episodes --scenes " + kScene + " --per-scene 1 --out " + (dir / "e.jsonl").string()).exit_code, 0);
  const std::string eval = "eval --planners random --max-steps 20 --jobs 1 --episodes " + (dir / "e.jsonl").string() +
                           " --out " + (dir / "out").string();
  ASSERT_EQ(run_cli(eval).exit_code, 0);
  ssr::write_file_atomic(dir / "victim.txt", "precious\n");
  fs::remove(dir / "out" / "summary.md");
  fs::create_symlink(dir / "victim.txt", dir / "out" / "summary.md");
  const CliRun report = run_cli("report " + (dir / "out").string() + " --no-plots");
  EXPECT_EQ(report.exit_code, 2) << report.output;
  EXPECT_NE(report.output.find("summary.md: is a symbolic link"), std::string::npos) << report.output;
  EXPECT_EQ(run_cli(eval).exit_code, 2);
  EXPECT_EQ(run_cli("merge " + (dir / "out").string() + " --out " + (dir / "merged").string()).exit_code, 2);
  EXPECT_EQ(ssr::read_file(dir / "victim.txt"), "precious\n");
  fs::remove_all(dir);
}

}  // namespace hostile_results_cli
