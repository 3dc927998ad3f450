// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/ssr/dynamic_lambdas.hpp"

#include <algorithm>

namespace ssr::planning::ssr_planner {

LocalEvidence local_evidence(const mapping::OccupancyGrid& grid, const SemanticIndex& cloud, const Box2& area,
                             double effective_relevance) {
  LocalEvidence e;
  const CellIndex lo = grid.to_index(area.min), hi = grid.to_index(area.max);
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      if (!area.contains(grid.to_world({x, y}))) continue;
      ++e.cells;
      if (grid.state({x, y}) == mapping::CellState::kUnknown) ++e.unknown_cells;
    }
  }
  for (const auto& p : cloud.points()) {
    if (p.relevance >= effective_relevance && area.contains(p.position)) ++e.semantic_points;
  }
  return e;
}

LambdaWeights dynamic_lambda_weights(double lambda1, double lambda2, double unknown_share, int semantic_points,
                                     double saturation) {
  const double u = std::clamp(unknown_share, 0.0, 1.0);
  const double e = saturation > 0 ? std::min(1.0, std::max(0, semantic_points) / saturation) : 1.0;
  return {lambda1 * (1.0 + u), lambda2 * (1.0 + e)};
}

}  // namespace ssr::planning::ssr_planner
