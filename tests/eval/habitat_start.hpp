// SPDX-License-Identifier: Apache-2.0
#pragma once
// One recorded start in a generated medium house, run under the `habitat` preset: the episode
// tests that replay a start which showed a problem (tests/eval/*_episode_test.cpp).
#include <cstdint>
#include <cstdio>
#include <string>

#include <yaml-cpp/yaml.h>

#include "ssr/eval/preset.hpp"
#include "ssr/eval/runner.hpp"
#include "ssr/sim/house_generator.hpp"

namespace ssr::eval {

struct HabitatStart {
  std::uint64_t house = 0;  ///< medium house seed
  std::string id, goal_category, instruction;
  Pose2 start;
  std::uint64_t seed = 0;  ///< episode seed
};

/// Runs `planner` with `config` (planner keys) from `s`, as `ssrzson eval --preset habitat` would.
inline EpisodeRun run_habitat_start(const HabitatStart& s, const std::string& planner, const YAML::Node& config) {
  const auto options = preset_run_options(load_preset("habitat"), {});
  sim::HouseGeneratorOptions medium;
  medium.size = sim::HouseSize::medium;
  const SceneTruth truth(sim::generate_house(s.house, medium), truth_options(options));
  Episode e;
  e.id = s.id;
  char scene[48];
  std::snprintf(scene, sizeof scene, "house_medium_%04llu.json", static_cast<unsigned long long>(s.house));
  e.scene = scene;
  e.goal_category = s.goal_category;
  e.instruction = s.instruction;
  e.start = s.start;
  e.seed = s.seed;
  e.geodesic_distance = truth.goal_field(s.goal_category)->distance(e.start.position());
  static auto reasoner = reasoning::make_reasoner();
  return run_episode(truth, e, PlannerSpec{planner, config, reasoner, planner}, options);
}

}  // namespace ssr::eval
