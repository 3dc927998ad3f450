// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/gap_squeeze.hpp"

namespace ssr::planning {

std::optional<GapSqueeze::Plan> GapSqueeze::next(const Vec2& robot, const mapping::OccupancyGrid& grid) {
  if (current_ && distance(*current_, robot) <= kReached) reached_.push_back(*current_);
  current_.reset();
  mapping::DistanceFieldOptions options;
  options.max_distance = kSearchDistance;
  options.squeeze_clearance = grid.options().robot_radius;
  if (!field_.compute(grid, robot, options)) return std::nullopt;
  auto done = [&](const Vec2& p) {
    for (const auto& r : reached_) {
      if (distance(p, r) <= kReached) return true;
    }
    return false;
  };
  const auto cell = field_.nearest_reached([&](const CellIndex& c) {
    const Vec2 p = grid.to_world(c);
    return grid.is_frontier(c) && distance(p, robot) > kReached && !done(p);
  });
  if (!cell) return std::nullopt;
  auto path = field_.path_to(grid, *cell);
  if (!path) return std::nullopt;
  current_ = grid.to_world(*cell);
  return Plan{std::move(*path), *current_};
}

}  // namespace ssr::planning
