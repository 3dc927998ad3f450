#pragma once
// 2D occupancy grid built from lidar scans (shared by every planner).
// Cells are unknown / free / occupied; the grid grows as the robot explores (no bounds are given
// by the simulator). Obstacles come from points in a height band above the floor; traversability
// is free space minus an inflation of the robot radius around occupied cells.
#include <cstdint>
#include <optional>
#include <vector>

#include "ssr/core/geometry.hpp"

namespace ssr::mapping {

enum class CellState : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

struct OccupancyOptions {
  double resolution = 0.1;       ///< metres per cell
  double floor_z = 0.0;          ///< height of the floor in the world frame
  double obstacle_min_z = 0.08;  ///< points higher than floor_z + this are obstacles ...
  double obstacle_max_z = 1.2;   ///< ... up to floor_z + this (the robot's height)
  double max_range = 20.0;       ///< returns farther than this are not integrated
  double robot_radius = 0.18;    ///< inflation radius for traversability
  bool is_valid(std::string* error) const;
};

struct FrontierCluster {
  std::vector<CellIndex> cells;
  Vec2 centroid;
};

class OccupancyGrid {
 public:
  explicit OccupancyGrid(OccupancyOptions options = {});

  /// Integrates one lidar scan taken from `sensor_origin` (world frame).
  void integrate(const Vec3& sensor_origin, const PointCloud& points_world);
  /// Marks the robot's footprint free (a robot stands on free floor).
  void mark_free_disc(const Vec2& center, double radius);

  const OccupancyOptions& options() const { return options_; }
  double resolution() const { return options_.resolution; }
  CellIndex to_index(const Vec2& p) const;
  Vec2 to_world(const CellIndex& c) const;  ///< cell centre
  bool contains(const CellIndex& c) const;
  CellState state(const CellIndex& c) const;  ///< kUnknown outside the grid
  /// Known free and farther than robot_radius from every occupied cell.
  bool is_traversable(const CellIndex& c) const;
  /// Free cell with at least one unknown 4-neighbour.
  bool is_frontier(const CellIndex& c) const;

  CellIndex min_index() const { return min_; }   ///< inclusive bounds of the allocated grid
  CellIndex max_index() const { return max_; }
  std::vector<CellIndex> frontier_cells() const;
  /// 8-connected clusters of frontier cells with at least `min_size` cells.
  std::vector<FrontierCluster> frontier_clusters(std::size_t min_size = 3) const;
  std::size_t known_cell_count() const;
  /// Increments whenever a cell changes state (lets callers skip recomputation).
  std::uint64_t revision() const { return revision_; }

 private:
  // Implementation detail of the mapping module.
  std::size_t offset(const CellIndex& c) const;
  void grow_to_include(const CellIndex& c);
  void set_state(const CellIndex& c, CellState s);
  void update_inflation_around(const CellIndex& c);

  OccupancyOptions options_;
  CellIndex min_{0, 0};
  CellIndex max_{-1, -1};
  std::vector<CellState> cells_;
  std::vector<std::uint16_t> occupied_neighbours_;  ///< occupied cells within the inflation radius
  std::uint64_t revision_ = 0;
};

}  // namespace ssr::mapping
