// SPDX-License-Identifier: Apache-2.0
#include "ssr/eval/room_oracle.hpp"

#include "ssr/planning/observation_guard.hpp"
#include "ssr/planning/ssr/ssr_policy.hpp"
#include "ssr/sim/scene_geometry.hpp"

namespace ssr::eval {

std::string planner_behind(const std::string& name) { return name == kRoomOracle ? "ssr" : name; }

YAML::Node room_oracle_config(YAML::Node ssr_config) {
  if (!ssr_config || !ssr_config.IsMap()) ssr_config = YAML::Node(YAML::NodeType::Map);
  ssr_config["room_lookahead"] = true;
  ssr_config["viewpoint_lookahead"] = true;
  return ssr_config;
}

std::unique_ptr<planning::Policy> make_room_oracle(const SceneTruth& truth, const planning::PolicyContext& context) {
  auto policy = planning::ssr_planner::make_ssr_policy(context);
  auto& ssr = dynamic_cast<planning::ssr_planner::SsrPolicy&>(*policy);
  const sim::Scene& scene = truth.scene();
  ssr.set_room_truth([&scene](const Vec2& p) -> std::string {
    for (const auto& room : scene.rooms) {
      if (sim::point_in_polygon(p, room.polygon)) return room.type;
    }
    return "";
  });
  // Guarded like every registered planner (planning::make_policy).
  return std::make_unique<planning::ObservationGuard>(std::move(policy));
}

}  // namespace ssr::eval
