// SPDX-License-Identifier: Apache-2.0
// MP3D scans through the CLI (docs/real-scans.md): a box scene exported in the MP3D layout
// (`<id>.glb`, `<id>.house`, `<id>_semantic.ply`, ObjectNav v1 episodes) is summarised, drawn and
// evaluated with the oracle, with and without the semantic mesh; a malformed `.house` line and
// a semantic mesh without its `.house` give "error: <that file>: ..." and exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli/cli_runner.hpp"
#include "ssr/core/file_io.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using ssr::testing::CliRun;
using ssr::testing::run_cli;

const std::string kMp3dTwoRooms = std::string(SSR_SOURCE_DIR) + "/tests/data/scenes/two_rooms.json";

// One exported MP3D dataset per test (two_rooms, 3 episodes), removed when the test ends.
class Mp3dCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ssr::test_support::absent_scratch_path(
        "mp3d_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    const CliRun run =
        run_cli("scene export " + kMp3dTwoRooms + " --format mp3d --episodes 3 --out " + dir_.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path scene_file(const std::string& suffix) const {
    return dir_ / "scene_datasets/mp3d/tworooms" / ("tworooms" + suffix);
  }
  std::string eval_args(const std::string& out) const {
    return "eval --episodes " + (dir_ / "datasets/objectnav/mp3d/v1/val/val.json.gz").string() +
           " --planners oracle --out " + (dir_ / out).string();
  }
  // Every episode of the oracle run succeeded.
  void expect_oracle_succeeds(const std::string& out) const {
    const CliRun run = run_cli(eval_args(out));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const std::string records = ssr::read_file(dir_ / out / "episodes.jsonl");
    EXPECT_NE(records.find("\"success\":true"), std::string::npos) << records;
    EXPECT_EQ(records.find("\"success\":false"), std::string::npos) << records;
  }

  fs::path dir_;
};

void mp3d_expect_file_error(const std::string& args, const fs::path& file, const std::string& what) {
  const CliRun run = run_cli(args);
  EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.output;
  EXPECT_EQ(run.output.rfind("error: " + file.string() + ": ", 0), 0u) << args << "\n" << run.output;
  EXPECT_NE(run.output.find(what), std::string::npos) << args << "\n" << run.output;
}

TEST_F(Mp3dCli, ExportedSceneListsItsObjectsAndEvaluatesWithTheOracle) {
  EXPECT_TRUE(fs::exists(scene_file(".house")));
  EXPECT_TRUE(fs::exists(scene_file("_semantic.ply")));
  const CliRun info = run_cli("scene info " + scene_file(".glb").string());
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("objects by category (5 categories)"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("tv_monitor"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("region_1 living_room"), std::string::npos) << info.output;
  const CliRun goals = run_cli("scene goals " + scene_file(".glb").string() + " --category sofa --json");
  ASSERT_EQ(goals.exit_code, 0) << goals.output;
  EXPECT_NE(goals.output.find("\"view_points\":[["), std::string::npos) << goals.output;
  const CliRun render = run_cli("scene render " + scene_file(".glb").string() + " --out " + (dir_ / "p.png").string());
  EXPECT_EQ(render.exit_code, 0) << render.output;
  EXPECT_TRUE(fs::exists(dir_ / "p.png"));
  expect_oracle_succeeds("with_ply");
  // Without the semantic mesh the .house boxes give the instances; the oracle still succeeds.
  fs::remove(scene_file("_semantic.ply"));
  expect_oracle_succeeds("boxes_only");
}

TEST_F(Mp3dCli, MalformedHouseLineNamesTheFileAndLine) {
  const fs::path house = scene_file(".house");
  const std::string text = ssr::read_file(house);
  const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  ssr::write_file_atomic(house, text + "O 99 0 0 1 2\n");
  mp3d_expect_file_error("scene info " + scene_file(".glb").string(), house,
                         "line " + std::to_string(lines + 1) + ": O line needs 16 fields");
  const CliRun run = run_cli(eval_args("out"));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(house.string() + ": line "), std::string::npos) << run.output;
}

TEST_F(Mp3dCli, SemanticMeshWithoutHouseNamesTheMissingFile) {
  fs::remove(scene_file(".house"));
  mp3d_expect_file_error("scene info " + scene_file(".glb").string(), scene_file(".house"), "missing");
  // With neither file the scan is geometry only, like a bare HM3D .glb.
  fs::remove(scene_file("_semantic.ply"));
  const CliRun info = run_cli("scene info " + scene_file(".glb").string());
  EXPECT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("objects 0"), std::string::npos) << info.output;
}

}  // namespace
