// SPDX-License-Identifier: Apache-2.0
// The room oracles' truth (eval/room_oracle.hpp): the scene's room type at a point, and for
// room_oracle_seen only where the planner's map has seen the point.
#include "ssr/eval/room_oracle.hpp"

#include <gtest/gtest.h>

namespace ssr::eval {
namespace {

sim::Scene two_rooms() {
  sim::Scene scene;
  scene.rooms.push_back({"a", "bathroom", {{0, 0}, {2, 0}, {2, 2}, {0, 2}}});
  scene.rooms.push_back({"b", "bedroom", {{2, 0}, {5, 0}, {5, 2}, {2, 2}}});
  return scene;
}

TEST(RoomOracle, TruthIsTheRoomTypeAtThePoint) {
  const sim::Scene scene = two_rooms();
  const auto truth = scene_room_truth(scene);
  EXPECT_EQ(truth({1, 1}), "bathroom");
  EXPECT_EQ(truth({3.5, 0.5}), "bedroom");
  EXPECT_EQ(truth({1, 3}), "");  // outside every room
}

TEST(RoomOracle, SeenTruthAnswersOnlyWhereTheMapHasSeen) {
  const sim::Scene scene = two_rooms();
  mapping::OccupancyGrid map;  // 0.1 m cells; the bathroom's cells x < 1 m seen, the rest unknown
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 10; ++x) map.set_cell({x, y}, y == 0 ? mapping::CellState::kOccupied : mapping::CellState::kFree);
  const auto truth = scene_room_truth(scene, [&]() -> const mapping::OccupancyGrid& { return map; });
  EXPECT_EQ(truth({0.55, 1.05}), "bathroom");  // free
  EXPECT_EQ(truth({0.55, 0.05}), "bathroom");  // occupied counts as seen
  EXPECT_EQ(truth({1.55, 1.05}), "");          // the same room, not yet seen
  EXPECT_EQ(truth({3.5, 0.5}), "");
  map.set_cell({35, 5}, mapping::CellState::kFree);  // the map grows: the truth follows it
  EXPECT_EQ(truth({3.55, 0.55}), "bedroom");
}

TEST(RoomOracle, NamesTheBoundsAndTheirConfig) {
  EXPECT_TRUE(is_room_oracle("room_oracle"));
  EXPECT_TRUE(is_room_oracle("room_oracle_seen"));
  EXPECT_TRUE(is_room_oracle("room_oracle_seen_next_door"));
  EXPECT_FALSE(is_room_oracle("ssr"));
  EXPECT_EQ(planner_behind("room_oracle_seen"), "ssr");
  EXPECT_EQ(planner_behind("frontier"), "frontier");
  const YAML::Node config = room_oracle_config(YAML::Load("{lambda2: 0}"));
  EXPECT_TRUE(config["room_lookahead"].as<bool>());
  EXPECT_TRUE(config["viewpoint_lookahead"].as<bool>());
  EXPECT_EQ(config["lambda2"].as<int>(), 0);
}

}  // namespace
}  // namespace ssr::eval
