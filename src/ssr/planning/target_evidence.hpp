// SPDX-License-Identifier: Apache-2.0
#pragma once
// Target-centric evidence fusion, part of the stop decision (stop_decision.hpp, docs/planner.md
// §Stop decision). Detections labelled as the target are associated in the plane into candidate
// instances; each candidate carries a belief (log-odds) that it is the target:
//
//   L = prior + confusion + context + Σ_bins clamp(E_bin, -bin_cap, bin_cap)
//
//   E_bin     the signed evidence of the frames that saw the candidate from this viewing direction
//             (direction_bins sectors of the bearing candidate -> robot). A frame adds
//               +hit_log_odds · w        a detection labelled as the target,
//               -other_log_odds · w      a detection of another category on it (look-alikes of
//                                        the target: -look_alike_log_odds · w instead),
//               -miss_log_odds · f(d) · t no target detection although the candidate was in the
//                                        camera's field of view and range, unoccluded on the map;
//                                        t = min(1, truncation_share / s), s the share of the frame
//                                        the candidate should fill from here (its largest detection,
//                                        scaled by distance²; detections reporting more pixels
//                                        than frame_pixels do not count): a view filled by a
//                                        large object truncates it, and detectors miss those.
//             w = confidence · f(d) · g(pixels); f falls from 1 within near_distance to far_weight
//             at the camera's range; g rises from small_weight at small_pixels to 1 at
//             large_pixels. Clamping per direction makes repeated views from one side (whose
//             errors persist) count once: a second direction is worth more than more frames.
//   confusion -confusion_weight · ln(1 + min(1, Σ rates of the target's look-alikes)) from the
//             knowledge base: a category with common look-alikes starts lower. In [-w ln 2, 0].
//   context   context_weight · (r - context_neutral), r the strongest relevance to the target
//             (the planner's three-level relevance) of another object within context_radius
//             (and beyond other_label_radius: what lies on the candidate is a vote about it);
//             0 until one is seen. In [-w·neutral, w·(1 - neutral)].
//
// The numbers are the planner's own configuration (stop_decision.hpp lists where each comes
// from), never the simulator's detector model.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "ssr/core/config.hpp"
#include "ssr/core/types.hpp"
#include "ssr/mapping/occupancy_grid.hpp"
#include "ssr/planning/goal_rule.hpp"

namespace ssr::reasoning {
class Reasoner;
}

namespace ssr::planning {

struct EvidenceOptions {
  double prior_log_odds = 0.0;       ///< a first target sighting: even odds
  double hit_log_odds = 1.4;         ///< a close, large, confident target detection
  double other_log_odds = 1.1;       ///< a detection of another category on the candidate
  double look_alike_log_odds = 1.8;  ///< ... of a known look-alike of the target
  double miss_log_odds = 1.2;        ///< in view, unoccluded, close, and not detected
  double other_label_radius = 0.4;   ///< another label this close to a candidate is about it [m]
  double near_distance = 2.0;        ///< detections from within this carry full weight [m]
  double far_weight = 0.3;           ///< weight at the camera's range
  double small_pixels = 1024;        ///< COCO "small": 32 x 32 px (a 640 x 480 frame)
  double large_pixels = 9216;        ///< COCO "large": from 96 x 96 px
  double small_weight = 0.4;         ///< weight of a detection of small_pixels or fewer
  double frame_pixels = 307200;      ///< pixels of the frame detections are counted in (640 x 480)
  double truncation_share = 0.3;     ///< a candidate filling more of the frame counts misses less
  int direction_bins = 8;            ///< viewing-direction sectors around a candidate
  double bin_cap = 2.5;              ///< |evidence| one direction can contribute (log-odds)
  double confusion_weight = 1.0;     ///< scales the look-alike prior
  double context_weight = 1.0;       ///< scales the context term
  double context_neutral = 0.3;      ///< relevance that neither supports nor doubts
  double context_radius = 2.0;       ///< other objects this close are a candidate's context [m]
  bool is_valid(std::string* error) const;
};

/// Reads the keys above (flat) without finish(); throws ssr::Error on a bad value.
EvidenceOptions read_evidence_options(ConfigReader& reader);

/// What the camera can see, from the planner's SensorDescription.
struct CameraModel {
  double range = 5.0;    ///< m
  double fov_deg = 79;   ///< horizontal
};

/// One candidate instance of the target and what the frames said about it.
struct TargetCandidate {
  Vec2 position;               ///< confidence-weighted mean of its target detections
  double weight = 0;           ///< sum of those confidences
  std::vector<double> bins;    ///< signed evidence per viewing direction (before clamping)
  std::vector<bool> bearings;  ///< 5-degree sectors of the bearings it was looked at from
  int detections = 0;          ///< frames with a target detection of it
  int other_votes = 0;         ///< frames with another category on it
  int misses = 0;              ///< frames that should have seen it and did not
  double share_at_1m = 0;      ///< largest frame share of a detection times distance² [m²]
  int last_cycle = -1;         ///< last frame with a target detection
  double context = 0;          ///< the bounded context term
  double log_odds = 0;         ///< the belief L
  std::unordered_map<std::string, int> other_labels;  ///< other categories reported on it, frames
  std::string looked_like() const;  ///< the other category reported on it most often ("" = none)
  /// Set by the stop decision: rejected after a look (or given up for want of a path); then
  /// trusted again only when L exceeds rejected_at by the stop decision's reconsider margin.
  bool rejected = false;
  double rejected_at = 0;
  /// Set by the stop decision: rejected, and no path to it when it was the last resort.
  bool unreachable = false;
  double belief() const;       ///< 1 / (1 + e^-L)
  int directions() const;      ///< viewing directions with a target detection
};

/// Candidates of one episode and their beliefs.
class TargetEvidence {
 public:
  TargetEvidence(EvidenceOptions options, GoalRuleOptions rule, CameraModel camera,
                 std::shared_ptr<reasoning::Reasoner> reasoner);
  void reset(const std::string& target);
  /// One frame: its detections at `pose`, and the misses of candidates the camera should have
  /// seen (occlusion judged on `grid`, the planner's own map).
  void observe(const Observation& obs, const mapping::OccupancyGrid& grid, int cycle);

  const std::vector<TargetCandidate>& candidates() const { return candidates_; }
  TargetCandidate& candidate(std::size_t i) { return candidates_.at(i); }
  CategoryMatcher& matcher() { return matcher_; }
  const EvidenceOptions& options() const { return options_; }
  const GoalRuleOptions& rule() const { return rule_; }
  /// The bounded look-alike prior of this episode's target.
  double confusion() const { return confusion_; }
  /// The viewing-direction sector of `viewer` seen from `candidate`.
  int direction_bin(const Vec2& candidate, const Vec2& viewer) const;
  /// Is `viewer` at least one direction sector (360° / direction_bins) away from every bearing the
  /// candidate was looked at from?
  bool new_direction(const TargetCandidate& c, const Vec2& viewer) const;
  /// Is `p` in the camera's field of view and range at `pose`, with nothing occupied on `grid`
  /// between (the last other_label_radius before `p` is the object itself)?
  bool in_view(const Pose2& pose, const Vec2& p, const mapping::OccupancyGrid& grid) const;
  /// Only free cells on `grid` from `from` to within other_label_radius of the object at `p`.
  bool line_of_sight(const Vec2& from, const Vec2& p, const mapping::OccupancyGrid& grid) const;
  /// Weight of a detection: confidence · f(distance) · g(pixels).
  double detection_weight(double confidence, double distance, int pixels) const;
  double distance_weight(double distance) const;
  /// How much a miss of `c` from `distance` counts: min(1, truncation_share / expected share).
  double truncation_weight(const TargetCandidate& c, double distance) const;
  /// The context term for a strongest neighbour relevance `r` (nullopt: no neighbour seen).
  double context_term(std::optional<double> r) const;

 private:
  struct Neighbour {
    std::string label;
    Vec2 position;
  };
  std::optional<std::size_t> associate(const Vec2& p, double radius) const;
  void add(TargetCandidate& c, const Vec2& viewer, double evidence);
  void refresh(TargetCandidate& c);
  std::optional<double> relevance(const std::string& label);
  void remember_neighbour(const std::string& label, const Vec2& p);
  bool is_look_alike(const std::string& label) const;

  EvidenceOptions options_;
  GoalRuleOptions rule_;
  CameraModel camera_;
  std::shared_ptr<reasoning::Reasoner> reasoner_;
  CategoryMatcher matcher_;
  std::string target_;
  double confusion_ = 0;
  std::vector<std::string> look_alikes_;  ///< canonical categories
  std::vector<TargetCandidate> candidates_;
  std::vector<Neighbour> neighbours_;
  std::unordered_map<std::int64_t, bool> neighbour_keys_;
  std::unordered_map<std::string, std::optional<double>> relevance_;
};

}  // namespace ssr::planning
