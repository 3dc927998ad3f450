// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/target_evidence.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "ssr/core/error.hpp"
#include "ssr/mapping/grid_raytrace.hpp"
#include "ssr/reasoning/reasoner.hpp"

namespace ssr::planning {
namespace {

constexpr double kMinViewDistance = 0.3;  // m: closer than this the camera sees under/over it
constexpr double kFovMarginDeg = 5.0;     // an object at the image border is half in view

constexpr int kBearingSectors = 72;       // 5 degrees each: where a candidate was looked at from

bool in_range(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// The bearing candidate -> viewer, in [0, 2 pi].
double bearing(const Vec2& candidate, const Vec2& viewer) {
  return std::atan2(viewer.y - candidate.y, viewer.x - candidate.x) + M_PI;
}

}  // namespace

bool EvidenceOptions::is_valid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!in_range(prior_log_odds, -10, 10)) return fail("prior_log_odds must be in [-10, 10]");
  const std::initializer_list<std::pair<const char*, double>> magnitudes = {
      {"hit_log_odds", hit_log_odds}, {"other_log_odds", other_log_odds},
      {"look_alike_log_odds", look_alike_log_odds}, {"miss_log_odds", miss_log_odds}};
  for (const auto& [name, v] : magnitudes) {
    if (!in_range(v, 0, 10)) return fail(std::string(name) + " must be in [0, 10]");
  }
  if (!in_range(other_label_radius, 0, 5)) return fail("other_label_radius must be in [0, 5] m");
  if (!in_range(near_distance, 0, 50)) return fail("near_distance must be in [0, 50] m");
  if (!in_range(far_weight, 0, 1)) return fail("far_weight must be in [0, 1]");
  if (!(small_pixels > 0 && large_pixels > small_pixels && std::isfinite(large_pixels)))
    return fail("small_pixels must be > 0 and large_pixels > small_pixels");
  if (!in_range(small_weight, 0, 1)) return fail("small_weight must be in [0, 1]");
  if (!in_range(frame_pixels, 1, 1e9)) return fail("frame_pixels must be in [1, 1e9]");
  if (!in_range(truncation_share, 0, 1) || truncation_share == 0) return fail("truncation_share must be in (0, 1]");
  if (direction_bins < 1 || direction_bins > 64) return fail("direction_bins must be in [1, 64]");
  if (!in_range(bin_cap, 0, 20) || bin_cap == 0) return fail("bin_cap must be in (0, 20]");
  if (!in_range(confusion_weight, 0, 10)) return fail("confusion_weight must be in [0, 10]");
  if (!in_range(context_weight, 0, 10)) return fail("context_weight must be in [0, 10]");
  if (!in_range(context_neutral, 0, 1)) return fail("context_neutral must be in [0, 1]");
  if (!in_range(context_radius, 0, 20)) return fail("context_radius must be in [0, 20] m");
  return true;
}

EvidenceOptions read_evidence_options(ConfigReader& reader) {
  EvidenceOptions o;
  reader.get("prior_log_odds", o.prior_log_odds);
  reader.get("hit_log_odds", o.hit_log_odds);
  reader.get("other_log_odds", o.other_log_odds);
  reader.get("look_alike_log_odds", o.look_alike_log_odds);
  reader.get("miss_log_odds", o.miss_log_odds);
  reader.get("other_label_radius", o.other_label_radius);
  reader.get("near_distance", o.near_distance);
  reader.get("far_weight", o.far_weight);
  reader.get("small_pixels", o.small_pixels);
  reader.get("large_pixels", o.large_pixels);
  reader.get("small_weight", o.small_weight);
  reader.get("frame_pixels", o.frame_pixels);
  reader.get("truncation_share", o.truncation_share);
  reader.get("direction_bins", o.direction_bins);
  reader.get("bin_cap", o.bin_cap);
  reader.get("confusion_weight", o.confusion_weight);
  reader.get("context_weight", o.context_weight);
  reader.get("context_neutral", o.context_neutral);
  reader.get("context_radius", o.context_radius);
  std::string error;
  if (!o.is_valid(&error)) throw Error(reader.source() + ": " + error);
  return o;
}

double TargetCandidate::belief() const { return 1.0 / (1.0 + std::exp(-log_odds)); }

int TargetCandidate::directions() const {
  return static_cast<int>(std::count_if(bins.begin(), bins.end(), [](double e) { return e > 0; }));
}

std::string TargetCandidate::looked_like() const {
  std::string best;
  int most = 0;
  for (const auto& [label, n] : other_labels) {
    if (n > most || (n == most && label < best)) {
      most = n;
      best = label;
    }
  }
  return best;
}

TargetEvidence::TargetEvidence(EvidenceOptions options, GoalRuleOptions rule, CameraModel camera,
                               std::shared_ptr<reasoning::Reasoner> reasoner)
    : options_(options), rule_(rule), camera_(camera), reasoner_(std::move(reasoner)), matcher_(reasoner_) {
  std::string error;
  if (!options_.is_valid(&error)) throw Error("stop decision options: " + error);
}

void TargetEvidence::reset(const std::string& target) {
  matcher_.reset(target);
  target_ = matcher_.canonical(target);
  candidates_.clear();
  neighbours_.clear();
  neighbour_keys_.clear();
  relevance_.clear();
  look_alikes_.clear();
  double rates = 0;
  if (reasoner_) {
    for (const auto& l : reasoner_->look_alikes(target_)) {
      look_alikes_.push_back(l.category);
      rates += l.rate;
    }
  }
  confusion_ = -options_.confusion_weight * std::log1p(std::min(1.0, rates));
}

bool TargetEvidence::is_look_alike(const std::string& label) const {
  const std::string c = matcher_.canonical(label);
  return std::find(look_alikes_.begin(), look_alikes_.end(), c) != look_alikes_.end();
}

int TargetEvidence::direction_bin(const Vec2& candidate, const Vec2& viewer) const {
  const double a = bearing(candidate, viewer);
  const int n = options_.direction_bins;
  return std::clamp(static_cast<int>(a / (2 * M_PI) * n), 0, n - 1);
}

double TargetEvidence::distance_weight(double d) const {
  if (d <= options_.near_distance) return 1.0;
  const double far = std::max(camera_.range, options_.near_distance + 1e-6);
  const double t = std::min(1.0, (d - options_.near_distance) / (far - options_.near_distance));
  return 1.0 - t * (1.0 - options_.far_weight);
}

double TargetEvidence::detection_weight(double confidence, double distance, int pixels) const {
  double g = 1.0;
  if (pixels <= options_.small_pixels) {
    g = options_.small_weight;
  } else if (pixels < options_.large_pixels) {
    const double t = std::log(pixels / options_.small_pixels) / std::log(options_.large_pixels / options_.small_pixels);
    g = options_.small_weight + t * (1.0 - options_.small_weight);
  }
  return std::clamp(confidence, 0.0, 1.0) * distance_weight(distance) * g;
}

double TargetEvidence::truncation_weight(const TargetCandidate& c, double d) const {
  const double share = c.share_at_1m / std::max(d * d, 1e-6);
  return share > options_.truncation_share ? options_.truncation_share / share : 1.0;
}

double TargetEvidence::context_term(std::optional<double> r) const {
  if (!r) return 0.0;
  return options_.context_weight * (std::clamp(*r, 0.0, 1.0) - options_.context_neutral);
}

bool TargetEvidence::in_view(const Pose2& pose, const Vec2& p, const mapping::OccupancyGrid& grid) const {
  const Vec2 robot = pose.position();
  const double d = distance(robot, p);
  if (d < kMinViewDistance || d > camera_.range) return false;
  double off = std::atan2(p.y - robot.y, p.x - robot.x) - pose.yaw;
  off = std::atan2(std::sin(off), std::cos(off));
  if (std::abs(off) * 180.0 / M_PI > 0.5 * camera_.fov_deg - kFovMarginDeg) return false;
  return line_of_sight(robot, p, grid);
}

bool TargetEvidence::line_of_sight(const Vec2& from, const Vec2& p, const mapping::OccupancyGrid& grid) const {
  // The ray stops short of the object's own cells; unknown cells on the way hide it too.
  const double d = distance(from, p);
  if (d <= options_.other_label_radius) return true;
  const Vec2 end = from + (p - from) * ((d - options_.other_label_radius) / d);
  const CellIndex own = grid.to_index(from);
  return mapping::trace_segment(from, end, grid.resolution(), [&](const CellIndex& c, double, double) {
    return (c.x == own.x && c.y == own.y) || grid.state(c) == mapping::CellState::kFree;
  });
}

std::optional<std::size_t> TargetEvidence::associate(const Vec2& p, double radius) const {
  std::optional<std::size_t> best;
  double best_distance = radius;
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const double d = distance(candidates_[i].position, p);
    if (d <= best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return best;
}

void TargetEvidence::add(TargetCandidate& c, const Vec2& viewer, double evidence) {
  c.bins[static_cast<std::size_t>(direction_bin(c.position, viewer))] += evidence;
  if (c.bearings.empty()) c.bearings.assign(kBearingSectors, false);
  c.bearings[static_cast<std::size_t>(std::clamp(
      static_cast<int>(bearing(c.position, viewer) / (2 * M_PI) * kBearingSectors), 0, kBearingSectors - 1))] = true;
}

bool TargetEvidence::new_direction(const TargetCandidate& c, const Vec2& viewer) const {
  const double a = bearing(c.position, viewer);
  const double sector = 2 * M_PI / options_.direction_bins;
  for (std::size_t k = 0; k < c.bearings.size(); ++k) {
    if (!c.bearings[k]) continue;
    const double seen = (static_cast<double>(k) + 0.5) * 2 * M_PI / kBearingSectors;
    const double off = std::abs(std::remainder(a - seen, 2 * M_PI));
    if (off < sector) return false;
  }
  return true;
}

std::optional<double> TargetEvidence::relevance(const std::string& label) {
  if (const auto it = relevance_.find(label); it != relevance_.end()) return it->second;
  if (!reasoner_ || target_.empty()) return std::nullopt;
  const auto r = reasoner_->relevance_now(target_, {label});
  if (r.empty()) return std::nullopt;
  if (!r.front().pending) relevance_.emplace(label, r.front().score);  // an LLM answer may follow
  return r.front().score;
}

void TargetEvidence::remember_neighbour(const std::string& label, const Vec2& p) {
  // One entry per label and 0.5 m cell: the context asks what is near, not how often it was seen.
  const auto key = (static_cast<std::int64_t>(std::floor(p.x * 2)) << 32) ^
                   (static_cast<std::int64_t>(std::floor(p.y * 2)) & 0xffffffff) ^
                   static_cast<std::int64_t>(std::hash<std::string>{}(label) << 8);
  if (neighbour_keys_.emplace(key, true).second) neighbours_.push_back({label, p});
}

void TargetEvidence::refresh(TargetCandidate& c) {
  std::optional<double> strongest;
  for (const auto& n : neighbours_) {
    // What lies on the candidate is a vote about it (observe), not its context.
    const double d = distance(n.position, c.position);
    if (d > options_.context_radius || d <= options_.other_label_radius) continue;
    if (const auto r = relevance(n.label)) strongest = std::max(strongest.value_or(0.0), *r);
  }
  c.context = context_term(strongest);
  double sum = 0;
  for (const double e : c.bins) sum += std::clamp(e, -options_.bin_cap, options_.bin_cap);
  c.log_odds = options_.prior_log_odds + confusion_ + c.context + sum;
}

void TargetEvidence::observe(const Observation& obs, const mapping::OccupancyGrid& grid, int cycle) {
  const Vec2 robot = obs.pose.position();
  // The strongest weight per candidate and frame: one frame is one vote, however many boxes.
  std::vector<double> hit(candidates_.size(), 0.0);
  std::vector<double> share(candidates_.size(), 0.0);
  std::vector<std::pair<double, std::string>> other(candidates_.size(), {0.0, ""});
  for (const auto& d : obs.detections) {
    if (!(d.confidence >= rule_.confidence_threshold) || !is_finite(d.position)) continue;
    const Vec2 p = d.position.xy();
    const double w = detection_weight(d.confidence, distance(robot, p), d.pixel_count);
    if (matcher_.matches(d.category)) {
      auto i = associate(p, rule_.merge_radius);
      if (!i) {
        TargetCandidate c;
        c.bins.assign(static_cast<std::size_t>(options_.direction_bins), 0.0);
        candidates_.push_back(std::move(c));
        hit.push_back(0.0);
        share.push_back(0.0);
        other.push_back({0.0, ""});
        i = candidates_.size() - 1;
      }
      auto& c = candidates_[*i];
      c.position = (c.position * c.weight + p * d.confidence) / (c.weight + d.confidence);
      c.weight += d.confidence;
      hit[*i] = std::max(hit[*i], w);
      // More pixels than the frame holds: a count in other units, or none (a ROS 2 detection
      // carries no support), which says nothing about the object's size.
      if (d.pixel_count <= options_.frame_pixels) {
        const double r = distance(robot, p);
        share[*i] = std::max(share[*i], d.pixel_count / options_.frame_pixels * r * r);
      }
      continue;
    }
    if (reasoner_ && reasoner_->is_meaningless(d.category)) continue;
    remember_neighbour(d.category, p);
    if (const auto i = associate(p, options_.other_label_radius)) {
      const double lo = (is_look_alike(d.category) ? options_.look_alike_log_odds : options_.other_log_odds) * w;
      if (lo > other[*i].first) other[*i] = {lo, d.category};
    }
  }
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    auto& c = candidates_[i];
    if (hit[i] > 0) {
      add(c, robot, options_.hit_log_odds * hit[i]);
      c.share_at_1m = std::max(c.share_at_1m, share[i]);
      ++c.detections;
      c.last_cycle = cycle;
    } else if (in_view(obs.pose, c.position, grid)) {
      const double d = distance(robot, c.position);
      add(c, robot, -options_.miss_log_odds * distance_weight(d) * truncation_weight(c, d));
      ++c.misses;
    }
    if (other[i].first > 0) {
      add(c, robot, -other[i].first);
      ++c.other_votes;
      ++c.other_labels[matcher_.canonical(other[i].second)];
    }
    refresh(c);
  }
}

}  // namespace ssr::planning
