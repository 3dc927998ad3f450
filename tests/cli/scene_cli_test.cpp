// SPDX-License-Identifier: Apache-2.0
// `ssrzson scene info|render` end to end: exit codes, messages, outputs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/cli_runner.hpp"
#include "ssr/core/file_io.hpp"
#include "support/test_support.hpp"

namespace {

using ssr::testing::CliRun;
using ssr::testing::run_cli;

const std::string kFixtures = std::string(SSR_SOURCE_DIR) + "/tests/data/scenes/";

TEST(SceneCli, InfoPrintsSummaryAndReachability) {
  const CliRun run = run_cli("scene info " + kFixtures + "closed_room.json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("floor area  34.00 m^2 in 3 rooms"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("2/3 rooms reachable"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("UNREACHABLE  r2 closet"), std::string::npos) << run.output;
}

TEST(SceneCli, InfoJsonIsMachineReadable) {
  const CliRun run = run_cli("scene info --json " + kFixtures + "two_rooms.json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j["name"], "two-rooms");
  EXPECT_DOUBLE_EQ(j["floor_area_m2"].get<double>(), 28.0);
  EXPECT_EQ(j["rooms_by_type"]["kitchen"], 1);
  EXPECT_EQ(j["objects_by_category"]["tv_monitor"], 1);
  EXPECT_EQ(j["counts"]["walls"], 6);
  EXPECT_TRUE(j["reachability"]["all_rooms_reachable"].get<bool>());
}

TEST(SceneCli, GoalsListsInstancesAndTheirViewPoints) {
  const CliRun run = run_cli("scene goals " + kFixtures + "two_rooms.json --category sofa --json --preset habitat");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j.at("category"), "sofa");
  ASSERT_GE(j.at("instances").size(), 1u);
  const auto& first = j.at("instances")[0];
  EXPECT_TRUE(first.at("id").is_string());
  EXPECT_EQ(first.at("center").size(), 3u);
  ASSERT_FALSE(first.at("view_points").empty());
  EXPECT_EQ(first.at("view_points")[0].size(), 2u);
  const CliRun text = run_cli("scene goals " + kFixtures + "two_rooms.json --category sofa");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("view points"), std::string::npos) << text.output;
  const CliRun bad = run_cli("scene goals " + kFixtures + "two_rooms.json --category sofa --preset nowhere");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("error: --preset nowhere"), std::string::npos) << bad.output;
}

TEST(SceneCli, BadFileExitsTwoWithTheValidationMessage) {
  const auto dir = ssr::test_support::scratch_dir("scene_cli_bad_file");
  const auto bad = dir / "bad.json";
  std::string text = ssr::read_file(kFixtures + "two_rooms.json");
  const std::string needle = "\"size\": [0.1, 1.2, 0.7]";
  text.replace(text.find(needle), needle.size(), "\"size\": [0.1, -0.2, 0.7]");
  ssr::write_file_atomic(bad, text);
  for (const char* sub : {"info", "render --out /dev/null"}) {
    const CliRun run = run_cli(std::string("scene ") + sub + " " + bad.string());
    EXPECT_EQ(run.exit_code, 2) << sub;
    EXPECT_EQ(run.output,
              "error: " + bad.string() + ": objects[3].size[1]: must be > 0, got -0.2\n")
        << sub;
  }
  std::filesystem::remove(bad);
  const CliRun missing = run_cli("scene info " + (dir / "does_not_exist.json").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.output.rfind("error: ", 0), 0u) << missing.output;
  const CliRun not_json =
      run_cli("scene info " + std::string(SSR_SOURCE_DIR) + "/tests/data/scenes/README.md");
  EXPECT_EQ(not_json.exit_code, 2);
  EXPECT_NE(not_json.output.find("not valid JSON"), std::string::npos) << not_json.output;
}

TEST(SceneCli, RenderWritesAPngOfTheRequestedWidth) {
  const auto out = ssr::test_support::scratch_dir("scene_cli_render") / "render.png";
  std::filesystem::remove(out);
  const CliRun run = run_cli("scene render " + kFixtures + "two_rooms.json --out " + out.string() +
                             " --width 640");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string png = ssr::read_file(out);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // IHDR width, big-endian, at byte 16.
  const auto byte = [&](std::size_t i) {
    return static_cast<unsigned>(static_cast<unsigned char>(png[i]));
  };
  EXPECT_EQ((byte(16) << 24) | (byte(17) << 16) | (byte(18) << 8) | byte(19), 640u);
  std::filesystem::remove(out);
  const CliRun bad_width =
      run_cli("scene render " + kFixtures + "two_rooms.json --out " + out.string() + " --width 5");
  EXPECT_EQ(bad_width.exit_code, 2);
  EXPECT_NE(bad_width.output.find("--width"), std::string::npos) << bad_width.output;
}

}  // namespace
