// SPDX-License-Identifier: Apache-2.0
// `ssrzson config [--section S]`: every key --set accepts, with default, range and meaning, from the
// readers that check them; and `ssrzson planners` marks the oracle as evaluation only.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_runner.hpp"
#include "ssr/eval/config_catalogue.hpp"

namespace {

using ssr::testing::run_cli;

// The row of `key` in `output` (two leading spaces, then the key and a space), or "".
std::string config_row(const std::string& output, const std::string& key) {
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  " + key + " ", 0) == 0) return line;
  }
  return "";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ConfigCli, ListsEverySectionWithDefaultsRangesAndMeanings) {
  const auto run = run_cli("config");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const auto& section : ssr::eval::config_sections()) {
    EXPECT_TRUE(has(run.output, "[" + section + "]  --set " + section + ".KEY=VALUE")) << section;
  }
  for (const char* planner :
       {"ssr", "ssr_paper", "ssr_geometric", "tare", "frontier", "dwfe", "utility_frontier", "semantic_frontier", "value_map", "voronoi",
        "random"}) {
    EXPECT_TRUE(has(run.output, std::string("[") + planner + "]")) << planner;
  }
  EXPECT_FALSE(has(run.output, "[oracle]"));  // the oracle has no options (--set oracle.* is refused)
}

TEST(ConfigCli, OneSectionQuotesTheCodesDefaultsAndRanges) {
  const auto robot = run_cli("config --section robot");
  ASSERT_EQ(robot.exit_code, 0) << robot.output;
  EXPECT_FALSE(has(robot.output, "[episode]")) << robot.output;
  const auto turn = config_row(robot.output, "max_turn_deg");
  EXPECT_TRUE(has(turn, " 30 ") && has(turn, "in (0, 180]")) << turn;
  EXPECT_TRUE(has(config_row(robot.output, "actions"), "continuous or discrete")) << robot.output;
  EXPECT_TRUE(has(config_row(robot.output, "collision_bisections"), "in [1, 40]")) << robot.output;

  const auto ssr = run_cli("config --section ssr");
  ASSERT_EQ(ssr.exit_code, 0) << ssr.output;
  const auto lambda2 = config_row(ssr.output, "lambda2");
  EXPECT_TRUE(has(lambda2, " 0.2 ") && has(lambda2, ">= 0") && has(lambda2, "weight of S_sem-density")) << lambda2;
  EXPECT_TRUE(has(config_row(ssr.output, "use_semantics"), "true/false")) << ssr.output;
  EXPECT_TRUE(has(config_row(ssr.output, "camera_coverage"), "off, surfaces or cells")) << ssr.output;
  EXPECT_TRUE(has(config_row(ssr.output, "occupancy.robot_radius"), "in [0, 2)")) << ssr.output;

  // The geometric planners list only the keys they honour.
  const auto geometric = run_cli("config --section ssr_geometric");
  ASSERT_EQ(geometric.exit_code, 0) << geometric.output;
  EXPECT_TRUE(config_row(geometric.output, "lambda2").empty()) << geometric.output;
  EXPECT_FALSE(config_row(geometric.output, "coverage_tau").empty()) << geometric.output;
  const auto tare = run_cli("config --section tare");
  ASSERT_EQ(tare.exit_code, 0) << tare.output;
  for (const char* ignored : {"lambda2", "use_semantics", "coverage_tau", "subregion_size", "region_distance_scale"}) {
    EXPECT_TRUE(config_row(tare.output, ignored).empty()) << ignored << "\n" << tare.output;
  }
  EXPECT_FALSE(config_row(tare.output, "local_horizon_size").empty()) << tare.output;

  const auto episode = run_cli("config --section episode");
  EXPECT_TRUE(has(config_row(episode.output, "max_steps"), " 500 ")) << episode.output;
  EXPECT_TRUE(has(config_row(episode.output, "max_steps"), "in [1, 100000]")) << episode.output;
  // The detector's defaults are configs/detector.yaml's, as a run reads them.
  const auto detector = run_cli("config --section detector");
  EXPECT_TRUE(has(config_row(detector.output, "max_recall"), " 0.9 ")) << detector.output;
}

TEST(ConfigCli, EveryListedKeyIsAcceptedBySet) {
  // One vocabulary: a key `config` lists is one `--set` takes (checked for a simulator section and a
  // planner, with the listed default as the value).
  for (const std::string section : {"lidar", "frontier"}) {
    for (const auto& option : ssr::eval::config_options(section)) {
      if (option.type == "a list" || option.value.empty()) continue;
      const auto run = run_cli("run --scene " SSR_SOURCE_DIR "/tests/data/scenes/two_rooms.json --instruction chair "
                               "--planner frontier --max-steps 1 --set '" +
                               section + "." + option.key + "=" + option.value + "'");
      EXPECT_NE(run.exit_code, 2) << section << "." << option.key << ": " << run.output;
    }
  }
}

TEST(ConfigCli, AnUnknownSectionIsBadInput) {
  const auto run = run_cli("config --section robto");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(has(run.output, "error: --section: robto: unknown section (known: episode, robot, lidar, camera, "
                              "detector, "))
      << run.output;
}

TEST(PlannersCli, MarksTheOracleAsAnEvaluationOnlyUpperBound) {
  const auto run = run_cli("planners");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto oracle = run.output.find("\noracle ");
  ASSERT_NE(oracle, std::string::npos) << run.output;
  const auto line = run.output.substr(oracle + 1, run.output.find('\n', oracle + 1) - oracle - 1);
  EXPECT_TRUE(has(line, "EVALUATION ONLY") && has(line, "upper bound")) << line;
}

}  // namespace
