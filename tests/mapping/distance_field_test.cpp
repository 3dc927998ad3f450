// SPDX-License-Identifier: Apache-2.0
// Dijkstra distance field: agrees with A*, respects its bound, gives paths and nearest cells.
#include <gtest/gtest.h>

#include <cmath>

#include "occupancy_test_scans.hpp"
#include "ssr/core/error.hpp"
#include "ssr/core/random.hpp"
#include "ssr/mapping/distance_field.hpp"
#include "ssr/mapping/grid_search.hpp"
#include "ssr/mapping/path_planner.hpp"

namespace ssr::mapping {
namespace {

using test::centre;
using test::fill;

OccupancyGrid cluttered_grid(std::uint64_t seed, int n, int obstacles, const OccupancyOptions& options = {}) {
  OccupancyGrid grid(options);
  fill(grid, 0, 0, n - 1, n - 1, CellState::kFree);
  Rng rng(seed);
  for (int i = 0; i < obstacles; ++i)
    grid.set_cell({rng.range(0, n - 1), rng.range(0, n - 1)}, CellState::kOccupied);
  return grid;
}

TEST(DistanceField, EqualsAStarLengthsOnRandomGrids) {
  PathPlanner planner;
  DistanceField field;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const OccupancyGrid grid = cluttered_grid(seed, 50, 60);
    Rng rng(seed + 100);
    CellIndex source;
    do {
      source = {rng.range(0, 49), rng.range(0, 49)};
    } while (!grid.is_traversable(source));
    ASSERT_TRUE(field.compute(grid, grid.to_world(source)));
    EXPECT_EQ(field.source_cell(), source);
    EXPECT_EQ(field.reached().front(), source);
    int compared = 0;
    for (int y = 0; y < 50; y += 3) {
      for (int x = 0; x < 50; x += 3) {
        const PathResult r =
            planner.plan(grid, grid.to_world(source), grid.to_world({x, y}), {.snap_radius = 0.0});
        const auto d = field.distance({x, y});
        ASSERT_EQ(r.ok(), d.has_value()) << x << "," << y;
        if (!d) continue;
        EXPECT_NEAR(*d, r.grid_length, 1e-9) << x << "," << y;
        ++compared;
      }
    }
    EXPECT_GT(compared, 100);
  }
}

TEST(DistanceField, ReachedCellsComeInNonDecreasingDistance) {
  const OccupancyGrid grid = cluttered_grid(4, 40, 30);
  DistanceField field;
  ASSERT_TRUE(field.compute(grid, {2.0, 2.0}));
  double last = 0.0;
  for (const CellIndex& c : field.reached()) {
    const double d = *field.distance(c);
    EXPECT_GE(d, last - 1e-12);
    last = d;
  }
}

// The search is lazy: each query settles cells only until it can answer. Whatever the queries and
// their order, the answers must be those of the field searched to the end first.
TEST(DistanceField, LazyQueriesInAnyOrderAnswerAsTheFullSearch) {
  int fields = 0;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    // No inflation, so that obstacles leave many corridors: wavefronts meet behind each obstacle,
    // where a cell's first distance is often not its last.
    OccupancyOptions bare;
    bare.robot_radius = 0.0;
    bare.inflation_margin = 0.0;
    const OccupancyGrid grid = cluttered_grid(seed + 20, 60, 500, bare);
    DistanceFieldOptions options;
    options.max_distance = 3.0;  // some free cells lie beyond the bound: never reached
    CellIndex start{30, 30};
    while (start.x < 59 && !grid.is_traversable(start)) ++start.x;
    if (!grid.is_traversable(start)) continue;
    const Vec2 source = grid.to_world(start);
    DistanceField full;
    ASSERT_TRUE(full.compute(grid, source, options));
    const std::vector<CellIndex> order = full.reached();
    if (order.size() < 100u) continue;

    DistanceField lazy;
    ASSERT_TRUE(lazy.compute(grid, source, options));
    Rng rng(seed);
    // Every cell and a margin around the grid in random order, then, on a fresh search, each cell
    // in settle order followed by its neighbours: queried just after the cell gave them a first,
    // perhaps not yet final, distance.
    std::vector<CellIndex> queries;
    for (int y = -2; y <= 61; ++y) {
      for (int x = -2; x <= 61; ++x) queries.push_back({x, y});
    }
    for (std::size_t i = queries.size() - 1; i > 0; --i) std::swap(queries[i], queries[rng.below(i + 1)]);
    const std::size_t fresh = queries.size();
    for (const CellIndex& c : order) {  // (a cell never reached would settle everything)
      queries.push_back(c);
      for (const GridMove& m : kGridMoves) {
        if (full.distance({c.x + m.dx, c.y + m.dy})) queries.push_back({c.x + m.dx, c.y + m.dy});
      }
    }
    std::size_t reached = 0;
    for (std::size_t q = 0; q < queries.size(); ++q) {
      if (q == fresh) {
        EXPECT_EQ(lazy.reached(), order);  // the same settle order, also after partial searches
        ASSERT_TRUE(lazy.compute(grid, source, options));
      }
      const CellIndex& c = queries[q];
      const auto d = lazy.distance(c);
      ASSERT_EQ(d.has_value(), full.distance(c).has_value()) << c.x << "," << c.y;
      if (d) {
        ASSERT_EQ(*d, *full.distance(c)) << c.x << "," << c.y;
        ASSERT_EQ(lazy.cell_path_to(c), full.cell_path_to(c)) << c.x << "," << c.y;
        if (q < fresh) ++reached;
      }
      if (q < fresh && q % 64 == 0) {  // nearest-cell searches in between
        const int column = static_cast<int>(q % 60);
        auto in_column = [&](const CellIndex& x) { return x.x == column; };
        ASSERT_EQ(lazy.nearest_reached(in_column), full.nearest_reached(in_column));
      }
    }
    EXPECT_EQ(reached, order.size());  // the random pass asked every cell once
    EXPECT_EQ(lazy.reached(), order);  // the same settle order, also after partial searches
    EXPECT_EQ(lazy.reached_count(), order.size());
    ++fields;
  }
  EXPECT_GE(fields, 4);
}

TEST(DistanceField, StopsAtTheDistanceBound) {
  OccupancyGrid grid;
  fill(grid, 0, 0, 99, 0,
       CellState::kFree);  // a 1-cell corridor would be inflated; use no inflation
  OccupancyOptions thin;
  thin.robot_radius = 0.0;
  thin.inflation_margin = 0.0;
  OccupancyGrid corridor(thin);
  fill(corridor, 0, 0, 99, 0, CellState::kFree);
  DistanceField field;
  ASSERT_TRUE(field.compute(corridor, centre(corridor, 0, 0), {.max_distance = 2.0}));
  EXPECT_NEAR(*field.distance({20, 0}), 2.0, 1e-9);
  EXPECT_FALSE(field.distance({21, 0}).has_value());
  EXPECT_EQ(field.reached().size(), 21u);
  EXPECT_FALSE(field.distance({5, 1}).has_value());  // unknown
}

TEST(DistanceField, PathToFollowsTheShortestPathAroundAWall) {
  OccupancyGrid grid;
  fill(grid, 0, 0, 29, 29, CellState::kFree);
  fill(grid, 15, 0, 15, 20, CellState::kOccupied);
  DistanceField field;
  const Vec2 source{0.83, 0.52};
  ASSERT_TRUE(field.compute(grid, source));
  const CellIndex target{22, 5};
  const auto path = field.path_to(grid, target);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->front(), source);
  EXPECT_EQ(path->back(), grid.to_world(target));
  for (std::size_t i = 1; i < path->size(); ++i)
    EXPECT_TRUE(line_of_sight(grid, (*path)[i - 1], (*path)[i], false));
  const PathResult a_star = PathPlanner{}.plan(grid, source, grid.to_world(target));
  EXPECT_NEAR(*field.distance(target), a_star.grid_length, 1e-9);
  const auto cells = field.cell_path_to(target);
  double length = 0.0;
  for (std::size_t i = 1; i < cells.size(); ++i)
    length += distance(grid.to_world(cells[i - 1]), grid.to_world(cells[i]));
  EXPECT_NEAR(length, *field.distance(target), 1e-9);
  // The grid changed: old paths are refused.
  grid.set_cell({1, 28}, CellState::kOccupied);
  EXPECT_THROW(field.path_to(grid, target), Error);
}

TEST(DistanceField, NearestReachedCellSatisfyingAPredicate) {
  OccupancyGrid grid;
  fill(grid, 0, 0, 29, 9, CellState::kFree);  // unknown above y = 9 and right of x = 29
  DistanceField field;
  // Frontiers: the top row (0.4 m away), the bottom and left edges (0.5 m), the right edge.
  ASSERT_TRUE(field.compute(grid, centre(grid, 5, 5)));
  const auto nearest =
      field.nearest_reached([&](const CellIndex& c) { return grid.is_frontier(c); });
  ASSERT_TRUE(nearest.has_value());
  EXPECT_EQ(*nearest, (CellIndex{5, 9}));
  EXPECT_NEAR(*field.distance(*nearest), 0.4, 1e-9);
}

TEST(DistanceField, BlockedSourceEscapesOrFails) {
  OccupancyGrid grid;
  fill(grid, 0, 0, 29, 29, CellState::kFree);
  fill(grid, 10, 0, 10, 29, CellState::kOccupied);
  DistanceField field;
  EXPECT_TRUE(field.compute(grid, {0.88, 1.05}));
  EXPECT_TRUE(field.source_snapped());
  EXPECT_EQ(field.source_cell(), (CellIndex{7, 10}));
  EXPECT_FALSE(field.compute(grid, {0.88, 1.05}, {.snap_radius = 0.0}));
  EXPECT_FALSE(field.valid());
  EXPECT_FALSE(field.distance({7, 10}).has_value());
  EXPECT_THROW(field.compute(grid, {0, 0}, {.max_distance = -1.0}), Error);
}

}  // namespace
}  // namespace ssr::mapping
