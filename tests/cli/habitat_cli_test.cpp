// SPDX-License-Identifier: Apache-2.0
// Real-scan files through the CLI (docs/real-scans.md): an exported HM3D scene and ObjectNav
// dataset runs, and each malformed file gives "error: <that file>: ..." and exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_runner.hpp"
#include "ssr/core/file_io.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using ssr::testing::CliRun;
using ssr::testing::run_cli;

const std::string kTwoRooms = std::string(SSR_SOURCE_DIR) + "/tests/data/scenes/two_rooms.json";

// One exported dataset per test (two_rooms, 2 episodes), removed when the test ends.
class HabitatCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ssr::test_support::absent_scratch_path(
        "habitat_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    const CliRun run =
        run_cli("scene export " + kTwoRooms + " --format hm3d --episodes 2 --out " + dir_.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path scene_file(const std::string& ext) const {
    return dir_ / "scene_datasets/hm3d/val/00000-tworooms" / ("tworooms." + ext);
  }
  fs::path split_file() const { return dir_ / "datasets/objectnav/hm3d/v2/val/val.json.gz"; }
  fs::path content_file() const {
    return dir_ / "datasets/objectnav/hm3d/v2/val/content/tworooms.json.gz";
  }
  std::string eval_args() const {
    return "eval --episodes " + split_file().string() + " --scenes-dir " +
           (dir_ / "scene_datasets").string() + " --planners oracle --out " +
           (dir_ / "out").string();
  }

  fs::path dir_;
};

// Exit 2, the message starts with "error: <file>:" and contains `what`.
void expect_file_error(const std::string& args, const fs::path& file, const std::string& what) {
  const CliRun run = run_cli(args);
  EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.output;
  EXPECT_EQ(run.output.rfind("error: " + file.string() + ": ", 0), 0u) << args << "\n"
                                                                       << run.output;
  EXPECT_NE(run.output.find(what), std::string::npos) << args << "\n" << run.output;
}

TEST_F(HabitatCli, ExportedDatasetEvaluatesWithTheOracle) {
  const CliRun info = run_cli("scene info " + scene_file("basis.glb").string());
  EXPECT_EQ(info.exit_code, 0) << info.output;
  // scene goals works on the scan as on the JSON scene: the sofa has view points.
  const CliRun goals = run_cli("scene goals " + scene_file("basis.glb").string() + " --category sofa --json");
  ASSERT_EQ(goals.exit_code, 0) << goals.output;
  EXPECT_NE(goals.output.find("\"view_points\":[["), std::string::npos) << goals.output;
  const CliRun run = run_cli(eval_args());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "episodes.jsonl")) << run.output;
  const std::string records = ssr::read_file(dir_ / "out" / "episodes.jsonl");
  EXPECT_NE(records.find("\"success\":true"), std::string::npos) << records;
  EXPECT_EQ(records.find("\"success\":false"), std::string::npos) << records;
}

TEST_F(HabitatCli, TruncatedGlbNamesTheFile) {
  const fs::path glb = scene_file("basis.glb");
  const std::string bytes = ssr::read_file(glb);
  ssr::write_file_atomic(glb, bytes.substr(0, bytes.size() / 2));
  expect_file_error("scene info " + glb.string(), glb, "truncated");
  // eval reports each failed episode run, with the file and the problem.
  const CliRun run = run_cli(eval_args());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("\nerror: eval: 2 episode(s) failed"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("oracle tworooms-0: " + glb.string() + ": GLB header says"),
            std::string::npos)
      << run.output;
}

TEST_F(HabitatCli, BadChunkLengthNamesTheFile) {
  const fs::path glb = scene_file("semantic.glb");
  std::string bytes = ssr::read_file(glb);
  ASSERT_GT(bytes.size(), 20u);
  bytes[12] = '\xff';  // the JSON chunk's length (little-endian u32 at byte 12)
  bytes[13] = '\xff';
  bytes[14] = '\xff';
  ssr::write_file_atomic(glb, bytes);
  expect_file_error("scene info " + scene_file("basis.glb").string(), glb, "chunk length");
}

TEST_F(HabitatCli, MissingSemanticTableNamesTheFile) {
  fs::remove(scene_file("semantic.txt"));
  const CliRun run = run_cli("scene info " + scene_file("basis.glb").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_EQ(run.output.rfind("error: ", 0), 0u) << run.output;
  EXPECT_NE(run.output.find(scene_file("semantic.txt").string()), std::string::npos) << run.output;
}

TEST_F(HabitatCli, MissingOrCorruptContentFileNamesTheFile) {
  ssr::write_file_atomic(content_file(), "not gzip");
  expect_file_error(eval_args(), content_file(), "gzip");
  fs::remove(content_file());
  const CliRun run = run_cli(eval_args());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_EQ(run.output.rfind("error: ", 0), 0u) << run.output;
  EXPECT_NE(run.output.find("content/*.json.gz: missing"), std::string::npos) << run.output;
  const CliRun episodes =
      run_cli("episodes --from " + split_file().string() + " --out " + (dir_ / "e.jsonl").string());
  EXPECT_EQ(episodes.exit_code, 2) << episodes.output;
  EXPECT_NE(episodes.output.find("content/*.json.gz: missing"), std::string::npos)
      << episodes.output;
}

}  // namespace
