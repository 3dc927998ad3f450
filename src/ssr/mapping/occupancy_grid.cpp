// SPDX-License-Identifier: Apache-2.0
// Storage, growth, cell states and inflation of the occupancy grid. Scan integration is in
// occupancy_scan.cpp, frontiers in occupancy_frontiers.cpp.
#include "ssr/mapping/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ssr/core/error.hpp"

namespace ssr::mapping {

namespace {

/// Allocated bounds are multiples of this many cells, and every growth adds at least half the
/// current extent on the side that grows, so a robot driving in one direction reallocates
/// O(log(distance)) times.
constexpr int kGrowthChunk = 32;
/// Refuse to allocate absurd grids (a bad pose far from the origin would otherwise exhaust memory).
constexpr std::size_t kMaxCells = std::size_t{1}
                                  << 24;  // 16.7 M cells, ~220 MB; 410 m square at 0.1 m

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

template <typename T>
void regrid(std::vector<T>& data, T fill, CellIndex old_min, int old_w, int old_h,
            CellIndex new_min, int new_w, int new_h) {
  std::vector<T> out(static_cast<std::size_t>(new_w) * static_cast<std::size_t>(new_h), fill);
  for (int y = 0; y < old_h; ++y) {
    const auto src = data.begin() + static_cast<std::ptrdiff_t>(y) * old_w;
    const std::size_t dst_row = static_cast<std::size_t>(y + old_min.y - new_min.y);
    const std::size_t dst_col = static_cast<std::size_t>(old_min.x - new_min.x);
    std::copy(src, src + old_w,
              out.begin() +
                  static_cast<std::ptrdiff_t>(dst_row * static_cast<std::size_t>(new_w) + dst_col));
  }
  data.swap(out);
}

}  // namespace

OccupancyGrid::OccupancyGrid(OccupancyOptions options) : options_(options) {
  std::string error;
  if (!options_.is_valid(&error)) throw Error("occupancy options: " + error);
  const double r_cells = options_.inflation_radius() / options_.resolution;
  inflation_cells_ = static_cast<int>(std::floor(r_cells));
  // A cell is blocked when its centre is within the inflation radius of an occupied cell's centre.
  for (int dy = -inflation_cells_; dy <= inflation_cells_; ++dy) {
    for (int dx = -inflation_cells_; dx <= inflation_cells_; ++dx) {
      if (dx * dx + dy * dy <= r_cells * r_cells) inflation_disc_.push_back({dx, dy});
    }
  }
}

void OccupancyGrid::grow_to_include(const CellIndex& lo_in, const CellIndex& hi_in) {
  // Pad by the inflation radius so inflation counts never need cells outside the grid.
  const int pad = inflation_cells_ + 1;
  const CellIndex lo{lo_in.x - pad, lo_in.y - pad};
  const CellIndex hi{hi_in.x + pad, hi_in.y + pad};
  const bool empty = cells_.empty();
  if (!empty && contains(lo) && contains(hi)) return;

  CellIndex nmin = lo;
  CellIndex nmax = hi;
  if (!empty) {
    const int w = width();
    const int h = height();
    nmin.x = lo.x < min_.x ? std::min(lo.x, min_.x - w / 2) : min_.x;
    nmin.y = lo.y < min_.y ? std::min(lo.y, min_.y - h / 2) : min_.y;
    nmax.x = hi.x > max_.x ? std::max(hi.x, max_.x + w / 2) : max_.x;
    nmax.y = hi.y > max_.y ? std::max(hi.y, max_.y + h / 2) : max_.y;
  }
  nmin = {floor_div(nmin.x, kGrowthChunk) * kGrowthChunk,
          floor_div(nmin.y, kGrowthChunk) * kGrowthChunk};
  nmax = {(floor_div(nmax.x, kGrowthChunk) + 1) * kGrowthChunk - 1,
          (floor_div(nmax.y, kGrowthChunk) + 1) * kGrowthChunk - 1};
  const int new_w = nmax.x - nmin.x + 1;
  const int new_h = nmax.y - nmin.y + 1;
  if (static_cast<std::size_t>(new_w) * static_cast<std::size_t>(new_h) > kMaxCells) {
    throw Error("OccupancyGrid: growing to cells [" + std::to_string(nmin.x) + ", " +
                std::to_string(nmax.x) + "] x [" + std::to_string(nmin.y) + ", " +
                std::to_string(nmax.y) +
                "] exceeds the size limit (is the pose or a point far from the origin?)");
  }
  const int old_w = empty ? 0 : width();
  const int old_h = empty ? 0 : height();
  regrid(cells_, CellState::kUnknown, min_, old_w, old_h, nmin, new_w, new_h);
  regrid(evidence_, std::int8_t{0}, min_, old_w, old_h, nmin, new_w, new_h);
  regrid(hit_z_lo_, std::uint8_t{255}, min_, old_w, old_h, nmin, new_w, new_h);
  regrid(hit_z_hi_, std::uint8_t{0}, min_, old_w, old_h, nmin, new_w, new_h);
  regrid(occupied_neighbours_, std::uint16_t{0}, min_, old_w, old_h, nmin, new_w, new_h);
  regrid(scan_stamp_, std::uint32_t{0}, min_, old_w, old_h, nmin, new_w, new_h);
  regrid(settled_stamp_, std::uint32_t{0}, min_, old_w, old_h, nmin, new_w, new_h);
  regrid(scan_flags_, std::uint8_t{0}, min_, old_w, old_h, nmin, new_w, new_h);
  min_ = nmin;
  max_ = nmax;
}

void OccupancyGrid::update_inflation_around(const CellIndex& c, int delta) {
  const std::ptrdiff_t w = width();
  const std::ptrdiff_t base = static_cast<std::ptrdiff_t>(offset(c));
  for (const CellIndex& d : inflation_disc_) {
    auto& count = occupied_neighbours_[static_cast<std::size_t>(base + d.y * w + d.x)];
    count = static_cast<std::uint16_t>(count + delta);
  }
}

void OccupancyGrid::set_state(std::size_t off, const CellIndex& c, CellState s) {
  const CellState old = cells_[off];
  if (old == s) return;
  if (old == CellState::kUnknown) ++known_cells_;
  if (s == CellState::kUnknown) --known_cells_;
  if (old == CellState::kOccupied) {
    --occupied_cells_;
    update_inflation_around(c, -1);
    hit_z_lo_[off] = 255;  // empty height range
    hit_z_hi_[off] = 0;
  }
  if (s == CellState::kOccupied) {
    ++occupied_cells_;
    update_inflation_around(c, +1);
  }
  cells_[off] = s;
  ++revision_;
}

void OccupancyGrid::set_cell(const CellIndex& c, CellState s) {
  grow_to_include(c, c);
  const std::size_t off = offset(c);
  set_state(off, c, s);
  switch (s) {
    case CellState::kUnknown:
      evidence_[off] = 0;
      break;
    case CellState::kFree:
      evidence_[off] = static_cast<std::int8_t>(options_.min_evidence);
      break;
    case CellState::kOccupied:
      evidence_[off] = static_cast<std::int8_t>(options_.max_evidence);
      // Hit heights unknown: treat it as a full-height obstacle, so any ray through the band
      // contradicts it (it still needs max_evidence contradicting scans to disappear).
      hit_z_lo_[off] = 0;
      hit_z_hi_[off] = 255;
      break;
  }
}

void OccupancyGrid::mark_free_disc(const Vec2& center, double radius) {
  if (!is_finite(center) || !(radius >= 0.0) || !std::isfinite(radius)) {
    throw Error("OccupancyGrid::mark_free_disc: non-finite centre or negative radius");
  }
  const CellIndex lo = to_index({center.x - radius, center.y - radius});
  const CellIndex hi = to_index({center.x + radius, center.y + radius});
  const CellIndex center_cell = to_index(center);
  grow_to_include(lo, hi);
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      const CellIndex c{x, y};
      // The cell under the centre is always cleared, even for a radius below half a cell.
      if (!(c == center_cell) && (to_world(c) - center).squared_norm() > radius * radius) continue;
      const std::size_t off = offset(c);
      set_state(off, c, CellState::kFree);
      evidence_[off] = static_cast<std::int8_t>(options_.min_evidence);
    }
  }
}

void OccupancyGrid::passable_row(int y, int x0, int x1, bool unknown_ok, std::uint8_t* out) const {
  if (x1 < x0) return;
  if (!contains({x0, y}) || !contains({x1, y})) throw Error("OccupancyGrid::passable_row: row outside the grid");
  const std::size_t first = offset({x0, y});
  const CellState* cells = cells_.data() + first;
  const std::uint16_t* occupied = occupied_neighbours_.data() + first;
  const auto n = static_cast<std::size_t>(x1 - x0 + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const bool open = cells[i] == CellState::kFree || (unknown_ok && cells[i] == CellState::kUnknown);
    out[i] = open && occupied[i] == 0 ? 1 : 0;
  }
}

}  // namespace ssr::mapping
