// SPDX-License-Identifier: Apache-2.0
// Closed-loop episodes end to end: oracle upper bound, frontier baseline, mis-parse handling,
// and the files `run` writes.
#include "ssr/eval/runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <filesystem>

#include "eval/two_rooms_episode.hpp"
#include "ssr/core/file_io.hpp"
#include "ssr/eval/commands.hpp"
#include "ssr/eval/episode_generator.hpp"
#include "ssr/sim/house_generator.hpp"
#include "support/test_support.hpp"

namespace ssr::eval {
namespace {

namespace fs = std::filesystem;

std::string fixture_path(const std::string& name) {
  return std::string(SSR_SOURCE_DIR) + "/tests/data/scenes/" + name + ".json";
}

PlannerSpec spec(const std::string& name) {
  static auto reasoner = reasoning::make_reasoner();
  return {name, YAML::Node(), reasoner, name};
}

std::vector<Episode> episodes_for(const std::shared_ptr<const SceneTruth>& truth, int n, std::uint64_t seed) {
  EpisodeGenOptions o;
  o.per_scene = n;
  o.seed = seed;
  return generate_episodes({{truth, "scene.json", "s"}}, o).episodes;
}

TEST(Runner, OracleSucceedsWithNearOptimalSplOnEveryEpisode) {
  std::vector<std::shared_ptr<const SceneTruth>> scenes{
      std::make_shared<const SceneTruth>(sim::load_scene(fixture_path("two_rooms")))};
  sim::HouseGeneratorOptions small;
  small.size = sim::HouseSize::small;
  scenes.push_back(std::make_shared<const SceneTruth>(sim::generate_house(11, small)));
  int total = 0;
  for (const auto& truth : scenes) {
    for (const auto& e : episodes_for(truth, 4, 5)) {
      const auto run = run_episode(*truth, e, spec("oracle"), RunOptions{});
      const auto& m = run.result.metrics;
      EXPECT_TRUE(m.success) << e.id << " " << run.result.stop_reason;
      EXPECT_GT(m.spl, 0.95) << e.id << " p=" << m.path_length << " l=" << m.start_distance << " collisions "
                             << m.collisions << " steps " << m.steps << " dts " << m.dts << [&] {
                               std::string s;
                               for (const auto& p : run.positions) s += " (" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
                               return s;
                             }();
      EXPECT_EQ(run.result.termination, Termination::kStopped);
      EXPECT_LE(m.dts, 0.1);
      ++total;
    }
  }
  EXPECT_GE(total, 6);
}

TEST(Runner, FrontierFindsTheSofaFromTheKitchen) {
  const Episode e = test_episodes::kitchen_to_sofa("I want to find a couch");
  const auto run = run_episode(test_episodes::two_rooms(), e, spec("frontier"), RunOptions{});
  EXPECT_TRUE(run.result.parse_ok);
  EXPECT_TRUE(run.result.metrics.success) << run.result.stop_reason;
  EXPECT_GT(run.result.metrics.spl, 0.2);
  EXPECT_LT(run.result.metrics.steps, 200);
}

TEST(Runner, FrontierFindsGoalsInASmallGeneratedHouse) {
  sim::HouseGeneratorOptions small;
  small.size = sim::HouseSize::small;
  auto truth = std::make_shared<const SceneTruth>(sim::generate_house(3, small));
  int successes = 0, n = 0;
  for (const auto& e : episodes_for(truth, 3, 1)) {
    successes += run_episode(*truth, e, spec("frontier"), RunOptions{}).result.metrics.success ? 1 : 0;
    ++n;
  }
  ASSERT_GT(n, 0);
  EXPECT_GE(successes, 1) << successes << "/" << n;
}

TEST(Runner, MisparseIsRecordedAndScoredAgainstTheEpisodeGoal) {
  const SceneTruth truth(sim::load_scene(fixture_path("two_rooms")));
  Episode e;
  e.id = "misparse";
  e.start = {2.5, 1.2, 0.0};
  e.goal_category = "chair";
  e.instruction = "Help me find the couch";  // parses to sofa
  e.seed = 1;
  RunOptions o;
  o.max_steps = 30;
  const auto run = run_episode(truth, e, spec("random"), o);
  EXPECT_EQ(run.result.parsed_category, "sofa");
  EXPECT_FALSE(run.result.parse_ok);
  EXPECT_EQ(run.result.goal_category, "chair");
  EXPECT_NEAR(run.result.metrics.start_distance, truth.goal_field("chair")->distance(e.start.position()), 1e-12);

  e.instruction = "qwzx blorp";  // names nothing
  const auto failed = run_episode(truth, e, spec("frontier"), o);
  EXPECT_EQ(failed.result.termination, Termination::kParseError);
  EXPECT_FALSE(failed.result.metrics.success);
  EXPECT_EQ(failed.result.metrics.steps, 0);
}

TEST(Runner, SameSeedSameTrajectory) {
  const SceneTruth truth(sim::load_scene(fixture_path("two_rooms")));
  Episode e;
  e.id = "det";
  e.start = {2.5, 1.2, 0.5};
  e.goal_category = "plant";
  e.instruction = "find plant";
  e.seed = 77;
  RunOptions o;
  o.max_steps = 60;
  const auto a = run_episode(truth, e, spec("random"), o);
  const auto b = run_episode(truth, e, spec("random"), o);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], b.positions[i]);
}

TEST(RunCommand, WritesTrajectoryAndTopdown) {
  const fs::path out = test_support::absent_scratch_path("run_cmd");
  RunCommand c;
  c.scene = fixture_path("two_rooms");
  c.instruction = "Where is the TV?";
  c.planner = "oracle";
  c.seed = 2;
  c.out = out;
  const auto text = run_run_command(c);
  EXPECT_NE(text.find("SUCCESS"), std::string::npos) << text;
  const auto json = read_file(out / "trajectory.json");
  EXPECT_NE(json.find("\"goal_category\": \"tv_monitor\""), std::string::npos);
  EXPECT_NE(json.find("\"steps\""), std::string::npos);
  const auto png = read_file(out / "topdown.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST(RunCommand, WritesPlannerPicturesEveryKCyclesAndAtTheEnd) {
  const fs::path out = test_support::absent_scratch_path("run_fig");
  RunCommand c;
  c.scene = fixture_path("two_rooms");
  c.instruction = "Where is the TV?";
  c.planner = "ssr";
  c.seed = 2;
  c.out = out;
  c.max_steps = 25;
  c.figures_every = 10;
  const auto text = run_run_command(c);
  const auto json = read_file(out / "trajectory.json");
  const auto steps_at = json.find("\"steps\": ");
  ASSERT_NE(steps_at, std::string::npos);
  std::vector<std::string> names;
  for (const auto& f : fs::directory_iterator(out / "figures")) names.push_back(f.path().filename().string());
  std::sort(names.begin(), names.end());
  ASSERT_GE(names.size(), 2u) << text;
  EXPECT_EQ(names.front(), "cycle_0000.png");
  if (names.size() > 2) {
    EXPECT_EQ(names[1], "cycle_0010.png");
  }
  EXPECT_NE(text.find("planner pictures"), std::string::npos) << text;
  // The first and the last picture differ: the robot moved and the map grew.
  const auto first = read_file(out / "figures" / names.front());
  const auto last = read_file(out / "figures" / names.back());
  EXPECT_EQ(first.substr(1, 3), "PNG");
  EXPECT_NE(first, last);
  // figures_every = 0 writes none.
  fs::remove_all(out);
  c.figures_every = 0;
  run_run_command(c);
  EXPECT_FALSE(fs::exists(out / "figures"));
}

TEST(RunCommand, LlmServerDownFallsBackToTheKnowledgeBase) {
  RunCommand c;
  c.scene = fixture_path("two_rooms");
  c.instruction = "Where is the TV?";
  c.planner = "frontier";
  c.seed = 2;
  c.max_steps = 60;
  c.reasoning.backend = "openai";
  c.reasoning.llm_url = "http://127.0.0.1:9/v1";  // nothing listens on the discard port
  c.reasoning.connect_timeout_s = 0.5;
  c.reasoning.retry_backoff_s = 0.01;
  const auto text = run_run_command(c);
  EXPECT_NE(text.find("parsed 'tv_monitor'"), std::string::npos) << text;
}

TEST(PlannerVariant, ParsesBaseAndAssignments) {
  const auto v = parse_planner_variant("ssr+lambda2=0+use_coverage_memory=false");
  EXPECT_EQ(v.base, "ssr");
  EXPECT_EQ(v.label, "ssr+lambda2=0+use_coverage_memory=false");
  EXPECT_EQ(v.assignments, (std::vector<std::string>{"lambda2=0", "use_coverage_memory=false"}));
  EXPECT_TRUE(parse_planner_variant("frontier").assignments.empty());
  EXPECT_THROW(parse_planner_variant("ssr+lambda2"), Error);
  EXPECT_THROW(parse_planner_variant("+lambda2=0"), Error);
  EXPECT_THROW(parse_planner_variant("ssr+=3"), Error);
}

TEST(EvalCommand, VariantsAreNamedInResultsAndReports) {
  const fs::path dir = test_support::scratch_dir("eval_variants");
  const auto truth = std::make_shared<const SceneTruth>(sim::load_scene(fixture_path("two_rooms")));
  auto episodes = episodes_for(truth, 2, 3);
  for (auto& e : episodes) e.scene = fixture_path("two_rooms");
  write_episodes(dir / "episodes.jsonl", episodes);
  EvalCommand c;
  c.episodes = dir / "episodes.jsonl";
  c.planners = {"ssr", "ssr+lambda2=0+use_coverage_memory=false"};
  c.jobs = 1;
  c.out = dir / "out";
  c.max_steps = 40;
  const auto report = run_eval_command(c);
  EXPECT_EQ(report.ran, 4u);
  const auto lines = read_file(dir / "out" / "episodes.jsonl");
  EXPECT_NE(lines.find("\"planner\":\"ssr+lambda2=0+use_coverage_memory=false\""), std::string::npos);
  EXPECT_NE(read_file(dir / "out" / "summary.md").find("| ssr+lambda2=0+use_coverage_memory=false |"),
            std::string::npos);
  // A misspelt key in a variant fails before any episode runs; so does a repeated entry.
  c.out = dir / "bad";
  c.planners = {"ssr+lambdaa2=0"};
  EXPECT_THROW(run_eval_command(c), Error);
  c.planners = {"ssr", "ssr"};
  EXPECT_THROW(run_eval_command(c), Error);
  EXPECT_FALSE(fs::exists(dir / "bad" / "episodes.jsonl"));
}

TEST(RunCommand, CliRunWritesTheFiles) {
  if (!fs::exists(SSR_CLI_PATH)) GTEST_SKIP() << "ssrzson not built at " << SSR_CLI_PATH;
  const fs::path out = test_support::absent_scratch_path("cli_run");
  test_support::remove_at_exit(out.string() + ".log");
  const std::string cmd = std::string(SSR_CLI_PATH) + " run --scene " + fixture_path("two_rooms") +
                          " --instruction 'Help me find the sofa' --planner oracle --start 2.5,1.2,0 --out " +
                          out.string() + " > " + (out.string() + ".log") + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << read_file(out.string() + ".log");
  EXPECT_TRUE(fs::exists(out / "trajectory.json"));
  EXPECT_TRUE(fs::exists(out / "topdown.png"));
  const std::string bad = std::string(SSR_CLI_PATH) + " run --scene " + fixture_path("two_rooms") +
                          " --instruction 'find plant' --planner oracle --start 0.0,0.0,0 > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(bad.c_str())), 2);  // start inside a wall: a clear error
}

}  // namespace
}  // namespace ssr::eval
