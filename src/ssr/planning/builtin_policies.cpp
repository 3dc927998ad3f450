// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/builtin_policies.hpp"

#include "ssr/planning/baselines/dwfe.hpp"
#include "ssr/planning/baselines/frontier.hpp"
#include "ssr/planning/baselines/random_walk.hpp"
#include "ssr/planning/baselines/semantic_frontier.hpp"
#include "ssr/planning/baselines/value_map.hpp"
#include "ssr/planning/baselines/voronoi.hpp"
#include "ssr/planning/ssr/ssr_policy.hpp"

namespace ssr::planning {

std::vector<PolicyInfo> builtin_policies() {
  std::vector<PolicyInfo> out;
  out.push_back({"frontier", "Yamauchi nearest-frontier exploration (baseline)", make_frontier_policy});
  out.push_back({"dwfe", "DWFE (arXiv 2507.20021) as its authors' code: mean of frontier, trajectory and target affordance, full turn before each plan (baseline)",
                 make_dwfe_policy});
  out.push_back({"utility_frontier", "utility frontier explorer: frontier size x exp(-path distance / scale), geometry only (baseline)",
                 make_utility_frontier_policy});
  out.push_back({"random", "random reachable waypoints in known free space (floor baseline)", make_random_walk_policy});
  out.push_back({"ssr", "SSR-ZSON: semantic viewpoints + sub-regions + coverage memory, best measured configuration",
                 ssr_planner::make_ssr_policy});
  out.push_back({"ssr_paper", "SSR-ZSON as the paper writes it (§III, every switch as written; docs/planner.md §13)",
                 ssr_planner::make_ssr_paper_policy});
  out.push_back({"ssr_geometric", "the ssr pipeline with semantics off: what the paper's semantics add (ablation)",
                 ssr_planner::make_ssr_geometric_policy});
  out.push_back({"tare", "TARE (Cao et al., RSS 2021): local viewpoint tour + global TSP over exploring subspaces, geometry only (baseline)",
                 ssr_planner::make_tare_policy});
  out.push_back({"semantic_frontier", "commonsense-guided frontiers, L3MVN/ESC-style: relevance near a frontier vs. distance (baseline)",
                 make_semantic_frontier_policy});
  out.push_back({"value_map", "VLFM-style value map: per-frame relevance fused with view-cone confidence; best-valued frontier (baseline)",
                 make_value_map_policy});
  out.push_back({"voronoi", "VoroNav-style: travel the Voronoi skeleton to nodes near unexplored space, relevance tie-break (baseline)",
                 make_voronoi_policy});
  return out;
}

}  // namespace ssr::planning
