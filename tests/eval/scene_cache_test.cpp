// SPDX-License-Identifier: Apache-2.0
// SceneCache keeps only its most recently used scenes, so an eval over many houses does not hold
// every one it has loaded (the soak test's RSS grew by 4.5 MB per house before).
#include <gtest/gtest.h>

#include <string>

#include "ssr/eval/scene_truth.hpp"

namespace ssr::eval {
namespace {

std::string scene(const char* name) { return std::string(SSR_SOURCE_DIR) + "/tests/data/scenes/" + name; }

TEST(SceneCache, KeepsOnlyTheMostRecentlyUsedScenes) {
  SceneCache cache({}, 2);
  const auto a = cache.get(scene("two_rooms.json"));
  const auto b = cache.get(scene("closed_room.json"));
  EXPECT_EQ(cache.get(scene("two_rooms.json")), a);  // a hit: two_rooms is now the most recent
  cache.get(scene("single_room_chair.json"));       // evicts closed_room, the least recent
  EXPECT_EQ(cache.get(scene("two_rooms.json")), a);
  const auto b_again = cache.get(scene("closed_room.json"));
  EXPECT_NE(b_again, b);  // loaded again, while the first copy lives on through `b`
  EXPECT_EQ(b_again->scene().rooms.size(), b->scene().rooms.size());
}

}  // namespace
}  // namespace ssr::eval
