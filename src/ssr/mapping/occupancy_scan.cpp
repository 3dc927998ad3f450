// SPDX-License-Identifier: Apache-2.0
// Integration of one lidar scan into the occupancy grid.
//
// Rules (the header summarises them):
//  1. Every finite point is a ray from the sensor origin. A ray longer than max_range is cut at
//     max_range and its end is not a hit.
//  2. A point with floor_z + obstacle_min_z < z <= floor_z + obstacle_max_z is a hit on its cell.
//  3. The projected ray clears the cells it crosses, but only on the part where the 3D ray is at or
//     below floor_z + obstacle_max_z (the crossing parameter is solved from the linear height
//     profile). Above that height the ray passes over anything the robot could collide with, e.g.
//     a ray rising over a table to the ceiling must not erase the table. The part below the band
//     (a ray descending to a floor return) does clear: nothing blocked the line of sight there, and
//     per rule 5 it cannot erase an obstacle seen at another height.
//     The end cell of a hit is not cleared; the end cell of a floor return or truncated ray is.
//  4. Each cell is updated at most once per scan, and a hit in this scan wins over any number of
//     rays crossing the cell, so grazing rays through a wall cell do not thin the wall and the
//     result does not depend on the order of the points.
//  5. Evidence: a hit adds hit_evidence (an unknown cell starts at 0); a crossing removes
//     miss_evidence, clamped to [min_evidence, max_evidence]; occupied iff evidence > 0. A crossing
//     counts against an occupied cell only if the ray's height inside that cell comes within
//     clear_height_tolerance of the range of heights at which the cell was hit. A table top hit at
//     0.75 m is thus not contradicted by rays passing under it at 0.3 m or over it at 1.0 m, while
//     a wall hit over its whole height is contradicted by any ray through the band. Cells within
//     contradiction_margin of a ray's return are not contradicted by that ray (it approaches the
//     surface it hits at grazing heights); they are still marked free if unknown or free.
#include <algorithm>
#include <cmath>

#include "ssr/core/error.hpp"
#include "ssr/mapping/grid_raytrace.hpp"
#include "ssr/mapping/occupancy_grid.hpp"

namespace ssr::mapping {

namespace {

// A touched cell without either flag was only crossed (missed) by this scan.
enum ScanFlag : std::uint8_t { kHit = 1, kContradict = 4 };
constexpr int kHeightLevels = 255;  // hit heights are stored in one byte across the band

}  // namespace

double OccupancyGrid::height_quantum() const {
  return (options_.obstacle_max_z - options_.obstacle_min_z) / kHeightLevels;
}

void OccupancyGrid::touch_hit(const CellIndex& c, double z) {
  const std::size_t off = offset(c);
  const double level = (z - (options_.floor_z + options_.obstacle_min_z)) / height_quantum();
  const auto lo =
      static_cast<std::uint8_t>(std::clamp(std::floor(level), 0.0, double{kHeightLevels}));
  const auto hi =
      static_cast<std::uint8_t>(std::clamp(std::ceil(level), 0.0, double{kHeightLevels}));
  if (scan_stamp_[off] != scan_id_) {
    scan_stamp_[off] = scan_id_;
    scan_flags_[off] = kHit;
    settled_stamp_[off] = scan_id_;
    touched_.push_back(static_cast<std::uint32_t>(off));
    if (cells_[off] != CellState::kOccupied) {  // start a fresh height range
      hit_z_lo_[off] = lo;
      hit_z_hi_[off] = hi;
      return;
    }
  }
  hit_z_lo_[off] = std::min(hit_z_lo_[off], lo);
  hit_z_hi_[off] = std::max(hit_z_hi_[off], hi);
}

void OccupancyGrid::touch_miss(std::size_t off, double z_lo, double z_hi, bool may_contradict) {
  if (scan_stamp_[off] != scan_id_) {
    scan_stamp_[off] = scan_id_;
    scan_flags_[off] = 0;
    touched_.push_back(static_cast<std::uint32_t>(off));
  }
  std::uint8_t& flags = scan_flags_[off];
  if (flags & (kHit | kContradict)) return;
  if (cells_[off] != CellState::kOccupied) {
    settled_stamp_[off] = scan_id_;
    return;
  }
  if (!may_contradict) return;
  const double base = options_.floor_z + options_.obstacle_min_z;
  const double tol = options_.clear_height_tolerance;
  const double hit_lo = base + hit_z_lo_[off] * height_quantum() - tol;
  const double hit_hi = base + hit_z_hi_[off] * height_quantum() + tol;
  if (z_lo <= hit_hi && z_hi >= hit_lo) {
    flags |= kContradict;
    settled_stamp_[off] = scan_id_;
  }
}

void OccupancyGrid::apply_scan(ScanUpdateStats& stats) {
  const int w = width();
  for (const std::uint32_t off : touched_) {
    const std::uint8_t flags = scan_flags_[off];
    const CellState old = cells_[off];
    int e = old == CellState::kUnknown ? 0 : evidence_[off];
    if (flags & kHit) {
      e = std::min(options_.max_evidence, e + options_.hit_evidence);
    } else if (old != CellState::kOccupied || (flags & kContradict)) {
      e = std::max(options_.min_evidence, e - options_.miss_evidence);
    }
    evidence_[off] = static_cast<std::int8_t>(e);
    const CellState now = e > 0 ? CellState::kOccupied : CellState::kFree;
    if (now != old) {
      ++stats.cells_changed;
      set_state(off,
                CellIndex{min_.x + static_cast<int>(off % static_cast<std::uint32_t>(w)),
                          min_.y + static_cast<int>(off / static_cast<std::uint32_t>(w))},
                now);
    }
  }
  stats.cells_touched = touched_.size();
  touched_.clear();
}

ScanUpdateStats OccupancyGrid::integrate(const Vec3& origin, std::span<const Vec3> given) {
  if (!is_finite(origin)) throw Error("OccupancyGrid::integrate: sensor origin is not finite");
  ScanUpdateStats stats;
  stats.points = given.size();
  const std::span<const Vec3> points =
      options_.scan_voxel_size > 0 ? voxel_filter_.filter(given, options_.scan_voxel_size) : given;
  stats.rays = points.size();
  const double band_lo = options_.floor_z + options_.obstacle_min_z;
  const double band_hi = options_.floor_z + options_.obstacle_max_z;
  const double max_range = options_.max_range;

  // The end of each ray after truncation; returns false for points that are skipped.
  auto ray_end = [&](const Vec3& p, Vec3& end, bool& truncated) {
    if (!is_finite(p)) return false;
    const Vec3 d = p - origin;
    const double r = d.norm();
    truncated = r > max_range;
    end = truncated ? origin + d * (max_range / r) : p;
    return true;
  };

  // Pass 0: grow once for the whole scan.
  CellIndex lo = to_index(origin.xy());
  CellIndex hi = lo;
  Vec3 end;
  bool truncated = false;
  for (const Vec3& p : points) {
    if (!ray_end(p, end, truncated)) {
      ++stats.rejected;
      continue;
    }
    const CellIndex c = to_index(end.xy());
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
  }
  grow_to_include(lo, hi);
  if (++scan_id_ == 0) {  // wrapped: old stamps could collide with new ids
    std::fill(scan_stamp_.begin(), scan_stamp_.end(), 0u);
    std::fill(settled_stamp_.begin(), settled_stamp_.end(), 0u);
    scan_id_ = 1;
  }

  // Pass 1: hits (before any clearing, so hits win regardless of point order).
  for (const Vec3& p : points) {
    if (!ray_end(p, end, truncated)) continue;
    if (truncated) {
      ++stats.truncated;
    } else if (p.z <= band_lo) {
      ++stats.floor_returns;
    } else if (p.z > band_hi) {
      ++stats.high_returns;
    } else {
      ++stats.hits;
      touch_hit(to_index(p.xy()), p.z);
    }
  }

  // Pass 2: clearing along the part of each ray at or below the top of the band.
  const double res = options_.resolution;
  // The grid does not grow during this pass: its bounds and arrays are read through locals, which
  // the compiler cannot keep in registers across the byte stores of touch_miss otherwise.
  const int min_x = min_.x, min_y = min_.y;
  const std::size_t width = static_cast<std::size_t>(this->width());
  const std::uint32_t* const settled = settled_stamp_.data();
  const std::uint32_t id = scan_id_;
  for (const Vec3& p : points) {
    if (!ray_end(p, end, truncated)) continue;
    const bool is_hit = !truncated && p.z > band_lo && p.z <= band_hi;
    const double dz = end.z - origin.z;
    double t_begin = 0.0;
    double t_end = 1.0;
    if (dz > 0.0) {
      t_end = std::min(1.0, (band_hi - origin.z) / dz);
    } else if (dz < 0.0) {
      t_begin = std::max(0.0, (band_hi - origin.z) / dz);
    } else if (origin.z > band_hi) {
      continue;
    }
    if (t_begin > t_end) continue;
    const std::size_t end_off = offset(to_index(end.xy()));
    // Cells the ray leaves after this parameter lie within contradiction_margin of the return.
    // A truncated ray ends in mid-air: there is no surface to protect.
    const double length_2d = std::sqrt((end.xy() - origin.xy()).squared_norm());
    double t_margin = 1.0;
    if (!truncated) {
      t_margin = length_2d > options_.contradiction_margin
                     ? 1.0 - options_.contradiction_margin / length_2d
                     : 0.0;
    }
    // The walk is written out and collects the cells to update in room made beforehand, so the
    // loop holds no call and its state stays in registers (it runs for every cell of ~10 000 rays
    // per scan). Updating them after the walk changes nothing: a walk crosses each cell once, so
    // no cell's update can change what the same ray does to a later cell.
    SegmentWalk w(origin.xy(), end.xy(), res);
    const std::size_t most = static_cast<std::size_t>(w.cells_left());
    if (pending_misses_.size() < most) pending_misses_.resize(most);
    PendingMiss* const pending = pending_misses_.data();
    std::size_t n = 0;
    do {
      if (w.t_enter > t_end) break;  // the rest of the ray is above the band
      const std::size_t off = static_cast<std::size_t>(w.y - min_y) * width + static_cast<std::size_t>(w.x - min_x);
      if (is_hit && off == end_off) continue;
      // Fast path: most cells near the sensor are crossed by many rays of the scan; once a cell
      // is hit, contradicted, or marked missed while not occupied, further rays change nothing.
      if (settled[off] == id) continue;
      const double s0 = std::max(w.t_enter, t_begin);
      const double s1 = std::min(w.t_exit, t_end);
      if (s0 > s1) continue;
      const double z0 = origin.z + s0 * dz;
      const double z1 = origin.z + s1 * dz;
      pending[n++] = {off, std::min(z0, z1), std::max(z0, z1), w.t_exit <= t_margin};
    } while (w.advance());
    for (std::size_t i = 0; i < n; ++i) {
      touch_miss(pending[i].off, pending[i].z_lo, pending[i].z_hi, pending[i].may_contradict);
    }
  }
  apply_scan(stats);
  return stats;
}

}  // namespace ssr::mapping
