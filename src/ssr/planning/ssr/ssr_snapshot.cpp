// SsrPolicy::snapshot(): what the paper's Figure 5 shows, as plain data for pictures and replays.
#include "ssr/planning/ssr/ssr_policy.hpp"

namespace ssr::planning::ssr_planner {
namespace {

MapSnapshot map_of(const mapping::OccupancyGrid& grid) {
  MapSnapshot m;
  m.resolution = grid.resolution();
  if (grid.max_index().x < grid.min_index().x) return m;
  m.width = grid.width();
  m.height = grid.height();
  m.origin = grid.to_world(grid.min_index()) - Vec2{m.resolution / 2, m.resolution / 2};
  m.cells.resize(static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height));
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      m.cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(m.width) + static_cast<std::size_t>(x)] =
          static_cast<std::uint8_t>(grid.state({grid.min_index().x + x, grid.min_index().y + y}));
    }
  }
  return m;
}

}  // namespace

PlannerSnapshot SsrPolicy::snapshot() const {
  PlannerSnapshot s;
  auto& sampled = s.points["viewpoints_sampled"];
  for (const auto& v : viewpoints_.sampled) sampled.push_back({v.position, v.score});
  auto& weighted = s.points["viewpoints_weighted"];
  for (const auto i : viewpoints_.weighted) weighted.push_back({viewpoints_.sampled[i].position, viewpoints_.sampled[i].semantic_term});
  auto& final_points = s.points["viewpoints_final"];
  for (const auto i : viewpoints_.final) final_points.push_back({viewpoints_.sampled[i].position, viewpoints_.sampled[i].score});
  auto& semantic = s.points["semantic_points"];
  for (const auto& p : semantic_.index().points()) semantic.push_back({p.position, p.relevance});
  if (const auto target = goals_.confirmed()) s.points["target"].push_back({target->position.xy(), target->best_confidence});
  s.tour = tour_;
  for (const auto& [index, record] : region_planner_.records()) {
    s.regions.push_back({subregions_.bounds(index), mapping::to_string(subregions_.state(index)), record.score});
  }
  // Regions the coverage memory knows but the scorer never saw (e.g. entered before anything was mapped).
  for (const auto& [index, region] : subregions_.regions()) {
    if (!region_planner_.record(index)) s.regions.push_back({subregions_.bounds(index), mapping::to_string(region.state), 0.0});
  }
  s.map = map_of(*grid_);
  s.mode = mode_;
  return s;
}

}  // namespace ssr::planning::ssr_planner
