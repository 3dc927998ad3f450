// SPDX-License-Identifier: Apache-2.0
// TARE's global layer (planning/ssr/tare_subspaces.hpp): the status rule of its grid_world.cpp,
// case by case, the neighbourhood, and the global tour over path distances.
#include "ssr/planning/ssr/tare_subspaces.hpp"

#include <gtest/gtest.h>

#include "ssr/core/error.hpp"

namespace ssr::planning::ssr_planner {
namespace {

using S = SubspaceStatus;

Subspace with(S status, int visits = 2) {
  Subspace s;
  s.status = status;
  s.visits = visits;
  return s;
}

TEST(TareStatus, APickedViewpointMakesACellExploring) {
  Subspace s;  // unseen
  EXPECT_EQ(update_status(s, {.candidates = 3, .above_small = 1, .selected = 0}, 1, false), S::kUnseen);
  EXPECT_EQ(update_status(s, {.candidates = 3, .above_small = 1, .selected = 1}, 1, false), S::kExploring);
  EXPECT_FALSE(s.almost_covered);
}

TEST(TareStatus, ExploringBecomesCoveredWhenNoViewpointSeesEnough) {
  Subspace s = with(S::kExploring);
  EXPECT_EQ(update_status(s, {.candidates = 4, .above_small = 0, .selected = 0}, 1, false), S::kCovered);
  // Without candidates nothing is known: it stays exploring unless the robot stands in it.
  Subspace t = with(S::kExploring);
  EXPECT_EQ(update_status(t, {}, 1, false), S::kExploring);
  EXPECT_EQ(update_status(t, {}, 1, true), S::kCovered);
  // On its first visit a cell without candidates is covered at once.
  Subspace u = with(S::kExploring, 1);
  EXPECT_EQ(update_status(u, {}, 1, false), S::kCovered);
}

TEST(TareStatus, ExploringWithNothingPickedIsAlmostCovered) {
  Subspace s = with(S::kExploring);
  EXPECT_EQ(update_status(s, {.candidates = 4, .above_small = 2, .selected = 0}, 1, false), S::kExploring);
  EXPECT_TRUE(s.almost_covered);
  // Picked again: exploring for good.
  EXPECT_EQ(update_status(s, {.candidates = 4, .above_small = 2, .selected = 1}, 1, false), S::kExploring);
  EXPECT_FALSE(s.almost_covered);
}

TEST(TareStatus, ACoveredCellReopensOnlyWhenEnoughViewpointsSeeMuch) {
  Subspace s = with(S::kCovered);
  // A picked viewpoint alone does not reopen it (TARE: only the big-threshold count does).
  EXPECT_EQ(update_status(s, {.candidates = 20, .above_small = 5, .above_big = 3, .selected = 2}, 4, false), S::kCovered);
  EXPECT_EQ(update_status(s, {.candidates = 20, .above_small = 5, .above_big = 4, .selected = 0}, 4, false), S::kExploring);
  EXPECT_TRUE(s.almost_covered);
}

// One candidate viewpoint; `picked` puts it in the final set.
void add(ViewpointSet& set, Vec2 p, int coverage, bool picked) {
  Viewpoint v;
  v.position = p;
  v.coverage = coverage;
  if (picked) set.final.push_back(set.sampled.size());
  set.sampled.push_back(v);
}

TEST(TareSubspaces, TheNeighbourhoodIsTheFiveByFiveCellsAroundTheRobot) {
  EXPECT_THROW(TareSubspaces(0.0, {}), Error);
  TareSubspaces cells(2.0, {});
  cells.update({}, {1.0, 1.0});  // robot in cell (0, 0)
  EXPECT_TRUE(cells.near({2, -2}));
  EXPECT_TRUE(cells.near({-2, 2}));
  EXPECT_FALSE(cells.near({3, 0}));
  EXPECT_FALSE(cells.near({0, -3}));
}

TEST(TareSubspaces, StatusesFollowTheCandidatesAndLeavingCoversAlmostCoveredCells) {
  TareThresholds t;  // small 40, big 67 unknown cells
  TareSubspaces cells(2.0, t);
  ViewpointSet first;
  add(first, {1.2, 1.0}, 50, true);   // cell (0, 0): picked
  add(first, {0.4, 1.8}, 10, false);  // cell (0, 0): 1.0 m from its centre (1, 1), the first 0.2 m
  add(first, {3.0, 1.0}, 45, false);  // cell (1, 0): seen, not picked
  add(first, {5.0, 5.0}, 90, true);   // cell (2, 2): picked
  cells.update(first, {1.0, 1.0});
  EXPECT_EQ(cells.status({0, 0}), S::kExploring);
  EXPECT_EQ(cells.status({1, 0}), S::kUnseen);
  EXPECT_EQ(cells.status({2, 2}), S::kExploring);
  ASSERT_TRUE(cells.find({0, 0})->connection.has_value());
  EXPECT_EQ(*cells.find({0, 0})->connection, (Vec2{1.2, 1.0}));  // the candidate nearest the centre
  EXPECT_EQ(cells.count(S::kExploring), 2);

  // Next cycle: (0, 0) sees little from every candidate -> covered; (2, 2) still sees much but
  // nothing of it is picked -> almost covered.
  ViewpointSet second;
  add(second, {1.0, 1.5}, 12, false);
  add(second, {4.6, 4.4}, 60, false);
  cells.update(second, {1.0, 1.0});
  EXPECT_EQ(cells.status({0, 0}), S::kCovered);
  EXPECT_EQ(cells.status({2, 2}), S::kExploring);
  EXPECT_TRUE(cells.find({2, 2})->almost_covered);

  // The robot drives 12 m away: (2, 2) leaves the neighbourhood almost covered -> covered.
  cells.update({}, {13.0, 1.0});
  EXPECT_FALSE(cells.near({2, 2}));
  EXPECT_EQ(cells.status({2, 2}), S::kCovered);
}

// A free floor x, y in [-10, 10) m with 0.1 m cells, and a wall at x = 1 m from y = -10 to 6 m.
mapping::OccupancyGrid floor_with_wall() {
  using mapping::CellState;
  mapping::OccupancyGrid grid;
  for (int y = -100; y < 100; ++y) {
    for (int x = -100; x < 100; ++x) grid.set_cell({x, y}, x == 10 && y < 60 ? CellState::kOccupied : CellState::kFree);
  }
  return grid;
}

TEST(TareSubspaces, TheGlobalTourVisitsExploringCellsOutsideTheNeighbourhoodByPathDistance) {
  // Robot R (-1, 1); exploring cells left behind at A (-7, 1), B (-1, -7) and, behind the wall,
  // C (9, 1), reached over the wall's end at y = 6 m. By hand (straight legs, the grid's are a few
  // per cent longer): RA 6, RB 8, AB 10; round the wall RC 5.6 + 9.5 = 15.2, AC 9.6 + 9.5 = 19.1,
  // BC 13.4 + 9.5 = 22.9. Closed tours: R-A-B-C 54.1, R-A-C-B 56.0, R-B-A-C 52.3, so A lies
  // between B and C. By straight lines (RC 10, AC 16, BC 12.8) the best would be R-A-B-C (38.8),
  // with B in the middle.
  const auto grid = floor_with_wall();
  TareSubspaces cells(2.0, {});
  for (const Vec2 p : {Vec2{9.0, 1.0}, Vec2{-7.0, 1.0}, Vec2{-1.0, -7.0}}) {
    ViewpointSet set;
    add(set, p, 80, true);
    cells.update(set, p);  // the robot passes each one, picks a viewpoint there and moves on
  }
  const Vec2 robot{-1.0, 1.0};
  cells.update({}, robot);
  ASSERT_EQ(cells.count(S::kExploring), 3);
  mapping::DistanceField field, scratch;
  mapping::DistanceFieldOptions o;
  o.max_distance = 60;
  ASSERT_TRUE(field.compute(grid, robot, o));
  const auto tsp = make_tsp_solver("exact");
  const auto tour = cells.global_tour(grid, robot, field, 60, scratch, *tsp, {});
  ASSERT_TRUE(tour.has_value());
  ASSERT_EQ(tour->cells.size(), 3u);
  EXPECT_EQ(tour->cells[1], (mapping::RegionIndex{-4, 0}));  // A in the middle
  EXPECT_EQ(tour->points[1], (Vec2{-7.0, 1.0}));
  EXPECT_GT(tour->length, 52.0);
  EXPECT_LT(tour->length, 56.0);
}

TEST(TareSubspaces, NoTourWithoutExploringCellsOrWhenNoneIsReachable) {
  const auto grid = floor_with_wall();
  TareSubspaces cells(2.0, {});
  mapping::DistanceField field, scratch;
  ASSERT_TRUE(field.compute(grid, {-1.0, 1.0}));
  const auto tsp = make_tsp_solver();
  cells.update({}, {-1.0, 1.0});
  EXPECT_FALSE(cells.global_tour(grid, {-1.0, 1.0}, field, 60, scratch, *tsp, {}).has_value());
  // An exploring cell whose connection point lies beyond the field's bound is not on the tour.
  ViewpointSet far;
  add(far, {9.0, -9.0}, 80, true);
  cells.update(far, {9.0, -9.0});
  cells.update({}, {-1.0, 1.0});
  mapping::DistanceFieldOptions short_range;
  short_range.max_distance = 5;
  ASSERT_TRUE(field.compute(grid, {-1.0, 1.0}, short_range));
  EXPECT_FALSE(cells.global_tour(grid, {-1.0, 1.0}, field, 5, scratch, *tsp, {}).has_value());
}

}  // namespace
}  // namespace ssr::planning::ssr_planner
