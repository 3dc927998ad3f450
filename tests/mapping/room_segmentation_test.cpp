// SPDX-License-Identifier: Apache-2.0
// Rooms split at doorways: hand-drawn grids (10 cm cells) whose rooms, doorways and distances are
// known by construction.
#include "ssr/mapping/room_segmentation.hpp"

#include <gtest/gtest.h>

#include "ssr/core/error.hpp"

namespace ssr::mapping {
namespace {

// Free cells x in [0, w), y in [0, h), walls one cell thick around them and, when wall_x >= 0, a
// wall at column wall_x with a doorway of `door` cells from row door_y.
OccupancyGrid house(int w, int h, int wall_x, int door_y, int door) {
  OccupancyGrid g;
  for (int y = -1; y <= h; ++y)
    for (int x = -1; x <= w; ++x) {
      const bool border = x < 0 || y < 0 || x >= w || y >= h;
      const bool wall = x == wall_x && !(y >= door_y && y < door_y + door);
      g.set_cell({x, y}, border || wall ? CellState::kOccupied : CellState::kFree);
    }
  return g;
}

TEST(RoomSegmentation, TheDoorwayThresholdIsExactBetweenCellCentres) {
  // A 1.0 m doorway (rows 10-19, wall ends at rows 9 and 20): its middle cells are 5 cells = 0.5 m
  // from a wall end, not farther than door_half_width, so no core crosses it.
  RoomSegmentation s;
  s.compute(house(81, 30, 40, 10, 10));
  EXPECT_EQ(s.room_count(), 2);
  // 1.1 m (rows 10-20): row 15 is 6 cells from both ends, a core cell joins the rooms.
  s.compute(house(81, 30, 40, 10, 11));
  EXPECT_EQ(s.room_count(), 1);
  // Every free cell has a room; the wall has none; outside the grid nothing does.
  EXPECT_EQ(s.room_of({0, 0}), 0);
  EXPECT_EQ(s.room_of({40, 15}), 0);
  EXPECT_EQ(s.room_of({40, 5}), RoomSegmentation::kNone);
  EXPECT_EQ(s.room_of({500, 5}), RoomSegmentation::kNone);
}

TEST(RoomSegmentation, ADoorwaySplitsTwoRoomsThatTouchInIt) {
  // Two 4 x 3 m rooms (x 0-39 and 41-80), a 0.8 m doorway in the wall at x = 40.
  const OccupancyGrid g = house(81, 30, 40, 11, 8);
  RoomSegmentation s;
  s.compute(g);
  ASSERT_EQ(s.room_count(), 2);
  const int left = s.room_of({10, 15}), right = s.room_of({70, 15});
  EXPECT_NE(left, RoomSegmentation::kNone);
  EXPECT_NE(right, RoomSegmentation::kNone);
  EXPECT_NE(left, right);
  // Near-wall cells, outside every core, join the room they lie in.
  EXPECT_EQ(s.room_of({0, 0}), left);
  EXPECT_EQ(s.room_of({39, 29}), left);
  EXPECT_EQ(s.room_of({41, 0}), right);
  // The doorway cell belongs to one of the two; walls to none.
  const int door = s.room_of({40, 14});
  EXPECT_TRUE(door == left || door == right);
  EXPECT_EQ(s.room_of({40, 2}), RoomSegmentation::kNone);
  ASSERT_EQ(s.adjacent().size(), 1u);
  EXPECT_EQ(s.adjacent()[0], std::make_pair(0, 1));
}

TEST(RoomSegmentation, AreasCountARoomsCellsAndOpenRoomsTouchUnknownSpace) {
  // 81 x 30 free cells less the wall's 22 (x = 40, all but the 8 doorway rows): 2408 cells.
  OccupancyGrid g = house(81, 30, 40, 11, 8);
  RoomSegmentation s;
  s.compute(g);
  ASSERT_EQ(s.room_count(), 2);
  const int left = s.room_of({10, 15}), right = s.room_of({70, 15});
  EXPECT_NEAR(s.area(left) + s.area(right), 24.08, 1e-9);
  EXPECT_GE(s.area(left), 12.0 - 1e-9);  // 40 x 30 cells, and perhaps the doorway's 8
  EXPECT_LE(s.area(left), 12.08 + 1e-9);
  EXPECT_FALSE(s.open(left));
  EXPECT_FALSE(s.open(right));
  // Two cells of the right room's outer wall unknown: that room reaches unknown space, the other
  // does not; a free cell at the grid's edge does too.
  g.set_cell({81, 5}, CellState::kUnknown);
  g.set_cell({81, 6}, CellState::kUnknown);
  s.compute(g);
  EXPECT_FALSE(s.open(s.room_of({10, 15})));
  EXPECT_TRUE(s.open(s.room_of({70, 15})));
}

TEST(RoomSegmentation, AnOpeningWiderThanADoorIsOneRoom) {
  // 1.6 m opening: its centre is 0.8 m from the wall ends, farther than door_half_width 0.5 m.
  const OccupancyGrid g = house(81, 30, 40, 7, 16);
  RoomSegmentation s;
  s.compute(g);
  EXPECT_EQ(s.room_count(), 1);
  EXPECT_EQ(s.room_of({10, 15}), s.room_of({70, 15}));
  EXPECT_TRUE(s.adjacent().empty());
  // A wider door_half_width closes it again.
  s.compute(g, {.door_half_width = 0.9, .min_core_area = 1.0});
  EXPECT_EQ(s.room_count(), 2);
}

TEST(RoomSegmentation, SmallCoresAreNoRoomAndUnknownCellsAreNoPassage) {
  // A 1.1 x 1.1 m closet: its core (cells > 0.5 m from walls) is 1 cell, less than 1 m².
  OccupancyGrid g = house(81, 30, 40, 11, 8);
  for (int y = 0; y < 30; ++y) g.set_cell({60, y}, CellState::kUnknown);  // the right room is cut by unseen cells
  RoomSegmentation s;
  s.compute(g, {.door_half_width = 0.5, .min_core_area = 1.0});
  ASSERT_EQ(s.room_count(), 3);  // left, right of the door up to the unknown column, and beyond it
  EXPECT_NE(s.room_of({50, 15}), s.room_of({70, 15}));
  EXPECT_EQ(s.room_of({60, 15}), RoomSegmentation::kNone);
  EXPECT_EQ(s.adjacent().size(), 1u);  // only the doorway joins two of them

  OccupancyGrid closet = house(11, 11, -5, 0, 0);
  s.compute(closet, {.door_half_width = 0.5, .min_core_area = 1.0});
  EXPECT_EQ(s.room_count(), 0);
  EXPECT_EQ(s.room_of({5, 5}), RoomSegmentation::kNone);
  s.compute(closet, {.door_half_width = 0.5, .min_core_area = 0.0});
  EXPECT_EQ(s.room_count(), 1);
}

TEST(RoomSegmentation, RoomNearFindsTheNearestRoomedCellWithinTheRadius) {
  const OccupancyGrid g = house(81, 30, 40, 11, 8);
  RoomSegmentation s;
  s.compute(g);
  const int left = s.room_of({10, 15}), right = s.room_of({70, 15});
  EXPECT_EQ(s.room_near({39, 5}, 3), left);    // free itself
  EXPECT_EQ(s.room_near({40, 5}, 3), left);    // a wall cell: left and right are 1 cell away, left first in scan
  EXPECT_EQ(s.room_near({-1, 15}, 3), left);   // the outer wall
  EXPECT_EQ(s.room_near({83, 15}, 2), RoomSegmentation::kNone);  // 3 cells outside the right room
  EXPECT_EQ(s.room_near({83, 15}, 3), right);
}

TEST(RoomSegmentation, InvalidOptionsThrow) {
  RoomSegmentation s;
  const OccupancyGrid g = house(10, 10, -5, 0, 0);
  EXPECT_THROW(s.compute(g, {.door_half_width = 0.0}), Error);
  EXPECT_THROW(s.compute(g, {.door_half_width = 0.5, .min_core_area = -1.0}), Error);
}

}  // namespace
}  // namespace ssr::mapping
