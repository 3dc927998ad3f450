// SPDX-License-Identifier: Apache-2.0
// The give-up ladder's squeeze (planning/gap_squeeze.hpp): a gap the inflation margin closes but
// the bare robot radius fits through.
#include "ssr/planning/gap_squeeze.hpp"

#include <gtest/gtest.h>

namespace ssr::planning {
namespace {

// Known floor x in [0, 3) m, y in [-1, 1) m, walled on three sides, with a wall at x = 2 m
// (cells x = 20) that has a gap of `gap_cells` free cells centred on y = 0; unknown space beyond
// x = 3 m, so only the far room has a frontier. 0.1 m cells, robot radius 0.18 m, margin 0.05 m.
mapping::OccupancyGrid room_with_gap(int gap_cells) {
  using mapping::CellState;
  mapping::OccupancyGrid grid;  // defaults: 0.1 m, 0.18 + 0.05
  for (int y = -11; y <= 10; ++y) {
    for (int x = -1; x < 30; ++x) {
      const bool outer_wall = x == -1 || y == -11 || y == 10;
      const bool in_gap = y >= -gap_cells / 2 && y < gap_cells - gap_cells / 2;
      grid.set_cell({x, y}, outer_wall || (x == 20 && !in_gap) ? CellState::kOccupied : CellState::kFree);
    }
  }
  return grid;
}

TEST(GapSqueeze, TheBareRadiusPassesAGapTheInflationCloses) {
  // 4 free cells: their centres lie 0.2 m from a wall cell centre on one side at best. The
  // inflation (0.23 m) blocks every one of them; the bare radius (0.18 m) passes the middle two.
  const auto grid = room_with_gap(4);
  mapping::DistanceField normal;
  ASSERT_TRUE(normal.compute(grid, {1.0, 0.05}));
  EXPECT_FALSE(normal.distance_to({2.55, 0.05}).has_value());
  mapping::DistanceFieldOptions squeeze;
  squeeze.squeeze_clearance = 0.18;
  mapping::DistanceField bare;
  ASSERT_TRUE(bare.compute(grid, {1.0, 0.05}, squeeze));
  EXPECT_TRUE(bare.distance_to({2.55, 0.05}).has_value());
  // 2 free cells: each centre is 0.1 m from a wall cell centre: closed for the bare radius too.
  mapping::DistanceField closed;
  ASSERT_TRUE(closed.compute(room_with_gap(2), {1.0, 0.05}, squeeze));
  EXPECT_FALSE(closed.distance_to({2.55, 0.05}).has_value());
}

TEST(GapSqueeze, GoesToTheNearestFrontierBeyondTheGapAndNotTwice) {
  const auto grid = room_with_gap(4);
  GapSqueeze squeeze;
  const auto plan = squeeze.next({1.0, 0.05}, grid);
  ASSERT_TRUE(plan.has_value());
  // The frontier is the last known column, x = 29 (2.95 m), next to unknown x = 30.
  EXPECT_NEAR(plan->target.x, 2.95, 1e-9);
  EXPECT_GT(plan->path.size(), 2u);
  // Arrived there, that frontier (and any within 0.5 m of it) is not chosen again: the next one
  // is further along the same frontier column.
  const auto again = squeeze.next(plan->target, grid);
  ASSERT_TRUE(again.has_value());
  EXPECT_NEAR(again->target.x, 2.95, 1e-9);
  EXPECT_GT(distance(again->target, plan->target), GapSqueeze::kReached);
  // Closed gap: nothing to squeeze to.
  GapSqueeze closed;
  EXPECT_FALSE(closed.next({1.0, 0.05}, room_with_gap(2)).has_value());
}

}  // namespace
}  // namespace ssr::planning
