// SPDX-License-Identifier: Apache-2.0
#include "ssr/mapping/centred_walks.hpp"

#include <algorithm>
#include <cmath>

#include "ssr/core/error.hpp"
#include "ssr/mapping/grid_raytrace.hpp"

namespace ssr::mapping {
namespace {

// Margins against ties. Within usable() a cell index is below 2^20, so rounding moves a boundary
// crossing by about 1e-9 of the segment and an end point by about 1e-9 of a cell: these margins
// are a hundred times that.
constexpr double kParameterMargin = 1e-7;  // two crossings closer than this: a corner
constexpr double kEdgeMargin = 1e-7;       // end point this close to a cell edge (in cells)
constexpr double kGapMargin = 1e-6;        // an along difference this close to a gap (metres)

bool near_edge(double g) { return std::abs(g - std::round(g)) < kEdgeMargin; }

}  // namespace

CentredWalks::CentredWalks(std::span<const Vec2> reach, double resolution, double along_scale,
                           std::span<const double> along_gaps) {
  if (!(resolution > 0) || !(along_scale > 0)) throw Error("centred walks: need resolution > 0 and along_scale > 0");
  // The start cell's centre: cell (0, 0), whose coordinates carry no rounding to speak of.
  const Vec2 start{0.5 * resolution, 0.5 * resolution};
  begin_.push_back(0);
  for (const Vec2& r : reach) {
    const Vec2 end = start + r;
    bool walkable = !near_edge(end.x / resolution) && !near_edge(end.y / resolution);
    const std::size_t first = cells_.size();
    double previous_t = -1.0;
    for (SegmentWalk w(start, end, resolution);;) {
      if (previous_t >= 0 && w.t_enter - previous_t < kParameterMargin) walkable = false;
      previous_t = w.t_enter;
      cells_.push_back({w.x, w.y, w.t_enter * along_scale});
      if (!w.advance()) break;
    }
    for (std::size_t s = first; s < cells_.size(); ++s) {
      int tie = -1;
      for (std::size_t n = s + 1; n < cells_.size(); ++n) {
        for (const double gap : along_gaps) {
          if (std::abs(cells_[n].along - cells_[s].along - gap) >= kGapMargin) continue;
          tie = tie == -1 ? static_cast<int>(n - first) : kAnyTie;
        }
      }
      gap_tie_.push_back(tie);
    }
    CellIndex low{0, 0}, high{0, 0};
    for (std::size_t i = first; i < cells_.size(); ++i) {
      low = {std::min(low.x, cells_[i].dx), std::min(low.y, cells_[i].dy)};
      high = {std::max(high.x, cells_[i].dx), std::max(high.y, cells_[i].dy)};
    }
    low_.push_back(low);
    high_.push_back(high);
    walkable_.push_back(walkable ? 1 : 0);
    begin_.push_back(cells_.size());
  }
}

}  // namespace ssr::mapping
