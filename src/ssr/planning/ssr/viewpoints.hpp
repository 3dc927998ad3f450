// SPDX-License-Identifier: Apache-2.0
#pragma once
// Viewpoint level of the hierarchical evaluation (paper §III-C).
//
//   S_cov(v)          = N_unobserved(v): distinct unobserved cells seen from v by `rays` rays over the
//                       occupancy grid within `sensor_range`. Unobserved = unknown (counted for at most
//                       `unknown_depth` metres into unknown space: a sensor reveals the first unknown
//                       cells beyond the known boundary, not what lies behind them), or known but never
//                       in the camera's view (CameraCoverage; which known cells count is the
//                       CameraCoverageMode). Rays stop after the first occupied cell.
//                       With a camera that does not see all around (fov_deg < 360, the habitat
//                       preset), S_cov(v) counts only the rays within fov_deg / 2 of the best of
//                       kViewHeadings headings (every 30 deg, Habitat's turn): what the camera sees
//                       from v looking that way; S_cov,max uses the same sector.
//   S_sem-density(v)  = number of effective semantic points (relevance >= effective_relevance)
//                       within the infinitely tall cylinder of radius r around v.
//   S_viewpoint(v)    = λ1 · min(1, S_cov / S_cov,max) + λ2 · min(1, S_sem-density / saturation)
//                       (viewpoint_lookahead: λ1 · c + λ2 · c · m̄, c the first term's min(...) and m̄
//                       the mean P(target | rooms) of the regions its counted cells lie in:
//                       semantics on what it would reveal rather than on what lies around it)
//                       where S_cov,max is S_cov from the same rays in an unseen free world (mode
//                       kCells) or in an all-unknown world (kSurfaces, kOff: what a viewpoint at the
//                       edge of the known map could reveal from one spot; a viewpoint looking at an
//                       unknown boundary a few metres away sees a wider band, hence the clamp), so
//                       both terms lie in [0, 1] and λ1, λ2 are their relative weights.
//
// Screening: stage 1 keeps candidates with S_cov >= min_coverage_cells and S_viewpoint >= threshold;
// stage 2 picks greedily by marginal score (cells and semantic points already claimed by earlier
// picks count no more), stopping below min_marginal_score or at max_final viewpoints.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "ssr/core/geometry.hpp"
#include "ssr/core/random.hpp"
#include "ssr/mapping/distance_field.hpp"
#include "ssr/mapping/occupancy_grid.hpp"
#include "ssr/planning/ssr/camera_coverage.hpp"
#include "ssr/planning/ssr/semantic_index.hpp"

namespace ssr::mapping {
class CentredWalks;
}

namespace ssr::planning::ssr_planner {

/// Which known cells the camera still has to look at (they count in S_cov besides unknown cells).
enum class CameraCoverageMode {
  kOff,       ///< none: S_cov counts unknown cells only (the lidar's view of exploration)
  kSurfaces,  ///< occupied cells (walls, furniture: where objects are) the camera has not seen
  kCells,     ///< every known cell the camera has not seen
};

/// Headings a viewpoint with a narrow sensor is scored for (every 30 deg).
inline constexpr int kViewHeadings = 12;

struct ViewpointParams {
  CameraCoverageMode camera_mode = CameraCoverageMode::kCells;
  /// Horizontal field of view of the sensor S_cov stands for (SensorDescription); 360 = all around.
  double fov_deg = 360.0;
  double lambda1 = 1.0;
  double lambda2 = 1.0;
  bool semantic_gain = false;  ///< S = S_cov·(λ1 + λ2·S_sem) instead of λ1·S_cov + λ2·S_sem
  double sensor_range = 4.0;
  int rays = 120;
  double unknown_depth = 1.0;
  double semantic_radius = 1.5;       ///< r
  double effective_relevance = 0.2;
  double semantic_saturation = 8.0;
  int min_coverage_cells = 3;
  double screening_threshold = 0.05;
  double min_marginal_score = 0.05;
  int max_final = 12;
};

struct Viewpoint {
  Vec2 position;
  double heading = 0;            ///< radians: where the sensor looks for S_cov (0 when all around)
  int coverage = 0;              ///< S_cov
  int semantic_count = 0;        ///< S_sem-density
  double coverage_term = 0;      ///< min(1, S_cov / S_cov,max)
  double semantic_term = 0;      ///< min(1, S_sem-density / saturation)
  double score = 0;              ///< S_viewpoint
  double cell_match = -1;        ///< viewpoint_lookahead: m̄ over its counted cells (-1: not used)
  std::vector<std::uint64_t> unknown_cells;  ///< packed keys of the counted cells (distinct), for marginal gains
  std::vector<std::uint32_t> semantic_ids;   ///< indices into the SemanticIndex
};

/// The candidate sets of one cycle, for planning and for the Figure-5 pictures.
struct ViewpointSet {
  std::vector<Viewpoint> sampled;     ///< every candidate (yellow)
  std::vector<std::size_t> weighted;  ///< candidates with S_sem-density > 0 (purple)
  std::vector<std::size_t> screened;  ///< passed stage 1
  std::vector<std::size_t> final;     ///< picked by stage 2, in pick order (blue)
};

// Inline: called for every cell a coverage ray counts.
inline std::uint64_t pack_cell(const CellIndex& c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) | static_cast<std::uint32_t>(c.y);
}
inline CellIndex unpack_cell(std::uint64_t key) {
  return {static_cast<int>(static_cast<std::uint32_t>(key >> 32)), static_cast<int>(static_cast<std::uint32_t>(key))};
}

class ViewpointEvaluator {
 public:
  /// Throws ssr::Error on non-positive ranges, rays < 4 or saturation <= 0.
  ViewpointEvaluator(ViewpointParams params, double resolution);
  const ViewpointParams& params() const { return params_; }
  int max_coverage() const { return max_coverage_; }  ///< S_cov,max

  /// `camera` null: every known cell counts as covered (only unknown cells are unobserved).
  Viewpoint evaluate(const mapping::OccupancyGrid& grid, const CameraCoverage* camera, const SemanticIndex& cloud,
                     const Vec2& v) const;
  /// λ1, λ2 of the following evaluations (dynamic_lambdas: set once per replan).
  void set_lambdas(double lambda1, double lambda2);
  /// S_viewpoint from the two raw counts.
  double score(int coverage, int semantic_count) const;
  /// S_viewpoint with viewpoint_lookahead: λ1·c + λ2·c·m̄, c = coverage_term(coverage).
  double lookahead_score(int coverage, double cell_match) const;
  double coverage_term(int coverage) const;        ///< min(1, S_cov / S_cov,max)
  double semantic_term(int semantic_count) const;  ///< min(1, S_sem-density / saturation)
  /// Stage 1 + stage 2 over `sampled` (fills screened, weighted and final).
  void screen(ViewpointSet& set) const;

 private:
  ViewpointParams params_;
  double resolution_;
  int max_coverage_ = 1;
  int window_half_ = 1;  ///< cells from a viewpoint to the edge of what its rays can reach
  std::vector<Vec2> ray_reach_;  ///< ray k's end relative to the viewpoint (no trig per evaluation)
  std::shared_ptr<const mapping::CentredWalks> walks_;  ///< the rays' walks from a cell centre, once
  std::vector<std::vector<int>> sector_rays_;  ///< per heading of kViewHeadings: the rays in its sector
};

/// viewpoint_lookahead: `v`'s semantic term becomes c·m̄, m̄ the mean of `match` over its counted
/// cells (0 with none), and its score lookahead_score; its semantic points no longer count.
void apply_lookahead(Viewpoint& v, const ViewpointEvaluator& evaluator,
                     const std::function<double(const CellIndex&)>& match);

/// Up to `count` distinct traversable cells whose centres lie inside `area`, uniformly at random.
/// With `reachable` (a field computed from the robot on this grid), only cells it reached: a free
/// patch seen through a door but not yet connected in the map is no place to go yet.
std::vector<Vec2> sample_traversable(const mapping::OccupancyGrid& grid, const Box2& area, int count, Rng& rng,
                                     const mapping::DistanceField* reachable = nullptr);

}  // namespace ssr::planning::ssr_planner
