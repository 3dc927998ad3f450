// SPDX-License-Identifier: Apache-2.0
// goal_look_around end to end (docs/planner.md §12.8): in a `habitat` episode `ssr` turns in place
// on reaching its exploration goals, and only with the key.
#include <gtest/gtest.h>

#include "habitat_start.hpp"

namespace ssr::eval {
namespace {

EpisodeRun run_ssr(int goal_look_around) {
  const HabitatStart start{706, "house_medium_0706-01", "chair", "Someone might need a chair",
                           {2.675, 6.975, -1.5164283450156573}, 405045807447447072ull};
  YAML::Node config;
  config["goal_look_around"] = goal_look_around;
  return run_habitat_start(start, "ssr", config);
}

std::int64_t turns(const EpisodeRun& run) {
  const auto it = run.result.counters.find("look_around_first_turns");
  return it == run.result.counters.end() ? 0 : it->second;
}

TEST(LookAroundEpisode, SsrTurnsInPlaceAtTheGoalsItReachesOnlyWithGoalLookAround) {
  const EpisodeRun plain = run_ssr(0);
  const EpisodeRun looking = run_ssr(12);
  std::printf("turns in place: %lld without, %lld with goal_look_around=12 (%d and %d steps)\n",
              static_cast<long long>(turns(plain)), static_cast<long long>(turns(looking)),
              plain.result.metrics.steps, looking.result.metrics.steps);
  EXPECT_EQ(turns(plain), 0);
  EXPECT_GE(turns(looking), 12) << "no exploration goal reached and looked around at";
}

}  // namespace
}  // namespace ssr::eval
