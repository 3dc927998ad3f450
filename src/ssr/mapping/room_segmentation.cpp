// SPDX-License-Identifier: Apache-2.0
#include "ssr/mapping/room_segmentation.hpp"

#include <algorithm>
#include <cmath>

#include "ssr/core/error.hpp"

namespace ssr::mapping {

bool RoomSegmentationOptions::is_valid(std::string* error) const {
  if (!(door_half_width > 0 && door_half_width <= 5.0)) {
    if (error) *error = "door_half_width must be in (0, 5] m, got " + std::to_string(door_half_width);
    return false;
  }
  if (!(min_core_area >= 0 && min_core_area <= 100.0)) {
    if (error) *error = "min_core_area must be in [0, 100] m², got " + std::to_string(min_core_area);
    return false;
  }
  return true;
}

void RoomSegmentation::compute(const OccupancyGrid& grid, const RoomSegmentationOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw Error("room segmentation: " + why);
  min_ = grid.min_index();
  width_ = grid.width();
  height_ = grid.height();
  rooms_ = 0;
  adjacent_.clear();
  const std::size_t pw = padded_width(), cells = pw * (static_cast<std::size_t>(height_) + 2);
  const double r = options.door_half_width / grid.resolution();
  const auto limit2 = static_cast<int>(std::floor(r * r + 1e-6));  // blocked: dx² + dy² <= this
  int reach = 0;                                                    // columns a blocking cell can lie in
  while ((reach + 1) * (reach + 1) <= limit2) ++reach;
  const auto cap = static_cast<std::uint16_t>(std::min(reach + 1, 65535));

  // Known free cells, and each cell's vertical distance to the nearest occupied cell of its column.
  const auto view = grid.state_view();
  free_.assign(cells, 0);
  vertical_.assign(cells, cap);
  for (int y = 0; y < height_; ++y) {
    const CellState* row = view.cells + static_cast<std::size_t>(y) * view.width;
    std::uint8_t* out = free_.data() + (static_cast<std::size_t>(y) + 1) * pw + 1;
    std::uint16_t* v = vertical_.data() + (static_cast<std::size_t>(y) + 1) * pw + 1;
    for (int x = 0; x < width_; ++x) {
      out[x] = row[x] == CellState::kFree;
      if (row[x] == CellState::kOccupied) v[x] = 0;
    }
  }
  // Row by row (the buffers are row-major): down the columns, then up.
  const std::size_t w = static_cast<std::size_t>(width_), h = static_cast<std::size_t>(height_);
  auto relax = [&](std::size_t y, std::size_t from) {
    std::uint16_t* v = vertical_.data() + y * pw;
    const std::uint16_t* u = vertical_.data() + from * pw;
    for (std::size_t x = 1; x <= w; ++x) v[x] = std::min<std::uint16_t>(v[x], std::min<std::uint16_t>(cap, u[x] + 1));
  };
  for (std::size_t y = 2; y <= h; ++y) relax(y, y - 1);
  for (std::size_t y = h - 1; y >= 1; --y) relax(y, y + 1);

  // Cores: free cells with no occupied cell centre within door_half_width. A column whose nearest
  // occupied cell is v rows away blocks the row's cells within half[v] columns of it.
  std::vector<int> half(static_cast<std::size_t>(reach) + 1);
  for (int v = 0; v <= reach; ++v)
    while ((half[v] + 1) * (half[v] + 1) + v * v <= limit2) ++half[v];
  constexpr int kCore = -2;
  room_.assign(cells, kNone);
  std::vector<int> cover(pw + 1);  // per row: +1 where a blocked interval starts, −1 past its end
  for (std::size_t y = 1; y <= h; ++y) {
    const std::uint16_t* v = vertical_.data() + y * pw;
    std::fill(cover.begin(), cover.end(), 0);
    for (int x = 1; x <= width_; ++x) {
      if (v[x] > reach) continue;
      const int span = half[v[x]];
      ++cover[static_cast<std::size_t>(std::max(1, x - span))];
      --cover[static_cast<std::size_t>(std::min(width_, x + span) + 1)];
    }
    int blocking = 0;
    for (std::size_t x = 1; x <= w; ++x) {
      blocking += cover[x];
      if (blocking == 0 && free_[y * pw + x]) room_[y * pw + x] = kCore;
    }
  }

  // Rooms: the connected cores of at least min_core_area, numbered in scan order.
  const std::ptrdiff_t steps[4] = {1, -1, static_cast<std::ptrdiff_t>(pw), -static_cast<std::ptrdiff_t>(pw)};
  const auto min_cells = static_cast<std::size_t>(std::ceil(options.min_core_area / (grid.resolution() * grid.resolution())));
  queue_.clear();
  std::vector<std::uint32_t> component;
  for (std::size_t seed = 0; seed < cells; ++seed) {
    if (room_[seed] != kCore) continue;
    component.assign(1, static_cast<std::uint32_t>(seed));
    room_[seed] = rooms_;
    for (std::size_t i = 0; i < component.size(); ++i)
      for (const auto s : steps) {
        const std::size_t n = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(component[i]) + s);
        if (room_[n] == kCore) {
          room_[n] = rooms_;
          component.push_back(static_cast<std::uint32_t>(n));
        }
      }
    if (component.size() < min_cells) {
      for (const auto c : component) room_[c] = kNone;
      continue;
    }
    ++rooms_;
  }
  for (std::size_t o = 0; o < cells; ++o)
    if (room_[o] >= 0) queue_.push_back(static_cast<std::uint32_t>(o));

  // Every other free cell joins the room whose wavefront reaches it first.
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const std::size_t c = queue_[head];
    for (const auto s : steps) {
      const std::size_t n = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + s);
      if (!free_[n] || room_[n] != kNone) continue;
      room_[n] = room_[c];
      queue_.push_back(static_cast<std::uint32_t>(n));
    }
  }

  // Sizes, and which rooms reach unknown space: a neighbour neither free nor occupied (the padding
  // is neither, and vertical_ is 0 exactly at occupied cells).
  cell_area_ = grid.resolution() * grid.resolution();
  cells_.assign(static_cast<std::size_t>(rooms_), 0);
  open_.assign(static_cast<std::size_t>(rooms_), 0);
  for (const std::size_t c : queue_) {
    const auto k = static_cast<std::size_t>(room_[c]);
    ++cells_[k];
    for (const auto s : steps) {
      const std::size_t n = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + s);
      if (!free_[n] && vertical_[n] != 0) open_[k] = 1;
    }
  }

  for (std::size_t o = 0; o + pw < cells; ++o) {
    const int a = room_[o];
    if (a < 0) continue;
    for (const std::size_t n : {o + 1, o + pw}) {
      const int b = room_[n];
      if (b >= 0 && b != a) adjacent_.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(adjacent_.begin(), adjacent_.end());
  adjacent_.erase(std::unique(adjacent_.begin(), adjacent_.end()), adjacent_.end());
}

int RoomSegmentation::room_of(const CellIndex& c) const { return inside(c) ? room_[offset(c)] : kNone; }

int RoomSegmentation::room_near(const CellIndex& c, int radius) const {
  for (int ring = 0; ring <= radius; ++ring) {
    int best = kNone, best_d2 = 0;
    for (int dy = -ring; dy <= ring; ++dy)
      for (int dx = -ring; dx <= ring; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != ring) continue;
        const int room = room_of({c.x + dx, c.y + dy});
        const int d2 = dx * dx + dy * dy;
        if (room != kNone && (best == kNone || d2 < best_d2)) best = room, best_d2 = d2;
      }
    if (best != kNone) return best;
  }
  return kNone;
}

}  // namespace ssr::mapping
