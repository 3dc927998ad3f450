// `ssr` and `tare` closed-loop on generated houses (the planner issue's end-to-end check).
#include <gtest/gtest.h>

#include <cstdio>

#include "ssr/eval/episode_generator.hpp"
#include "ssr/eval/runner.hpp"
#include "ssr/sim/house_generator.hpp"

namespace ssr::eval {
namespace {

PlannerSpec ssr_spec(const std::string& name) {
  static auto reasoner = reasoning::make_reasoner();
  return {name, YAML::Node(), reasoner};
}

struct Tally {
  int success = 0;
  int episodes = 0;
  double spl = 0;
};

Tally run_houses(const std::string& planner, const std::vector<std::uint64_t>& house_seeds, int per_house) {
  Tally t;
  sim::HouseGeneratorOptions small;
  small.size = sim::HouseSize::small;
  for (const auto seed : house_seeds) {
    auto truth = std::make_shared<const SceneTruth>(sim::generate_house(seed, small));
    EpisodeGenOptions o;
    o.per_scene = per_house;
    o.seed = seed * 31 + 1;
    for (const auto& e : generate_episodes({{truth, "house.json", "h"}}, o).episodes) {
      const auto run = run_episode(*truth, e, ssr_spec(planner), RunOptions{});
      t.success += run.result.metrics.success ? 1 : 0;
      t.spl += run.result.metrics.spl;
      ++t.episodes;
    }
  }
  return t;
}

TEST(SsrEpisode, ReachesGoalsInSmallGeneratedHouses) {
  const Tally t = run_houses("ssr", {3, 5}, 2);
  std::printf("ssr: %d/%d successes, mean SPL %.3f\n", t.success, t.episodes, t.spl / t.episodes);
  ASSERT_GT(t.episodes, 0);
  // Measured 2/4 with the defaults; SR over many episodes comes from `ssrzson eval` (docs/planner.md §10).
  EXPECT_GE(t.success, 1) << "ssr never reached a goal";
}

TEST(SsrEpisode, TareExploresAndFindsGoalsToo) {
  const Tally t = run_houses("tare", {3}, 2);
  std::printf("tare: %d/%d successes, mean SPL %.3f\n", t.success, t.episodes, t.spl / t.episodes);
  ASSERT_GT(t.episodes, 0);
  EXPECT_GE(t.success, 1) << "tare never reached a goal";
}

}  // namespace
}  // namespace ssr::eval
