// SPDX-License-Identifier: Apache-2.0
#pragma once
// Path distances from one source to every cell reachable within a bound (Dijkstra on the inflated
// occupancy grid, the same 8-connected moves without corner cutting as the A* planner, so
// distance(c) equals PathResult::grid_length for a goal in cell c). One computation answers many
// queries: distances from the robot to all viewpoints for a TSP matrix, the nearest reachable
// frontier, paths to any reached cell.
//
// Search buffers cover a window of +-max_distance around the source (clipped to the grid) and are
// reused between computations. The search is lazy: compute() prepares it, and each query settles
// cells, in the order a full search settles them, only until it can answer (a path to a nearby
// goal settles few; reached() and a cell never reached settle all). The answers are those of a
// full search; the const queries change the search state, so one field is not for concurrent
// queries. The queue is a ring of buckets 1/128 cell-length wide: every move costs at least one
// cell, so when a bucket comes up no cell in it can still improve (exact Dijkstra without a heap);
// each small bucket is sorted so cells come out in distance order. Errors (STYLE §5): an
// unreachable cell is std::nullopt; invalid options, non-finite input or querying a path on a grid
// that changed since compute() throw.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ssr/core/geometry.hpp"
#include "ssr/mapping/occupancy_grid.hpp"

namespace ssr::mapping {

struct DistanceFieldOptions {
  double max_distance = 30.0;           ///< metres of path length; farther cells are not reached
  bool unknown_is_traversable = false;  ///< as in PathOptions
  double snap_radius =
      0.5;  ///< as in PathOptions: a blocked source moves to the nearest enterable cell
  /// > 0: also pass known free cells that the inflation blocks but that have no occupied cell
  /// centre within this distance (the robot's bare radius, without the inflation margin). A last
  /// resort through a gap the margin closes; 0 = the grid's inflation only.
  double squeeze_clearance = 0.0;
  bool is_valid(std::string* error) const;
};

class DistanceField {
 public:
  /// Computes distances from `source`. Returns false (and an empty field) when no enterable cell
  /// is within snap_radius of the source.
  bool compute(const OccupancyGrid& grid, const Vec2& source,
               const DistanceFieldOptions& options = {});

  bool valid() const { return valid_; }
  CellIndex source_cell() const { return source_cell_; }
  bool source_snapped() const { return source_snapped_; }
  /// Metres from the source cell centre to the centre of `c` along the shortest 8-connected path;
  /// nullopt if `c` was not reached (blocked, disconnected or beyond max_distance).
  std::optional<double> distance(const CellIndex& c) const;
  /// Distance to the cell containing `p`.
  std::optional<double> distance_to(const Vec2& p) const;
  /// Every reached cell, in order of increasing distance (the source cell first).
  std::vector<CellIndex> reached() const;
  std::size_t reached_count() const;
  /// The nearest reached cell satisfying `pred(CellIndex)`, e.g. a cell next to a frontier.
  template <typename Pred>
  std::optional<CellIndex> nearest_reached(Pred&& pred) const {
    for (std::size_t i = 0; i < reached_.size() || settle_next(); ++i) {
      const CellIndex c = cell_at(reached_[i]);
      if (pred(c)) return c;
    }
    return std::nullopt;
  }
  /// Cells of a shortest path from the source cell to `c` (both included); empty if not reached.
  std::vector<CellIndex> cell_path_to(const CellIndex& c) const;
  /// Waypoints from the source position to the centre of `c`, string-pulled like plan_path() when
  /// `simplify`; nullopt if not reached. `grid` must be the grid given to compute(), unchanged.
  std::optional<std::vector<Vec2>> path_to(const OccupancyGrid& grid, const CellIndex& c,
                                           bool simplify = true) const;

 private:
  struct OpenNode {
    double d;
    std::uint32_t offset;
  };
  /// Settles the next cell of the search (appends it to reached_); false once none is left.
  bool settle_next() const;
  /// Settles cells until the one at window offset `offset` is settled or none is left.
  void settle_until(std::uint32_t offset) const;
  bool in_window(const CellIndex& c) const;
  CellIndex cell_at(std::uint32_t offset) const {
    const auto w = static_cast<std::uint32_t>(win_w_);
    return {win_min_.x + static_cast<int>(offset % w), win_min_.y + static_cast<int>(offset / w)};
  }
  std::size_t local(const CellIndex& c) const;

  bool valid_ = false;
  bool unknown_ok_ = false;
  Vec2 source_;
  CellIndex source_cell_;
  bool source_snapped_ = false;
  double resolution_ = 0.0;
  std::uint64_t grid_revision_ = 0;
  CellIndex grid_min_;
  CellIndex grid_max_;
  // The window with a one-cell border that is never passable, so the search needs no bounds checks.
  CellIndex win_min_;  ///< cell at local (0, 0), i.e. the border's corner
  int win_w_ = 0;
  int win_h_ = 0;
  std::vector<std::uint8_t> passable_;
  // Local offsets of the 8 moves and of the two cells a diagonal passes between.
  std::ptrdiff_t step_[8] = {};
  std::ptrdiff_t side_a_[8] = {};
  std::ptrdiff_t side_b_[8] = {};
  double max_cells_ = 0.0;  ///< the distance bound in cells
  // The search state, advanced by the queries.
  mutable std::vector<double> dist_;
  mutable std::vector<std::uint32_t> parent_;
  /// Buckets per cell of distance (a power of two, so the scaling is exact) and ring size, which
  /// must exceed (1 + sqrt 2) cells of buckets: a relaxation never lands farther ahead.
  static constexpr double kBucketsPerCell = 128.0;
  static constexpr std::size_t kBuckets = 512;
  mutable std::vector<OpenNode> buckets_[kBuckets];
  mutable std::size_t bucket_ = 0;    ///< the bucket being settled (counts on past the ring size)
  mutable std::size_t next_ = 0;      ///< its entries settled or skipped so far
  mutable bool sorted_ = false;       ///< it has been sorted
  mutable std::size_t pending_ = 0;   ///< entries in all buckets, including stale ones
  mutable OpenNode last_{-1.0, 0};    ///< the last cell settled: a cell is settled iff it comes no later
  /// Window offsets of the settled cells, nearest first: turned into cells only when asked (most
  /// searches look at the first few).
  mutable std::vector<std::uint32_t> reached_;
};

}  // namespace ssr::mapping
