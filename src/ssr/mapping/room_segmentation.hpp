// SPDX-License-Identifier: Apache-2.0
#pragma once
// Rooms of the mapped free space, split at doorways (morphological segmentation): a known free cell
// farther than door_half_width from every occupied cell is part of a room's core; cores are the
// connected components of such cells (4-connected), smaller ones than min_core_area are dropped
// (gaps between furniture), and every other known free cell joins the core it reaches first through
// known free cells (a breadth-first wavefront, 4-connected). A doorway, narrower than twice
// door_half_width, has no core cell, so the wavefronts of the two rooms meet in it. Two rooms are
// adjacent where their cells touch.
//
// Unknown cells are not walls (a room whose far wall is unseen keeps its core up to the frontier),
// and a passage only connects through cells seen free. Recomputed from scratch by compute(), in
// O(cells): the core test is exact (Euclidean between cell centres), from each column's vertical
// distance to its nearest occupied cell, which blocks an interval of the row's cells.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "ssr/core/geometry.hpp"
#include "ssr/mapping/occupancy_grid.hpp"

namespace ssr::mapping {

struct RoomSegmentationOptions {
  double door_half_width = 0.5;  ///< passages narrower than twice this separate rooms [m]
  /// A core smaller than this is no room [m²]. Small: the cores of small rooms (a bathroom, a
  /// closet) are small once furniture narrows them, and a room without a core merges into its
  /// neighbour (at 1 m² the share of floor in a segment of its own room fell from 87 % to 69 % on
  /// generated houses, docs/planner.md §12.6).
  double min_core_area = 0.05;
  bool is_valid(std::string* error) const;
};

class RoomSegmentation {
 public:
  static constexpr int kNone = -1;

  /// Throws ssr::Error for invalid options.
  void compute(const OccupancyGrid& grid, const RoomSegmentationOptions& options = {});

  int room_count() const { return rooms_; }
  /// The room of a cell; kNone for a cell not known free, outside the grid, or reaching no core.
  int room_of(const CellIndex& c) const;
  /// The room of the nearest cell (Chebyshev rings, nearest first, then by Euclidean distance
  /// within a ring) that has one, within `radius` cells: where an object lies on an occupied cell.
  int room_near(const CellIndex& c, int radius) const;
  /// Floor area of room k [m²]: its cells times the cell area.
  double area(int k) const { return static_cast<double>(cells_[static_cast<std::size_t>(k)]) * cell_area_; }
  /// Whether room k touches unknown space (a 4-neighbour of one of its cells is unknown or outside
  /// the grid): its area so far is only a lower bound of the room's.
  bool open(int k) const { return open_[static_cast<std::size_t>(k)] != 0; }
  /// Pairs (a, b), a < b, of rooms whose cells touch (4-neighbours), sorted.
  const std::vector<std::pair<int, int>>& adjacent() const { return adjacent_; }

 private:
  /// Buffers are padded by one blocked cell on every side: neighbour steps need no bounds checks.
  std::size_t padded_width() const { return static_cast<std::size_t>(width_) + 2; }
  std::size_t offset(const CellIndex& c) const {
    return static_cast<std::size_t>(c.y - min_.y + 1) * padded_width() + static_cast<std::size_t>(c.x - min_.x + 1);
  }
  bool inside(const CellIndex& c) const {
    return c.x >= min_.x && c.y >= min_.y && c.x < min_.x + width_ && c.y < min_.y + height_;
  }

  CellIndex min_{};
  int width_ = 0, height_ = 0;
  int rooms_ = 0;
  std::vector<std::uint8_t> free_;        ///< known free
  std::vector<std::uint16_t> vertical_;  ///< cells to the nearest occupied cell in the column, capped
  std::vector<int> room_;
  std::vector<std::uint32_t> queue_;
  std::vector<std::pair<int, int>> adjacent_;
  std::vector<std::size_t> cells_;   ///< by room
  std::vector<std::uint8_t> open_;   ///< by room
  double cell_area_ = 0;
};

}  // namespace ssr::mapping
