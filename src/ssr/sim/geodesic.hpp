#pragma once
// Geodesic distances on a NavGrid: a multi-source Dijkstra field (8-connected, step costs
// resolution and sqrt(2) * resolution, no corner cutting) from a set of source cells, used by
// the oracle planner, SPL and distance-to-goal. Unreachable = +infinity (an expected outcome).
// A field keeps a pointer to its grid: the grid must outlive the field.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ssr/core/geometry.hpp"
#include "ssr/sim/nav_grid.hpp"
#include "ssr/sim/scene.hpp"

namespace ssr::sim {

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

class GeodesicField {
 public:
  /// Non-navigable or off-grid sources are ignored. `snap_radius` (m) is how far a query point
  /// off the navigable set may be moved to the nearest navigable cell.
  GeodesicField(const NavGrid& grid, const std::vector<CellIndex>& sources, double snap_radius = 0.3);

  const NavGrid& grid() const { return *grid_; }
  bool has_sources() const { return source_count_ > 0; }
  /// Field value of a cell; kUnreachable if outside, not navigable or not connected to a source.
  double distance(const CellIndex& c) const;
  /// Field value at the cell containing p, or at the nearest navigable cell within snap_radius.
  double distance(const Vec2& p) const;
  /// World-frame path from `from` (first point) to a source cell centre (last point), by
  /// steepest descent of the field; empty if unreachable.
  std::vector<Vec2> shortest_path(const Vec2& from) const;
  /// Field value per cell (row-major, NavGrid::offset()).
  const std::vector<double>& values() const { return dist_; }

 private:
  std::optional<CellIndex> snap(const Vec2& p) const;

  const NavGrid* grid_;
  double snap_radius_;
  std::size_t source_count_ = 0;
  std::vector<double> dist_;
};

/// Navigable cells within view_distance of the footprint (rotated box) of any instance of
/// `category` in the scene. Empty if the category is absent.
std::vector<CellIndex> goal_view_cells(const NavGrid& grid, const Scene& scene, const std::string& category,
                                       double view_distance = 1.0);

/// Geodesic distance between two points (kUnreachable if not connected). Builds a field from b's
/// cell; for many queries build a GeodesicField once.
double geodesic_distance(const NavGrid& grid, const Vec2& a, const Vec2& b);

}  // namespace ssr::sim
