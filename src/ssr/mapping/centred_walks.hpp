// SPDX-License-Identifier: Apache-2.0
#pragma once
// The walks of a fixed fan of rays from a cell centre, as cell offsets: SegmentWalk run once for
// the fan instead of once per ray and start (the S_cov rays of every sampled viewpoint, which is
// always a cell centre).
//
// From any cell centre a ray visits the same offsets and enters them at the same distances, up to
// rounding in the last bits of the start's absolute coordinates. That rounding decides the walk
// only at a tie: the ray passes a cell corner (which axis steps first), ends on a cell edge, or two
// of its cells' entry distances differ by exactly a distance the caller compares such differences
// with (`along_gaps`, e.g. how far a ray may run into unknown space). A ray with such a tie is
// marked inexact: the caller walks it with SegmentWalk from the absolute start, so every walk
// visits what SegmentWalk visits, bit for bit.
#include <cstdint>
#include <span>
#include <vector>

#include "ssr/core/geometry.hpp"

namespace ssr::mapping {

/// One cell of a walk: its offset from the start cell, and where the walk enters it.
struct WalkCell {
  int dx = 0, dy = 0;
  double along = 0;  ///< SegmentWalk's t_enter times the fan's length scale (metres)
};

class CentredWalks {
 public:
  /// `reach[k]`: ray k's end relative to the start, in metres. `along_scale`: metres per unit of
  /// the segment parameter (the caller's along = t_enter * along_scale).
  CentredWalks(std::span<const Vec2> reach, double resolution, double along_scale, std::span<const double> along_gaps);
  std::size_t rays() const { return exact_.size(); }
  /// Whether ray k's offsets hold from every cell centre within usable() (no tie, see above).
  bool exact(std::size_t k) const { return exact_[k] != 0; }
  /// Ray k's cells from the start cell (offset 0, 0) to its end cell, in walk order.
  std::span<const WalkCell> cells(std::size_t k) const {
    return {cells_.data() + begin_[k], cells_.data() + begin_[k + 1]};
  }
  /// Whether walks from cell c may use the offsets: within 2^20 cells of the origin, rounding of
  /// the absolute coordinates stays orders of magnitude below the tie margins.
  static bool usable(const CellIndex& c) {
    constexpr int kLimit = 1 << 20;
    return c.x > -kLimit && c.x < kLimit && c.y > -kLimit && c.y < kLimit;
  }

 private:
  std::vector<WalkCell> cells_;
  std::vector<std::size_t> begin_;  ///< ray k's cells are cells_[begin_[k], begin_[k + 1])
  std::vector<std::uint8_t> exact_;
};

}  // namespace ssr::mapping
