// SPDX-License-Identifier: Apache-2.0
// Storage, growth, inflation, frontiers and options of the occupancy grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "occupancy_test_scans.hpp"
#include "ssr/core/error.hpp"
#include "ssr/core/random.hpp"
#include "ssr/mapping/occupancy_grid.hpp"
#include "ssr/mapping/occupancy_options.hpp"

namespace ssr::mapping {
namespace {

using test::fill;

TEST(OccupancyGrid, DefaultOptionsAreValid) {
  std::string error;
  EXPECT_TRUE(OccupancyOptions{}.is_valid(&error)) << error;
  EXPECT_DOUBLE_EQ(OccupancyOptions{}.inflation_radius(), 0.23);
}

TEST(OccupancyGrid, IndicesAreWorldStableFloorDivisions) {
  OccupancyGrid grid;
  EXPECT_EQ(grid.to_index({0.05, 0.05}), (CellIndex{0, 0}));
  EXPECT_EQ(grid.to_index({-0.05, 0.15}), (CellIndex{-1, 1}));
  EXPECT_EQ(grid.to_index({-0.1, -1.0}), (CellIndex{-1, -10}));
  EXPECT_NEAR(grid.to_world({-3, 4}).x, -0.25, 1e-12);
  EXPECT_NEAR(grid.to_world({-3, 4}).y, 0.45, 1e-12);
  EXPECT_EQ(grid.state({1000, -1000}), CellState::kUnknown);
  EXPECT_FALSE(grid.is_traversable({1000, -1000}));
}

TEST(OccupancyGrid, GrowthInAllFourDirectionsPreservesEarlierCells) {
  OccupancyGrid grid;
  Rng rng(3);
  std::vector<std::pair<CellIndex, CellState>> written;
  for (int i = 0; i < 200; ++i) {
    const CellIndex c{static_cast<int>(rng.range(-20, 20)), static_cast<int>(rng.range(-20, 20))};
    const CellState s = rng.bernoulli(0.3) ? CellState::kOccupied : CellState::kFree;
    grid.set_cell(c, s);
    written.erase(
        std::remove_if(written.begin(), written.end(), [&](const auto& w) { return w.first == c; }),
        written.end());
    written.push_back({c, s});
  }
  std::vector<bool> traversable_before;
  for (int y = -25; y <= 25; ++y) {
    for (int x = -25; x <= 25; ++x) traversable_before.push_back(grid.is_traversable({x, y}));
  }
  const CellIndex far[] = {{300, 0}, {-300, 0}, {0, 300}, {0, -300}};
  for (const CellIndex& f : far) {
    grid.set_cell(f, CellState::kOccupied);
    EXPECT_TRUE(grid.contains(f));
    EXPECT_EQ(grid.state(f), CellState::kOccupied);
    for (const auto& [c, s] : written) ASSERT_EQ(grid.state(c), s);
    std::size_t i = 0;
    for (int y = -25; y <= 25; ++y) {
      for (int x = -25; x <= 25; ++x)
        ASSERT_EQ(grid.is_traversable({x, y}), traversable_before[i++]);
    }
  }
  EXPECT_LE(grid.min_index().x, -300);
  EXPECT_GE(grid.max_index().y, 300);
  EXPECT_EQ(grid.occupied_cell_count(), 4 + static_cast<std::size_t>(std::count_if(
                                                written.begin(), written.end(), [](const auto& w) {
                                                  return w.second == CellState::kOccupied;
                                                })));
}

TEST(OccupancyGrid, InflationBlocksCellsCloserThanTheRadius) {
  OccupancyGrid grid;  // inflation radius 0.23 m = 2.3 cells
  grid.mark_free_disc({0.05, 0.05}, 1.0);
  grid.set_cell({0, 0}, CellState::kOccupied);
  // Centre distances: (2,0) 0.2, (2,1) 0.224 < 0.23; (2,2) 0.283, (3,0) 0.3 > 0.23.
  for (const CellIndex c :
       {CellIndex{1, 0}, CellIndex{2, 0}, CellIndex{2, 1}, CellIndex{-1, -2}, CellIndex{0, -2}}) {
    EXPECT_FALSE(grid.is_traversable(c)) << c.x << "," << c.y;
    EXPECT_FALSE(grid.is_clear_of_obstacles(c));
  }
  for (const CellIndex c :
       {CellIndex{2, 2}, CellIndex{3, 0}, CellIndex{-3, 0}, CellIndex{-2, 2}, CellIndex{0, 3}}) {
    EXPECT_TRUE(grid.is_traversable(c)) << c.x << "," << c.y;
  }
  grid.set_cell({0, 0}, CellState::kFree);
  for (int y = -5; y <= 5; ++y) {
    for (int x = -5; x <= 5; ++x) EXPECT_TRUE(grid.is_traversable({x, y})) << x << "," << y;
  }
}

TEST(OccupancyGrid, InflationIsCountedIncrementallyLikeABruteForceCheck) {
  OccupancyOptions options;
  options.robot_radius = 0.31;
  options.inflation_margin = 0.0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    OccupancyGrid grid(options);
    Rng rng(seed);
    grid.mark_free_disc({0.0, 0.0}, 2.0);
    std::vector<CellIndex> occupied;
    for (int i = 0; i < 300; ++i) {  // random writes, including removals
      const CellIndex c{static_cast<int>(rng.range(-15, 15)), static_cast<int>(rng.range(-15, 15))};
      const bool occ = rng.bernoulli(0.2);
      grid.set_cell(c, occ ? CellState::kOccupied : CellState::kFree);
    }
    for (int y = -22; y <= 22; ++y) {
      for (int x = -22; x <= 22; ++x) {
        if (grid.state({x, y}) == CellState::kOccupied) occupied.push_back({x, y});
      }
    }
    for (int y = -20; y <= 20; ++y) {
      for (int x = -20; x <= 20; ++x) {
        bool near = false;
        for (const CellIndex& o : occupied)
          near |= std::hypot(o.x - x, o.y - y) * 0.1 <= 0.31 + 1e-9;
        const bool expected = grid.state({x, y}) == CellState::kFree && !near;
        ASSERT_EQ(grid.is_traversable({x, y}), expected)
            << "seed " << seed << " at " << x << "," << y;
      }
    }
  }
}

TEST(OccupancyGrid, MarkFreeDiscClearsTheFootprint) {
  OccupancyGrid grid;
  grid.set_cell({0, 0}, CellState::kOccupied);
  grid.mark_free_disc({0.05, 0.05}, 0.2);
  EXPECT_EQ(grid.state({0, 0}), CellState::kFree);
  EXPECT_EQ(grid.state({2, 0}), CellState::kFree);     // centre at 0.2 m
  EXPECT_EQ(grid.state({2, 1}), CellState::kUnknown);  // centre at 0.224 m
  EXPECT_EQ(grid.occupied_cell_count(), 0u);
  grid.mark_free_disc({3.05, 0.05}, 0.0);  // tiny radius still frees the cell underneath
  EXPECT_EQ(grid.state({30, 0}), CellState::kFree);
}

// A 10 x 10 free block, walled on the left and bottom, unknown above and to the right, with two
// occupied cells on the right edge splitting its frontier.
OccupancyGrid room_with_two_frontiers() {
  OccupancyGrid grid;
  fill(grid, 0, 0, 9, 9, CellState::kFree);
  fill(grid, -1, -1, -1, 10, CellState::kOccupied);
  fill(grid, -1, -1, 10, -1, CellState::kOccupied);
  grid.set_cell({9, 4}, CellState::kOccupied);
  grid.set_cell({9, 5}, CellState::kOccupied);
  return grid;
}

TEST(OccupancyGrid, FrontierCellsAreFreeCellsWithAnUnknownFourNeighbour) {
  const OccupancyGrid grid = room_with_two_frontiers();
  const auto cells = grid.frontier_cells();
  // Top row y = 9 (10 cells) and the right column x = 9 at y 0..3 and 6..8.
  EXPECT_EQ(cells.size(), 17u);
  for (const CellIndex& c : cells) {
    EXPECT_TRUE(c.y == 9 || (c.x == 9 && c.y != 4 && c.y != 5)) << c.x << "," << c.y;
    EXPECT_TRUE(grid.is_frontier(c));
  }
  EXPECT_FALSE(grid.is_frontier({0, 0}));   // neighbours are walls and free cells
  EXPECT_FALSE(grid.is_frontier({-1, 5}));  // occupied, not free
  EXPECT_FALSE(grid.is_frontier({8, 4}));
}

TEST(OccupancyGrid, FrontierCellsOfARandomGridAreThoseIsFrontierFinds) {
  // The row-wise marking against the cell-by-cell rule, edges of the grid included (outside the
  // grid is unknown, so a free cell on the edge is a frontier cell).
  OccupancyGrid grid;
  Rng rng(5);
  for (int y = -7; y < 9; ++y) {
    for (int x = -5; x < 12; ++x) {
      const double u = rng.uniform();
      if (u < 0.6) grid.set_cell({x, y}, u < 0.45 ? CellState::kFree : CellState::kOccupied);
    }
  }
  std::vector<CellIndex> expected;
  for (int y = grid.min_index().y; y <= grid.max_index().y; ++y) {
    for (int x = grid.min_index().x; x <= grid.max_index().x; ++x) {
      if (grid.is_frontier({x, y})) expected.push_back({x, y});
    }
  }
  ASSERT_GT(expected.size(), 20u);
  EXPECT_EQ(grid.frontier_cells(), expected);
  std::size_t clustered = 0;
  for (const auto& cluster : grid.frontier_clusters(1)) clustered += cluster.cells.size();
  EXPECT_EQ(clustered, expected.size());
}

TEST(OccupancyGrid, FrontierClustersAreEightConnectedWithCentroids) {
  const OccupancyGrid grid = room_with_two_frontiers();
  auto clusters = grid.frontier_clusters(3);
  ASSERT_EQ(clusters.size(), 2u);
  std::sort(clusters.begin(), clusters.end(),
            [](const auto& a, const auto& b) { return a.cells.size() < b.cells.size(); });
  // Lower right: x = 9, y = 0..3.
  EXPECT_EQ(clusters[0].cells.size(), 4u);
  EXPECT_NEAR(clusters[0].centroid.x, 0.95, 1e-9);
  EXPECT_NEAR(clusters[0].centroid.y, 0.20, 1e-9);
  // Upper: top row x = 0..9 at y = 9 plus x = 9 at y = 6..8 (13 cells).
  EXPECT_EQ(clusters[1].cells.size(), 13u);
  const double cx =
      (50.0 + 3 * 9.5) / 13.0 * 0.1;  // cell centres (x + 0.5) * 0.1; sum_{x=0}^{9} = 50
  const double cy = (10 * 9.5 + 6.5 + 7.5 + 8.5) / 13.0 * 0.1;
  EXPECT_NEAR(clusters[1].centroid.x, cx, 1e-9);
  EXPECT_NEAR(clusters[1].centroid.y, cy, 1e-9);
  EXPECT_EQ(grid.frontier_clusters(5).size(), 1u);
  EXPECT_TRUE(OccupancyGrid{}.frontier_clusters().empty());
}

TEST(OccupancyGrid, CountsKnownCells) {
  OccupancyGrid grid;
  fill(grid, 0, 0, 4, 4, CellState::kFree);
  grid.set_cell({2, 2}, CellState::kOccupied);
  EXPECT_EQ(grid.known_cell_count(), 25u);
  grid.set_cell({0, 0}, CellState::kUnknown);
  EXPECT_EQ(grid.known_cell_count(), 24u);
  EXPECT_EQ(grid.occupied_cell_count(), 1u);
}

TEST(OccupancyOptions, InvalidValuesAreRejectedWithTheFieldName) {
  std::string error;
  OccupancyOptions o;
  o.resolution = 0.0;
  EXPECT_FALSE(o.is_valid(&error));
  EXPECT_NE(error.find("resolution"), std::string::npos);
  o = {};
  o.min_evidence = -3;  // == -hit_evidence: one hit would no longer mark free space occupied
  EXPECT_FALSE(o.is_valid(&error));
  EXPECT_NE(error.find("min_evidence"), std::string::npos);
  o = {};
  o.obstacle_max_z = 0.05;
  EXPECT_FALSE(o.is_valid(&error));
  EXPECT_THROW(OccupancyGrid{o}, Error);
}

TEST(OccupancyOptions, ReadsYamlAndRejectsUnknownKeys) {
  const auto node =
      load_yaml_text("resolution: 0.05\nrobot_radius: 0.2\nhit_evidence: 4\n", "test.yaml");
  const OccupancyOptions o = read_occupancy_options(ConfigReader(node, "test.yaml"));
  EXPECT_DOUBLE_EQ(o.resolution, 0.05);
  EXPECT_DOUBLE_EQ(o.robot_radius, 0.2);
  EXPECT_EQ(o.hit_evidence, 4);
  EXPECT_DOUBLE_EQ(o.obstacle_max_z, OccupancyOptions{}.obstacle_max_z);
  EXPECT_THROW(
      read_occupancy_options(ConfigReader(load_yaml_text("resolutoin: 0.1\n", "t.yaml"), "t.yaml")),
      Error);
  try {
    read_occupancy_options(ConfigReader(load_yaml_text("max_range: -1\n", "t.yaml"), "t.yaml"));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("max_range"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ssr::mapping
