// SPDX-License-Identifier: Apache-2.0
// Frontier cells (known free cells next to unknown space) and their 8-connected clusters.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "ssr/mapping/occupancy_grid.hpp"

namespace ssr::mapping {

bool OccupancyGrid::is_frontier(const CellIndex& c) const {
  if (state(c) != CellState::kFree) return false;
  return state({c.x + 1, c.y}) == CellState::kUnknown ||
         state({c.x - 1, c.y}) == CellState::kUnknown ||
         state({c.x, c.y + 1}) == CellState::kUnknown ||
         state({c.x, c.y - 1}) == CellState::kUnknown;
}

namespace {

// Row-major flags over the grid: 1 where the cell is a frontier cell. One pass over the state
// array; cells on the grid's edge (whose outside neighbours are unknown) go through is_frontier.
std::vector<std::uint8_t> frontier_marks(const OccupancyGrid& grid) {
  const auto w = static_cast<std::size_t>(std::max(grid.width(), 0));
  const auto h = static_cast<std::size_t>(std::max(grid.height(), 0));
  std::vector<std::uint8_t> mark(w * h, 0);
  const OccupancyGrid::StateView view = grid.state_view();
  constexpr auto kUnknown = CellState::kUnknown;
  for (std::size_t j = 0; j < h; ++j) {
    const CellState* row = view.cells + j * w;
    for (std::size_t i = 0; i < w; ++i) {
      if (row[i] != CellState::kFree) continue;
      const bool edge = i == 0 || j == 0 || i + 1 == w || j + 1 == h;
      const bool frontier =
          edge ? grid.is_frontier({grid.min_index().x + static_cast<int>(i), grid.min_index().y + static_cast<int>(j)})
               : row[i - 1] == kUnknown || row[i + 1] == kUnknown || row[i - w] == kUnknown || row[i + w] == kUnknown;
      if (frontier) mark[j * w + i] = 1;
    }
  }
  return mark;
}

// Row-major flags over the grid: 1 where is_member holds.
template <class IsMember>
std::vector<std::uint8_t> member_marks(const OccupancyGrid& grid, const IsMember& is_member) {
  std::vector<std::uint8_t> mark(static_cast<std::size_t>(grid.width()) * static_cast<std::size_t>(grid.height()), 0);
  for (int y = grid.min_index().y; y <= grid.max_index().y; ++y) {
    for (int x = grid.min_index().x; x <= grid.max_index().x; ++x) {
      if (is_member(CellIndex{x, y})) mark[grid.offset({x, y})] = 1;
    }
  }
  return mark;
}

// 8-connected clusters of the cells marked 1 in `mark` (row-major over the grid), in a
// deterministic order (by the first cell in row-major order). Marks: 0 = not a member, 1 = member
// not yet assigned, 2 = assigned to a cluster.
std::vector<FrontierCluster> clusters(const OccupancyGrid& grid, std::vector<std::uint8_t> mark, std::size_t min_size) {
  std::vector<FrontierCluster> out;
  if (grid.width() <= 0 || grid.height() <= 0) return out;
  const CellIndex lo = grid.min_index(), hi = grid.max_index();
  std::vector<CellIndex> stack;
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      if (mark[grid.offset({x, y})] != 1) continue;
      FrontierCluster cluster;
      mark[grid.offset({x, y})] = 2;
      stack.push_back({x, y});
      while (!stack.empty()) {
        const CellIndex c = stack.back();
        stack.pop_back();
        cluster.cells.push_back(c);
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const CellIndex n{c.x + dx, c.y + dy};
            if (!grid.contains(n)) continue;
            auto& m = mark[grid.offset(n)];
            if (m != 1) continue;
            m = 2;
            stack.push_back(n);
          }
        }
      }
      if (cluster.cells.size() < min_size) continue;
      Vec2 sum;
      for (const CellIndex& c : cluster.cells) sum += grid.to_world(c);
      cluster.centroid = sum / static_cast<double>(cluster.cells.size());
      out.push_back(std::move(cluster));
    }
  }
  return out;
}

}  // namespace

std::vector<CellIndex> OccupancyGrid::frontier_cells() const {
  std::vector<CellIndex> out;
  const std::vector<std::uint8_t> mark = frontier_marks(*this);
  for (int y = min_.y; y <= max_.y; ++y) {
    for (int x = min_.x; x <= max_.x; ++x) {
      if (mark[offset({x, y})]) out.push_back({x, y});
    }
  }
  return out;
}

std::vector<FrontierCluster> OccupancyGrid::frontier_clusters(std::size_t min_size) const {
  return clusters(*this, frontier_marks(*this), min_size);
}

std::vector<FrontierCluster> OccupancyGrid::clusters_of(
    const std::function<bool(const CellIndex&)>& is_member, std::size_t min_size) const {
  return clusters(*this, member_marks(*this, is_member), min_size);
}

}  // namespace ssr::mapping
