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

/// The walk of trace_segment as a value, for hot loops written without a callback (a callback's
/// captured state tends to live in memory; a local walk stays in registers):
///   for (SegmentWalk w(a, b, res);; ) { use(w.x, w.y, w.t_enter, w.t_exit); if (!w.advance()) break; }
/// Consecutive cells share an edge (4-connected); the number of cells is |dx| + |dy| + 1 in cells,
/// so the walk always ends exactly at b's cell even when rounding makes boundary crossings ambiguous.
struct SegmentWalk {
  int x = 0, y = 0;     ///< the current cell
  double t_enter = 0;   ///< segment parameter in [0, 1] where the walk enters it ...
  double t_exit = 1.0;  ///< ... and leaves it

  SegmentWalk(const Vec2& a, const Vec2& b, double resolution) {
    const raytrace_detail::Axis ax(a.x, b.x, resolution);
    const raytrace_detail::Axis ay(a.y, b.y, resolution);
    x = ax.cell, y = ay.cell;
    end_x_ = ax.end, end_y_ = ay.end;
    step_x_ = ax.step, step_y_ = ay.step;
    tx_ = ax.t_max, ty_ = ay.t_max;
    dtx_ = ax.t_delta, dty_ = ay.t_delta;
    remaining_ = std::abs(ax.end - ax.cell) + std::abs(ay.end - ay.cell);
    decide();
  }
  /// Cells left to visit, the current one included.
  int cells_left() const { return remaining_ + 1; }
  /// Moves to the next cell; false (and no move) at b's cell.
  bool advance() {
    if (remaining_ == 0) return false;
    --remaining_;
    t_enter = t_exit;
    if (next_is_x_) {
      x += step_x_;
      tx_ += dtx_;
    } else {
      y += step_y_;
      ty_ += dty_;
    }
    decide();
    return true;
  }

 private:
  void decide() {
    if (remaining_ == 0) {
      t_exit = 1.0;
      return;
    }
    // Once an axis has reached its end cell it must not step again (robust against rounding).
    next_is_x_ = y == end_y_ || (x != end_x_ && tx_ < ty_);
    t_exit = std::min(next_is_x_ ? tx_ : ty_, 1.0);
  }

  int end_x_ = 0, end_y_ = 0, step_x_ = 0, step_y_ = 0, remaining_ = 0;
  double tx_ = 0, ty_ = 0, dtx_ = 0, dty_ = 0;
  bool next_is_x_ = false;
};

/// Visits, in order, every cell the segment a->b passes through (SegmentWalk), from a's cell to
/// b's cell inclusive, calling `visit(CellIndex, t_enter, t_exit)`. Stops early when `visit`
/// returns false. Returns false if stopped early.
template <typename Visit>
bool trace_segment(const Vec2& a, const Vec2& b, double resolution, Visit&& visit) {
  for (SegmentWalk w(a, b, resolution);;) {
    if (!visit(CellIndex{w.x, w.y}, w.t_enter, w.t_exit)) return false;
    if (!w.advance()) return true;
  }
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
