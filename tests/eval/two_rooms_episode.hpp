// SPDX-License-Identifier: Apache-2.0
#pragma once
// The eval suite's reference episode: in tests/data/scenes/two_rooms.json, from the kitchen to the
// sofa behind the wall with the doorway.
#include <string>

#include "ssr/eval/runner.hpp"
#include "ssr/sim/scene.hpp"

namespace ssr::eval::test_episodes {

inline const SceneTruth& two_rooms() {
  static const SceneTruth truth(sim::load_scene(std::string(SSR_SOURCE_DIR) + "/tests/data/scenes/two_rooms.json"));
  return truth;
}

inline Episode kitchen_to_sofa(const std::string& instruction) {
  Episode e;
  e.id = "kitchen-to-sofa";
  e.scene = "two_rooms.json";
  e.start = {2.5, 1.2, 0.0};
  e.goal_category = "sofa";
  e.instruction = instruction;
  e.seed = 9;
  e.geodesic_distance = two_rooms().goal_field("sofa")->distance(e.start.position());
  return e;
}

}  // namespace ssr::eval::test_episodes
