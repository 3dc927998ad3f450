// SPDX-License-Identifier: Apache-2.0
// `ssrzson sweep` and sharded `eval` through the CLI, without a cluster (tests/slurm/ has one): an
// empty shard exits 0 and still merges, sweep writes its script and refuses bad input with exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_runner.hpp"
#include "ssr/core/file_io.hpp"
#include "support/test_support.hpp"

namespace sweep_cli_test {

namespace fs = std::filesystem;
using ssr::testing::CliRun;
using ssr::testing::run_cli;

const std::string kScene = std::string(SSR_SOURCE_DIR) + "/tests/data/scenes/two_rooms.json";

fs::path scratch(const std::string& name) { return ssr::test_support::scratch_dir("sweep_cli_" + name); }

// Two episodes in two_rooms.json.
std::string make_episodes(const fs::path& dir) {
  const auto file = (dir / "episodes.jsonl").string();
  const CliRun run = run_cli("episodes --scenes " + kScene + " --per-scene 2 --seed 3 --out " + file);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return file;
}

TEST(SweepCli, AnEmptyShardExitsZeroAndStillMerges) {
  const auto dir = scratch("empty");
  const auto episodes = make_episodes(dir);
  const std::string eval = "eval --episodes " + episodes + " --planners oracle --jobs 1 ";
  std::string shards;
  for (int k = 0; k < 3; ++k) {  // 2 episodes in 3 shards: shard 2 holds none
    const auto out = dir / ("shard_" + std::to_string(k));
    const CliRun run = run_cli(eval + "--shard " + std::to_string(k) + "/3 --out " + out.string());
    EXPECT_EQ(run.exit_code, 0) << run.output;
    if (k == 2) {
      EXPECT_NE(run.output.find("shard 2/3 holds no episodes (the file has 2)"), std::string::npos) << run.output;
    }
    shards += out.string() + " ";
  }
  const CliRun merge = run_cli("merge " + shards + "--out " + (dir / "all").string());
  EXPECT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_NE(ssr::read_file(dir / "all" / "run.json").find("\"2/3\""), std::string::npos);
}

TEST(SweepCli, WritesTheScriptAndRefusesBadInput) {
  const auto dir = scratch("write");
  const auto episodes = make_episodes(dir);
  const std::string sweep = "sweep --episodes " + episodes + " --planners oracle,frontier --shards 2 --out " +
                            (dir / "sweep").string() + " ";
  const CliRun run = run_cli(sweep + "--time 30");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("2 array tasks of 2 CPUs, time limit 30, 2 episodes x 2 planners"), std::string::npos)
      << run.output;
  EXPECT_TRUE(fs::exists(dir / "sweep" / "sweep.sbatch"));

  const CliRun status = run_cli("sweep status " + (dir / "sweep").string());
  EXPECT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("0 done, 0 running, 0 pending, 2 missing, 0 failing"), std::string::npos) << status.output;

  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {sweep + "--time 2h", "not a Slurm time"},
           {"sweep --episodes " + episodes + " --planners oracle,dwfe --shards 2 --out " + (dir / "sweep").string(),
            "holds another sweep"},
           {"sweep --planners oracle --shards 2 --out " + (dir / "x").string(), "give --episodes"},
           {"sweep status " + dir.string(), "not a sweep folder"},
           {"sweep merge " + (dir / "sweep").string(), "shards not done: 0 (missing) 1 (missing)"},
       }) {
    const CliRun bad = run_cli(args);
    EXPECT_EQ(bad.exit_code, 2) << args << "\n" << bad.output;
    EXPECT_NE(bad.output.find(message), std::string::npos) << args << "\n" << bad.output;
  }
}

TEST(SweepCli, ANamedSplitIsGeneratedIntoTheSweepFolder) {
  const auto dir = scratch("split");
  const auto out = dir / "sweep";
  const std::string sweep = "sweep --split tune --preset habitat --planners oracle --shards 3 --out " + out.string();
  const CliRun run = run_cli(sweep);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // The tune split: 12 houses, 58 habitat episodes (docs/benchmark.md), every one tagged tune/1.
  EXPECT_NE(run.output.find("58 episodes x 1 planners"), std::string::npos) << run.output;
  const std::string episodes = ssr::read_file(out / "split" / "episodes.jsonl");
  EXPECT_NE(episodes.find("\"split\":\"tune/1\""), std::string::npos);
  EXPECT_NE(ssr::read_file(out / "sweep.sbatch").find((out / "split" / "episodes.jsonl").string()), std::string::npos);
  // A rerun reuses them; a typo'd split name writes nothing.
  const CliRun again = run_cli(sweep);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("using the tune split's episodes"), std::string::npos) << again.output;
  const CliRun typo = run_cli("sweep --split tuen --planners oracle --shards 3 --out " + (dir / "typo").string());
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.output.find("--split tuen: unknown split"), std::string::npos) << typo.output;
  EXPECT_FALSE(fs::exists(dir / "typo"));
  fs::remove_all(dir);
}

}  // namespace sweep_cli_test
