// SPDX-License-Identifier: Apache-2.0
#pragma once
// The paper's dynamic λ1/λ2 (dynamic_lambdas, docs/planner.md §2.4): what the local horizon holds,
// and the viewpoint weights it gives.
#include "ssr/core/geometry.hpp"
#include "ssr/mapping/occupancy_grid.hpp"
#include "ssr/planning/ssr/semantic_index.hpp"

namespace ssr::planning::ssr_planner {

/// What the local horizon holds, for the dynamic λ1/λ2 (dynamic_lambdas, docs/planner.md §2.4).
struct LocalEvidence {
  int cells = 0;            ///< grid cells whose centres lie in the area
  int unknown_cells = 0;    ///< of those, unknown
  int semantic_points = 0;  ///< effective points of the cloud (relevance >= effective_relevance) in the area
  double unknown_share() const { return cells > 0 ? static_cast<double>(unknown_cells) / cells : 0.0; }
};

LocalEvidence local_evidence(const mapping::OccupancyGrid& grid, const SemanticIndex& cloud, const Box2& area,
                             double effective_relevance);

struct LambdaWeights {
  double lambda1 = 0;
  double lambda2 = 0;
};

/// The paper's "dynamic coefficients, adjusted based on spatial structures and semantic distributions":
/// λ1' = λ1·(1 + u) with u the unknown share of the local horizon, λ2' = λ2·(1 + min(1, n / n_sat)) with n
/// the effective semantic points (or instances) in it. Both factors lie in [1, 2], so no viewpoint that
/// passes the absolute screening thresholds with the configured weights fails them with the dynamic ones.
LambdaWeights dynamic_lambda_weights(double lambda1, double lambda2, double unknown_share, int semantic_points,
                                     double saturation);

}  // namespace ssr::planning::ssr_planner
