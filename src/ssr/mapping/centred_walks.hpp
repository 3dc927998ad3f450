// SPDX-License-Identifier: Apache-2.0
#pragma once
// The walks of a fixed fan of rays from a cell centre, as cell offsets: SegmentWalk run once for
// the fan instead of once per ray and start (the S_cov rays of every sampled viewpoint, which is
// always a cell centre).
//
// From any cell centre a ray visits the same offsets and enters them at the same distances, up to
// rounding in the last bits of the start's absolute coordinates. That rounding decides the walk
// only at a tie: the ray passes a cell corner (which axis steps first) or ends on a cell edge; such
// a ray is not `walkable` and the caller walks it with SegmentWalk from the absolute start. It also
// decides a comparison of two entry distances whose difference is exactly a distance the caller
// compares such differences with (`along_gaps`, e.g. how far a ray may run into unknown space):
// `gap_tie` names those pairs, and a caller that meets one walks that ray with SegmentWalk too. So
// every walk visits, and every comparison decides, what SegmentWalk gives, bit for bit.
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
  std::size_t rays() const { return walkable_.size(); }
  /// Whether ray k's offsets hold from every cell centre within usable() (no corner or edge tie).
  bool walkable(std::size_t k) const { return walkable_[k] != 0; }
  /// Ray k's cells from the start cell (offset 0, 0) to its end cell, in walk order.
  std::span<const WalkCell> cells(std::size_t k) const {
    return {cells_.data() + begin_[k], cells_.data() + begin_[k + 1]};
  }
  /// The index of ray k's cell whose entry lies one of the gaps beyond cell i's entry (a tie that
  /// rounding decides), or -1; kAnyTie where more than one does.
  int gap_tie(std::size_t k, std::size_t i) const { return gap_tie_[begin_[k] + i]; }
  static constexpr int kAnyTie = -2;
  /// The smallest and largest offsets of ray k's cells (to check once that a walk stays inside a
  /// grid).
  CellIndex low(std::size_t k) const { return low_[k]; }
  CellIndex high(std::size_t k) const { return high_[k]; }
  /// Whether walks from cell c may use the offsets: within 2^20 cells of the origin, rounding of
  /// the absolute coordinates stays orders of magnitude below the tie margins.
  static bool usable(const CellIndex& c) {
    constexpr int kLimit = 1 << 20;
    return c.x > -kLimit && c.x < kLimit && c.y > -kLimit && c.y < kLimit;
  }

 private:
  std::vector<WalkCell> cells_;
  std::vector<std::size_t> begin_;  ///< ray k's cells are cells_[begin_[k], begin_[k + 1])
  std::vector<std::uint8_t> walkable_;
  std::vector<int> gap_tie_;  ///< per cell, as cells_
  std::vector<CellIndex> low_, high_;
};

}  // namespace ssr::mapping
