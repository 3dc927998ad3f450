// SPDX-License-Identifier: Apache-2.0
#pragma once
// TARE's global layer (Cao et al., RSS 2021; its code: github.com/caochao39/tare_planner,
// src/grid_world/grid_world.cpp), the global layer of the `tare` planner:
//  - the floor is cut into subspaces, square cells a fifth of the local horizon wide (TARE's
//    kCellSize = viewpoint lattice width / 5), so the 5 x 5 cells around the robot are its
//    neighbourhood, the part of the world the local layer plans in;
//  - a cell's status (unseen, exploring, covered) changes only while the cell is near the robot,
//    from the local layer's candidate viewpoints inside it (UpdateCellStatus);
//  - the global path is a tour from the robot through every exploring cell that is not near and
//    back (SolveGlobalTSP, with OR-Tools there, TspSolver here), over path distances on the map
//    (TARE: its keypose graph); the local tour then ends where the global path begins.
// Unlike the sub-regions of SSR-ZSON (§III-C/D) cells carry no score and no coverage memory: a
// covered cell is one whose viewpoints see nothing new, and it reopens when many of them do again.
#include <optional>
#include <unordered_map>
#include <vector>

#include "ssr/mapping/distance_field.hpp"
#include "ssr/mapping/occupancy_grid.hpp"
#include "ssr/mapping/subregion_grid.hpp"
#include "ssr/planning/ssr/tsp.hpp"
#include "ssr/planning/ssr/viewpoints.hpp"

namespace ssr::planning::ssr_planner {

enum class SubspaceStatus { kUnseen, kExploring, kCovered };
const char* to_string(SubspaceStatus s);

/// What this cycle's local candidates say about one cell near the robot.
struct SubspaceCounts {
  int candidates = 0;   ///< candidate viewpoints inside the cell
  int above_small = 0;  ///< of them, seeing at least the small coverage threshold
  int above_big = 0;    ///< of them, seeing at least the big one
  int selected = 0;     ///< of them, picked for the local tour
};

struct Subspace {
  SubspaceStatus status = SubspaceStatus::kUnseen;
  bool almost_covered = false;     ///< exploring, but no viewpoint of it was picked: covered once it is left
  int visits = 0;                  ///< times the cell entered the robot's neighbourhood
  std::optional<Vec2> connection;  ///< where the global path enters the cell: its candidate nearest the centre
};

/// TARE's status rule for one cell near the robot (UpdateCellStatus, in its order of cases), with
/// `reopen_count` = the above-big count that turns a covered cell back into exploring and
/// `robot_inside` = the robot within one cell size of the cell's centre. Updates `s` and returns
/// its new status.
SubspaceStatus update_status(Subspace& s, const SubspaceCounts& c, int reopen_count, bool robot_inside);

struct TareThresholds {
  int small_coverage = 40;  ///< TARE's kMinAddPointNumSmall (60 surface points), in unknown cells: min_coverage_cells
  int big_coverage = 67;    ///< kMinAddPointNumBig, 100/60 of the small one
  /// kCellCoveredToExploringThr (10) over the 64 lattice viewpoints a TARE cell holds: the share
  /// of a covered cell's candidates that must see the big threshold to reopen it.
  double reopen_share = 10.0 / 64.0;
};

/// The global tour: exploring cells in visiting order and their connection points.
struct GlobalTour {
  std::vector<mapping::RegionIndex> cells;
  std::vector<Vec2> points;
  double length = 0;  ///< closed tour, robot to robot [m]
};

class TareSubspaces {
 public:
  /// Throws ssr::Error unless cell_size > 0.
  TareSubspaces(double cell_size, TareThresholds thresholds);
  void reset();

  /// The neighbourhood becomes the 5 x 5 cells around the robot's (TARE's kGridWorldNearbyGridNum);
  /// each of its cells gets its status from this cycle's candidates inside it (`local.sampled`;
  /// `local.final` = picked). Cells that leave the neighbourhood almost covered become covered.
  void update(const ViewpointSet& local, const Vec2& robot);

  /// The closed tour from `robot` through every exploring cell outside the neighbourhood whose
  /// connection point `from_robot` (the robot's field) reaches; nullopt when there is none. Legs
  /// between cells are path distances (path_cost_matrix, bounded by `max_distance`, `scratch` reused).
  std::optional<GlobalTour> global_tour(const mapping::OccupancyGrid& grid, const Vec2& robot,
                                        const mapping::DistanceField& from_robot, double max_distance,
                                        mapping::DistanceField& scratch, const TspSolver& tsp,
                                        const TspBudget& budget) const;

  /// Whether `c` is in the neighbourhood of the last update.
  bool near(const mapping::RegionIndex& c) const;
  static constexpr int kNeighbourhood = 5;  ///< cells across

  mapping::RegionIndex cell_of(const Vec2& p) const { return geometry_.region_of(p); }
  Vec2 center(const mapping::RegionIndex& c) const { return geometry_.center(c); }
  double cell_size() const { return geometry_.region_size(); }
  SubspaceStatus status(const mapping::RegionIndex& c) const;
  const Subspace* find(const mapping::RegionIndex& c) const;
  int count(SubspaceStatus s) const;

 private:
  mapping::SubregionGrid geometry_;  ///< index arithmetic only
  TareThresholds thresholds_;
  std::unordered_map<mapping::RegionIndex, Subspace, mapping::RegionIndexHash> cells_;
  std::optional<mapping::RegionIndex> at_;  ///< the robot's cell at the last update: its neighbourhood
};

}  // namespace ssr::planning::ssr_planner
