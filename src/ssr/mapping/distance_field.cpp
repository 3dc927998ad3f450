// SPDX-License-Identifier: Apache-2.0
#include "ssr/mapping/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssr/core/error.hpp"
#include "ssr/mapping/grid_search.hpp"

namespace ssr::mapping {

namespace {
constexpr double kUnreached = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNoParent = 0xffffffffu;
/// Guards the window size (the distance bound divided by the resolution) against overflow.
constexpr double kMaxWindowCells = 20000.0;
}  // namespace

bool DistanceFieldOptions::is_valid(std::string* error) const {
  auto bad = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!(max_distance > 0.0 && std::isfinite(max_distance))) {
    return bad("max_distance must be > 0, got " + std::to_string(max_distance));
  }
  if (!(snap_radius >= 0.0 && snap_radius <= 5.0))
    return bad("snap_radius must be in [0, 5] m, got " + std::to_string(snap_radius));
  if (!(squeeze_clearance >= 0.0 && squeeze_clearance <= 2.0))
    return bad("squeeze_clearance must be in [0, 2] m, got " + std::to_string(squeeze_clearance));
  return true;
}

namespace {
// Known free with no occupied cell centre within `clearance`.
bool clear_within(const OccupancyGrid& grid, const CellIndex& c, double clearance) {
  if (grid.state(c) != CellState::kFree) return false;
  const double res = grid.resolution();
  const int reach = static_cast<int>(std::floor(clearance / res));
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if ((dx * dx + dy * dy) * res * res > clearance * clearance) continue;
      if (grid.state({c.x + dx, c.y + dy}) == CellState::kOccupied) return false;
    }
  }
  return true;
}
}  // namespace

bool DistanceField::in_window(const CellIndex& c) const {
  return c.x > win_min_.x && c.x < win_min_.x + win_w_ - 1 && c.y > win_min_.y &&
         c.y < win_min_.y + win_h_ - 1;
}

std::size_t DistanceField::local(const CellIndex& c) const {
  return static_cast<std::size_t>(c.y - win_min_.y) * static_cast<std::size_t>(win_w_) +
         static_cast<std::size_t>(c.x - win_min_.x);
}

bool DistanceField::compute(const OccupancyGrid& grid, const Vec2& source,
                            const DistanceFieldOptions& options) {
  std::string error;
  if (!options.is_valid(&error)) throw Error("distance field options: " + error);
  if (!is_finite(source)) throw Error("DistanceField::compute: source is not finite");
  valid_ = false;
  reached_.clear();
  for (auto& bucket : buckets_) bucket.clear();
  bucket_ = next_ = pending_ = 0;
  sorted_ = false;
  last_ = {-1.0, 0};
  win_w_ = win_h_ = 0;
  unknown_ok_ = options.unknown_is_traversable;
  source_ = source;
  resolution_ = grid.resolution();
  grid_revision_ = grid.revision();
  grid_min_ = grid.min_index();
  grid_max_ = grid.max_index();
  const auto start = nearest_passable(grid, source, options.snap_radius, unknown_ok_);
  if (!start) return false;
  source_cell_ = *start;
  source_snapped_ = !(*start == grid.to_index(source));

  // Window: every cell within max_distance (Chebyshev bound of the path length), clipped to the
  // grid.
  const double reach_cells =
      std::min(std::ceil(options.max_distance / resolution_), kMaxWindowCells);
  const int reach = static_cast<int>(reach_cells);
  const CellIndex lo{std::max(source_cell_.x - reach, grid_min_.x),
                     std::max(source_cell_.y - reach, grid_min_.y)};
  const CellIndex hi{std::min(source_cell_.x + reach, grid_max_.x),
                     std::min(source_cell_.y + reach, grid_max_.y)};
  win_min_ = {lo.x - 1, lo.y - 1};
  win_w_ = hi.x - lo.x + 3;
  win_h_ = hi.y - lo.y + 3;
  const std::size_t n = static_cast<std::size_t>(win_w_) * static_cast<std::size_t>(win_h_);
  passable_.assign(n, 0);
  dist_.assign(n, kUnreached);
  parent_.resize(n);
  for (int y = lo.y; y <= hi.y; ++y) {
    const std::size_t row = local({lo.x, y});
    grid.passable_row(y, lo.x, hi.x, unknown_ok_, passable_.data() + row);
    if (!(options.squeeze_clearance > 0)) continue;
    for (int x = lo.x; x <= hi.x; ++x) {
      std::uint8_t& p = passable_[row + static_cast<std::size_t>(x - lo.x)];
      if (!p && clear_within(grid, {x, y}, options.squeeze_clearance)) p = 1;
    }
  }

  const std::ptrdiff_t w = win_w_;
  for (std::size_t k = 0; k < kGridMoves.size(); ++k) {
    step_[k] = kGridMoves[k].dy * w + kGridMoves[k].dx;
    side_a_[k] = kGridMoves[k].dx;
    side_b_[k] = kGridMoves[k].dy * w;
  }
  max_cells_ = options.max_distance / resolution_;
  const auto s_off = static_cast<std::uint32_t>(local(source_cell_));
  dist_[s_off] = 0.0;
  parent_[s_off] = kNoParent;
  buckets_[0].push_back({0.0, s_off});
  pending_ = 1;
  valid_ = true;
  return true;
}

bool DistanceField::settle_next() const {
  auto bucket_of = [](double d) {
    return static_cast<std::size_t>(d * kBucketsPerCell) % kBuckets;
  };
  auto by_distance = [](const OpenNode& a, const OpenNode& b) {
    return a.d != b.d ? a.d < b.d : a.offset < b.offset;
  };
  for (; pending_ > 0; ++bucket_) {
    std::vector<OpenNode>& bucket = buckets_[bucket_ % kBuckets];
    if (bucket.empty()) continue;
    // Moves cost >= 1 cell = kBucketsPerCell buckets, so relaxations from this bucket land in
    // later buckets and nothing can improve it any more: it is final.
    if (!sorted_) {
      std::sort(bucket.begin(), bucket.end(), by_distance);
      sorted_ = true;
    }
    while (next_ < bucket.size()) {
      const OpenNode node = bucket[next_++];
      if (node.d > dist_[node.offset]) continue;  // stale: improved later into an earlier bucket
      reached_.push_back(node.offset);
      last_ = node;
      const auto here = static_cast<std::ptrdiff_t>(node.offset);
      for (std::size_t m = 0; m < kGridMoves.size(); ++m) {
        const std::ptrdiff_t next = here + step_[m];
        if (!passable_[static_cast<std::size_t>(next)]) continue;
        if (m >= 4 && (!passable_[static_cast<std::size_t>(here + side_a_[m])] ||
                       !passable_[static_cast<std::size_t>(here + side_b_[m])])) {
          continue;  // moves 4..7 are the diagonals: no corner cutting
        }
        const double nd = node.d + kGridMoves[m].cost;
        double& best = dist_[static_cast<std::size_t>(next)];
        if (nd >= best || nd > max_cells_) continue;
        best = nd;
        parent_[static_cast<std::size_t>(next)] = node.offset;
        buckets_[bucket_of(nd)].push_back({nd, static_cast<std::uint32_t>(next)});
        ++pending_;
      }
      return true;
    }
    pending_ -= bucket.size();
    bucket.clear();
    next_ = 0;
    sorted_ = false;
  }
  return false;
}

void DistanceField::settle_until(std::uint32_t offset) const {
  // Cells settle in (distance, offset) order, and a settled cell's distance is final.
  auto settled = [&] {
    const double d = dist_[offset];
    return d != kUnreached && (d < last_.d || (d == last_.d && offset <= last_.offset));
  };
  while (!settled() && settle_next()) {
  }
}

std::size_t DistanceField::reached_count() const {
  while (settle_next()) {
  }
  return reached_.size();
}

std::vector<CellIndex> DistanceField::reached() const {
  std::vector<CellIndex> cells;
  cells.reserve(reached_count());
  for (const std::uint32_t offset : reached_) cells.push_back(cell_at(offset));
  return cells;
}

std::optional<double> DistanceField::distance(const CellIndex& c) const {
  if (!valid_ || !in_window(c)) return std::nullopt;
  const auto offset = static_cast<std::uint32_t>(local(c));
  settle_until(offset);
  const double d = dist_[offset];
  if (d == kUnreached) return std::nullopt;
  return d * resolution_;
}

std::optional<double> DistanceField::distance_to(const Vec2& p) const {
  if (!valid_ || !is_finite(p)) return std::nullopt;
  return distance({static_cast<int>(std::floor(p.x / resolution_)),
                   static_cast<int>(std::floor(p.y / resolution_))});
}

std::vector<CellIndex> DistanceField::cell_path_to(const CellIndex& c) const {
  std::vector<CellIndex> cells;
  if (!distance(c)) return cells;
  for (std::uint32_t off = static_cast<std::uint32_t>(local(c)); off != kNoParent; off = parent_[off]) {
    cells.push_back(cell_at(off));
  }
  std::reverse(cells.begin(), cells.end());
  return cells;
}

std::optional<std::vector<Vec2>> DistanceField::path_to(const OccupancyGrid& grid,
                                                        const CellIndex& c, bool simplify) const {
  if (grid.revision() != grid_revision_ || !(grid.min_index() == grid_min_) ||
      !(grid.max_index() == grid_max_) || grid.resolution() != resolution_) {
    throw Error(
        "DistanceField::path_to: the grid changed since compute(); recompute the field first");
  }
  const std::vector<CellIndex> cells = cell_path_to(c);
  if (cells.empty()) return std::nullopt;
  const std::vector<Vec2> pts =
      simplify ? simplify_cell_path(grid, cells, unknown_ok_) : cell_centres(grid, cells);
  std::vector<Vec2> path{source_};
  for (std::size_t i = source_snapped_ ? 0 : 1; i < pts.size(); ++i) path.push_back(pts[i]);
  if (path.size() == 1) path.push_back(pts.back());  // target is the source's own cell
  return path;
}

}  // namespace ssr::mapping
