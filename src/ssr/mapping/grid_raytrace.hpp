// SPDX-License-Identifier: Apache-2.0
#pragma once
// 2D grid traversal of a segment (Amanatides & Woo, "A Fast Voxel Traversal Algorithm", 1987).
// Cell (i, j) covers [i*res, (i+1)*res) x [j*res, (j+1)*res) in world metres, as in OccupancyGrid.
// Header-only templates so the per-cell callback inlines (this runs for every lidar ray).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "ssr/core/geometry.hpp"

namespace ssr::mapping {

namespace raytrace_detail {

struct Axis {
  int cell = 0;      ///< current cell along this axis
  int end = 0;       ///< cell of the segment's end point
  int step = 0;      ///< -1, 0 or +1
  double t_max = 0;  ///< segment parameter of the next cell boundary on this axis
  double t_delta = 0;

  // Divides (rather than multiplying by 1/res) so cells agree exactly with OccupancyGrid::to_index.
  Axis(double from, double to, double resolution) {
    const double g0 = from / resolution;
    const double g1 = to / resolution;
    cell = static_cast<int>(std::floor(g0));
    end = static_cast<int>(std::floor(g1));
    const double d = g1 - g0;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (end > cell) {
      step = 1;
      t_delta = 1.0 / d;
      t_max = (cell + 1 - g0) / d;
    } else if (end < cell) {
      step = -1;
      t_delta = -1.0 / d;
      t_max = (cell - g0) / d;
    } else {
      t_max = kInf;
      t_delta = kInf;
    }
  }
};

}  // namespace raytrace_detail

/// Visits, in order, every cell the segment a->b passes through, from a's cell to b's cell
/// inclusive, calling `visit(CellIndex, t_enter, t_exit)` with the segment parameters in [0, 1]
/// where it enters and leaves that cell. Stops early when `visit` returns false. Consecutive cells
/// share an edge (4-connected); the number of cells is |dx| + |dy| + 1 in cells, so the walk always
/// ends exactly at b's cell even when rounding makes boundary crossings ambiguous.
/// Returns false if stopped early.
template <typename Visit>
bool trace_segment(const Vec2& a, const Vec2& b, double resolution, Visit&& visit) {
  raytrace_detail::Axis ax(a.x, b.x, resolution);
  raytrace_detail::Axis ay(a.y, b.y, resolution);
  const int steps = std::abs(ax.end - ax.cell) + std::abs(ay.end - ay.cell);
  // The walking state in locals, stepped by branch: a reference to "the axis that steps" would
  // keep both axes in memory, and this loop runs for every cell of every lidar and coverage ray.
  int x = ax.cell, y = ay.cell;
  double tx = ax.t_max, ty = ay.t_max;
  double t = 0.0;
  for (int k = 0; k < steps; ++k) {
    // Once an axis has reached its end cell it must not step again (robust against rounding).
    const bool step_x = y == ay.end || (x != ax.end && tx < ty);
    const double t_exit = std::min(step_x ? tx : ty, 1.0);
    if (!visit(CellIndex{x, y}, t, t_exit)) return false;
    t = t_exit;
    if (step_x) {
      x += ax.step;
      tx += ax.t_delta;
    } else {
      y += ay.step;
      ty += ay.t_delta;
    }
  }
  return visit(CellIndex{x, y}, t, 1.0);
}

/// Like trace_segment but conservative at corners: when the segment passes exactly (within
/// `corner_epsilon` in parameter units) through a grid vertex, both cells beside the vertex are
/// visited too. Used for line-of-sight checks without corner cutting. `visit(CellIndex)`.
template <typename Visit>
bool trace_supercover(const Vec2& a, const Vec2& b, double resolution, Visit&& visit,
                      double corner_epsilon = 1e-9) {
  raytrace_detail::Axis ax(a.x, b.x, resolution);
  raytrace_detail::Axis ay(a.y, b.y, resolution);
  int steps = std::abs(ax.end - ax.cell) + std::abs(ay.end - ay.cell);
  while (steps > 0) {
    if (!visit(CellIndex{ax.cell, ay.cell})) return false;
    const bool both_moving = ax.cell != ax.end && ay.cell != ay.end;
    if (both_moving && std::abs(ax.t_max - ay.t_max) <= corner_epsilon) {
      // Through a vertex: the two side cells touch the segment at one point; check both.
      if (!visit(CellIndex{ax.cell + ax.step, ay.cell})) return false;
      if (!visit(CellIndex{ax.cell, ay.cell + ay.step})) return false;
      ax.cell += ax.step;
      ax.t_max += ax.t_delta;
      ay.cell += ay.step;
      ay.t_max += ay.t_delta;
      steps -= 2;
      continue;
    }
    const bool step_x = ay.cell == ay.end || (ax.cell != ax.end && ax.t_max < ay.t_max);
    raytrace_detail::Axis& axis = step_x ? ax : ay;
    axis.cell += axis.step;
    axis.t_max += axis.t_delta;
    --steps;
  }
  return visit(CellIndex{ax.cell, ay.cell});
}

}  // namespace ssr::mapping
