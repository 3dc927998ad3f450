// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/ssr/tare_subspaces.hpp"

#include <algorithm>
#include <cmath>

#include "ssr/core/error.hpp"
#include "ssr/planning/ssr/path_costs.hpp"

namespace ssr::planning::ssr_planner {

const char* to_string(SubspaceStatus s) {
  switch (s) {
    case SubspaceStatus::kUnseen: return "unseen";
    case SubspaceStatus::kExploring: return "exploring";
    case SubspaceStatus::kCovered: return "covered";
  }
  return "?";
}

SubspaceStatus update_status(Subspace& s, const SubspaceCounts& c, int reopen_count, bool robot_inside) {
  using S = SubspaceStatus;
  if (s.status == S::kExploring && c.above_small == 0 && c.selected == 0 && c.candidates > 0) {
    s.status = S::kCovered;  // nothing left to see from any of its viewpoints
  } else if (s.status == S::kCovered && c.above_big >= reopen_count) {
    s.status = S::kExploring;  // much to see again (a door opened): explore it, covered once left
    s.almost_covered = true;
  } else if (s.status == S::kExploring && c.selected == 0 && c.candidates > 0) {
    s.almost_covered = true;
  } else if (s.status != S::kCovered && c.selected > 0) {
    s.status = S::kExploring;
    s.almost_covered = false;
  } else if (s.status == S::kExploring && c.candidates == 0) {
    // No viewpoint fits in it: covered on its first visit (TARE: no keypose node inside either),
    // later only once the robot stands in it.
    if (s.visits == 1 || robot_inside) s.status = S::kCovered;
  }
  return s.status;
}

TareSubspaces::TareSubspaces(double cell_size, TareThresholds thresholds)
    : geometry_(cell_size > 0 ? cell_size : throw Error("TareSubspaces: cell size must be > 0"), 1),
      thresholds_(thresholds) {}

void TareSubspaces::reset() {
  cells_.clear();
  at_.reset();
}

SubspaceStatus TareSubspaces::status(const mapping::RegionIndex& c) const {
  const auto it = cells_.find(c);
  return it == cells_.end() ? SubspaceStatus::kUnseen : it->second.status;
}

const Subspace* TareSubspaces::find(const mapping::RegionIndex& c) const {
  const auto it = cells_.find(c);
  return it == cells_.end() ? nullptr : &it->second;
}

int TareSubspaces::count(SubspaceStatus s) const {
  return static_cast<int>(std::count_if(cells_.begin(), cells_.end(), [s](const auto& kv) { return kv.second.status == s; }));
}

namespace {

constexpr int kHalf = TareSubspaces::kNeighbourhood / 2;

bool within_half(const mapping::RegionIndex& centre, const mapping::RegionIndex& c) {
  return std::abs(c.x - centre.x) <= kHalf && std::abs(c.y - centre.y) <= kHalf;
}

}  // namespace

bool TareSubspaces::near(const mapping::RegionIndex& c) const { return at_ && within_half(*at_, c); }

void TareSubspaces::update(const ViewpointSet& local, const Vec2& robot) {
  const std::optional<mapping::RegionIndex> before = at_;
  at_ = cell_of(robot);
  std::unordered_map<mapping::RegionIndex, SubspaceCounts, mapping::RegionIndexHash> counts;
  for (int y = at_->y - kHalf; y <= at_->y + kHalf; ++y) {
    for (int x = at_->x - kHalf; x <= at_->x + kHalf; ++x) {
      const mapping::RegionIndex c{x, y};
      counts[c];
      if (!before || !within_half(*before, c)) ++cells_[c].visits;
    }
  }

  std::vector<std::uint8_t> picked(local.sampled.size(), 0);
  for (const auto i : local.final) picked[i] = 1;
  std::unordered_map<mapping::RegionIndex, std::pair<double, Vec2>, mapping::RegionIndexHash> nearest;  // to centre
  for (std::size_t i = 0; i < local.sampled.size(); ++i) {
    const Viewpoint& v = local.sampled[i];
    const auto c = cell_of(v.position);
    const auto it = counts.find(c);
    if (it == counts.end()) continue;
    SubspaceCounts& n = it->second;
    ++n.candidates;
    if (v.coverage >= thresholds_.small_coverage) ++n.above_small;
    if (v.coverage >= thresholds_.big_coverage) ++n.above_big;
    if (picked[i]) ++n.selected;
    const double d = distance(v.position, center(c));
    if (!nearest.count(c) || d < nearest[c].first) nearest[c] = {d, v.position};
  }
  // The connection point: the candidate nearest the centre, renewed while the cell is near (TARE
  // keeps its lattice point while that is collision-free; random candidates differ every cycle, and
  // each was reachable when drawn).
  for (const auto& [c, best] : nearest) cells_[c].connection = best.second;

  for (const auto& [c, n] : counts) {
    const int reopen = std::max(1, static_cast<int>(std::ceil(thresholds_.reopen_share * n.candidates)));
    update_status(cells_[c], n, reopen, distance(robot, center(c)) < cell_size());
  }
  for (auto& [c, s] : cells_) {
    if (s.almost_covered && !near(c)) {
      s.status = SubspaceStatus::kCovered;
      s.almost_covered = false;
    }
  }
}

std::optional<GlobalTour> TareSubspaces::global_tour(const mapping::OccupancyGrid& grid, const Vec2& robot,
                                                     const mapping::DistanceField& from_robot, double max_distance,
                                                     mapping::DistanceField& scratch, const TspSolver& tsp,
                                                     const TspBudget& budget) const {
  std::vector<std::pair<mapping::RegionIndex, Vec2>> open;
  for (const auto& [c, s] : cells_) {
    if (s.status != SubspaceStatus::kExploring || !s.connection || near(c)) continue;
    if (!from_robot.distance_to(*s.connection)) continue;  // TARE: not reachable on its keypose graph
    open.emplace_back(c, *s.connection);
  }
  if (open.empty()) return std::nullopt;
  std::sort(open.begin(), open.end(), [](const auto& a, const auto& b) {  // the hash map's order is not stable
    return a.first.x != b.first.x ? a.first.x < b.first.x : a.first.y < b.first.y;
  });
  // Node 0 and the last node are the robot: a closed tour is an open one that must end there.
  std::vector<Vec2> nodes{robot};
  for (const auto& [c, p] : open) nodes.push_back(p);
  nodes.push_back(nodes.front());
  const auto matrix = path_cost_matrix(grid, nodes, from_robot, max_distance, scratch);
  const auto solved = tsp.solve(matrix, budget, nodes.size() - 1);
  GlobalTour tour;
  tour.length = solved.length;
  for (const auto k : solved.order) {
    if (k == 0 || k == nodes.size() - 1) continue;
    tour.cells.push_back(open[k - 1].first);
    tour.points.push_back(open[k - 1].second);
  }
  return tour;
}

}  // namespace ssr::planning::ssr_planner
