// SPDX-License-Identifier: Apache-2.0
#pragma once
// The planner's read-only view of the semantic cloud P = {(x, y, z, I)} (paper §III-B): planar
// positions and relevance I in (0, 1], meaningless labels already removed. Bucketed for radius
// queries, and kept sorted by descending strength for the phase-one search. Rebuilt each cycle.
#include <string>
#include <unordered_map>
#include <vector>

#include "ssr/core/geometry.hpp"

namespace ssr::planning::ssr_planner {

struct SemanticPoint {
  Vec2 position;
  double relevance = 0;  ///< I(p) = max(α·S_s, I_target)
  std::string label;     ///< its category: room evidence (room_beliefs.hpp), pictures, reasons
  double confidence = 1; ///< S_s of the detection behind it
};

class SemanticIndex {
 public:
  explicit SemanticIndex(std::vector<SemanticPoint> points = {}, double bucket_size = 1.0);

  /// The object instances of `cloud` (density_over_instances, docs/planner.md §2.5): its points in
  /// descending strength; a point within `radius` of a seed of its own label belongs to that instance,
  /// any other point seeds a new one. An instance is its seed (its strongest point): position, strength
  /// and label. No chaining: a point farther than `radius` from every seed of its label is a new object.
  static SemanticIndex instances_of(const SemanticIndex& cloud, double radius);

  const std::vector<SemanticPoint>& points() const { return points_; }  ///< descending relevance
  bool empty() const { return points_.empty(); }

  /// Calls f(index, point, squared distance) for every point within `radius` of `center`.
  template <typename F>
  void for_each_within(const Vec2& center, double radius, F&& f) const {
    const double r2 = radius * radius;
    const int x0 = bucket(center.x - radius), x1 = bucket(center.x + radius);
    const int y0 = bucket(center.y - radius), y1 = bucket(center.y + radius);
    for (int by = y0; by <= y1; ++by) {
      for (int bx = x0; bx <= x1; ++bx) {
        const auto it = buckets_.find(key(bx, by));
        if (it == buckets_.end()) continue;
        for (const std::size_t i : it->second) {
          const double d2 = (points_[i].position - center).squared_norm();
          if (d2 <= r2) f(i, points_[i], d2);
        }
      }
    }
  }

 private:
  int bucket(double v) const;
  static long long key(int bx, int by) { return (static_cast<long long>(bx) << 32) ^ static_cast<unsigned>(by); }

  std::vector<SemanticPoint> points_;
  double bucket_size_;
  std::unordered_map<long long, std::vector<std::size_t>> buckets_;
};

}  // namespace ssr::planning::ssr_planner
