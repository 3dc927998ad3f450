// SPDX-License-Identifier: Apache-2.0
// The error contract end to end: hostile or careless input gets "error: ..." and exit 2 (never a
// crash, exit 3 or CLI11's 104-114), and no output path or special file is damaged.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "cli/cli_runner.hpp"
#include "ssr/core/file_io.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using ssr::testing::CliRun;
using ssr::testing::run_cli;

const std::string kScene = std::string(SSR_SOURCE_DIR) + "/tests/data/scenes/two_rooms.json";

void expect_exit2(const std::string& args, const std::string& expected_text) {
  const CliRun run = run_cli(args);
  EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.output;
  EXPECT_EQ(run.output.rfind("error: ", 0), 0u) << args << "\n" << run.output;
  EXPECT_NE(run.output.find(expected_text), std::string::npos) << args << "\n" << run.output;
}

const std::string kRun = "run --scene " + kScene + " --instruction 'find the tv' --planner random ";

TEST(ErrorContract, UsageErrorsExitTwoWithSuggestions) {
  expect_exit2("scene infoo " + kScene, "did you mean 'info'");
  expect_exit2("run --scen " + kScene + " --instruction x", "did you mean --scene");
  expect_exit2("--log-level bogus scene info " + kScene, "--log-level");
  expect_exit2("run --instruction x", "--scene is required");
  expect_exit2(kRun + "--max-steps 0", "--max-steps");
  expect_exit2(kRun + "--max-steps -1", "--max-steps");
  EXPECT_EQ(run_cli("--help").exit_code, 0);
}

TEST(ErrorContract, SetKeysAreCheckedAgainstEverySection) {
  expect_exit2(kRun + "--set foo.bar=1", "no section 'foo'");
  expect_exit2(kRun + "--set fronteir.bar=1", "did you mean frontier?");
  expect_exit2(kRun + "--set frontier.no_such_key=1", "no_such_key");  // a planner not in the run
  expect_exit2(kRun + "--set oracle.x=1", "the oracle has no options");
}

// Values that used to be accepted and then hung the run or died of std::bad_alloc (exit 3): each
// key that scales work or memory has a bound, checked before anything runs.
TEST(ErrorContract, SetValuesThatScaleWorkAreBounded) {
  const std::string run = kRun + "--max-steps 1 ";
  expect_exit2(run + "--set ssr.coverage_rays=1000000000", "coverage_rays must be in [4, 3600], got 1000000000");
  expect_exit2(run + "--set ssr.viewpoint_samples=100000000", "viewpoint_samples must be in [1, 10000]");
  expect_exit2(run + "--set ssr.global_samples_per_region=1000000", "global_samples_per_region must be in [0, 100]");
  expect_exit2(run + "--set ssr.sensor_range=1e9", "sensor_range must be in (0, 50]");
  expect_exit2(run + "--set ssr.r_xy=1e9", "r_xy must be in (0, 20]");
  expect_exit2(run + "--set ssr.semantic_radius=1e9", "semantic_radius must be in (0, 20]");
  expect_exit2(run + "--set ssr.subregion_size=0.0001", "subregion_size must be >= 1 m");
  expect_exit2(run + "--set ssr.tsp_time_budget_ms=1e9", "tsp_time_budget_ms must be in [0, 1000]");
  expect_exit2(run + "--set frontier.occupancy.resolution=0.0001", "occupancy.resolution must be in [0.02, 1] m");
  expect_exit2(run + "--set frontier.sweep_range=1e9", "sweep_range must be in (0, 50] m");
  expect_exit2(run + "--set value_map.camera_rays=100000000", "camera_rays must be in [1, 3600]");
  expect_exit2(run + "--set lidar.channels=4096", "at most 1048576 rays per scan, got 1474560");
  expect_exit2(run + "--set camera.width=8192 --set camera.height=8192", "at most 1228800 pixels (1280 x 960)");
  expect_exit2(kRun + "--max-steps 1000000000", "episode.max_steps must be in [1, 100000], got 1000000000");
  // The limits leave room: 10 times the default ray count and a 2 cm map still run.
  const std::string ssr_run = "run --scene " + kScene + " --instruction 'find the tv' --planner ssr --max-steps 1 ";
  const CliRun within = run_cli(ssr_run + "--set ssr.coverage_rays=1200 --set ssr.occupancy.resolution=0.02");
  EXPECT_EQ(within.exit_code, 0) << within.output;
}

TEST(ErrorContract, InvalidUtf8IsRefusedAtTheBoundary) {
  // The raw byte 0xFF, passed through the shell unchanged inside single quotes.
  expect_exit2("run --scene " + kScene + " --instruction 'find the \xff tv' --planner random",
               "not valid UTF-8");
}

TEST(ErrorContract, OutputPathsThatCannotBeWritten) {
  const auto dir = ssr::test_support::scratch_dir("error_contract_out");
  ssr::write_file_atomic(dir / "file", "keep");
  expect_exit2(kRun + "--out " + (dir / "file").string(), "exists and is not a directory");
  EXPECT_EQ(ssr::read_file(dir / "file"), "keep");
  expect_exit2("scene render " + kScene + " --out /dev/full", "No space left on device");
  ASSERT_EQ(run_cli("scene render " + kScene + " --out /dev/null").exit_code, 0);
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  expect_exit2("scene render " + kScene + " --out " + dir.string(), "Is a directory");
  fs::remove_all(dir);
}

TEST(ErrorContract, HostileEpisodeFilesAreRefused) {
  const auto dir = ssr::test_support::scratch_dir("error_contract_episodes");
  const std::string good =
      R"({"id":"e1","scene":")" + kScene +
      R"(","start":{"x":1.5,"y":1.5,"yaw":0},"goal_category":"chair","instruction":"find a chair",)"
      R"("geodesic_distance":3,"seed":)";
  const auto eval_on = [&](const std::string& name, const std::string& text) {
    ssr::write_file_atomic(dir / (name + ".jsonl"), text);
    return "eval --planners random --jobs 1 --episodes " + (dir / (name + ".jsonl")).string() +
           " --out " + (dir / (name + "_out")).string();
  };
  // One deeply nested line used to kill the whole eval with a segfault.
  expect_exit2(
      eval_on("deep", good + "1}\n" + R"({"id":"e2","x":)" + std::string(100000, '[') + "}\n"),
      "nested deeper than 64 levels");
  for (const char* seed : {"-1", "1.5", "1e30"}) {
    expect_exit2(eval_on("seed", good + seed + "}\n"), "field 'seed' must be an integer");
  }
  expect_exit2("episodes --scenes " + kScene + " --categories tolet,chair --out " +
                   (dir / "e.jsonl").string(),
               "'tolet' is in none of the scenes");
  EXPECT_FALSE(fs::exists(dir / "e.jsonl"));
  fs::remove_all(dir);
}

TEST(ErrorContract, ReasoningCacheRefusesAFileOfAnotherFormat) {
  const auto dir = ssr::test_support::scratch_dir("error_contract_cache");
  ssr::write_file_atomic(dir / "scene.json", ssr::read_file(kScene));
  expect_exit2(kRun + "--max-steps 3 --reasoning-cache " + (dir / "scene.json").string(),
               "not a reasoning cache");
  EXPECT_EQ(ssr::read_file(dir / "scene.json"), ssr::read_file(kScene));
  expect_exit2(kRun + "--max-steps 3 --reasoning-cache " + dir.string(), "a directory, not a regular file");
  fs::remove_all(dir);
}

}  // namespace
