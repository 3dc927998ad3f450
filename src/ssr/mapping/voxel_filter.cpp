// SPDX-License-Identifier: Apache-2.0
#include "ssr/mapping/voxel_filter.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>
#include <tuple>

namespace ssr::mapping {

namespace {

constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
constexpr double kAxisRange = 1 << 20;  // 21 bits per axis: +-52 km at 5 cm

// The voxel index of v along one axis, or nullopt beyond what 21 bits hold.
std::optional<double> voxel_index(double v, double inverse_leaf) {
  const double i = std::floor(v * inverse_leaf);
  if (!(i >= -kAxisRange && i < kAxisRange)) return std::nullopt;
  return i;
}

// The voxel of p packed into 63 bits, and its centre; kEmpty when p lies beyond what 21 bits per
// axis hold (such a point passes: the grid decides what it means).
std::uint64_t voxel_key(const Vec3& p, double leaf, double inverse_leaf, Vec3& centre) {
  const auto ix = voxel_index(p.x, inverse_leaf), iy = voxel_index(p.y, inverse_leaf),
             iz = voxel_index(p.z, inverse_leaf);
  if (!ix || !iy || !iz) return kEmpty;
  centre = Vec3{*ix + 0.5, *iy + 0.5, *iz + 0.5} * leaf;
  auto bits = [](double i) { return static_cast<std::uint64_t>(i + kAxisRange); };
  return bits(*ix) << 42 | bits(*iy) << 21 | bits(*iz);
}

bool nearer_centre(const Vec3& a, const Vec3& b, const Vec3& centre) {
  const double da = (a - centre).dot(a - centre), db = (b - centre).dot(b - centre);
  if (da != db) return da < db;
  return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
}

}  // namespace

std::span<const Vec3> VoxelFilter::filter(std::span<const Vec3> points, double leaf) {
  kept_.clear();
  voxels_.clear();
  kept_of_voxel_.clear();
  const double inverse_leaf = 1.0 / leaf;
  Vec3 centre;
  std::uint64_t last_key = kEmpty;  // scans come in sweep order: neighbours often share a voxel
  std::uint32_t last_kept = 0;
  for (const Vec3& p : points) {
    const std::uint64_t key = is_finite(p) ? voxel_key(p, leaf, inverse_leaf, centre) : kEmpty;
    if (key == kEmpty) {
      kept_.push_back(p);  // passed through, never looked up
      continue;
    }
    if (key != last_key) {
      const std::uint32_t voxel = voxels_.insert(key);
      last_key = key;
      if (voxel == kept_of_voxel_.size()) {  // a new voxel
        last_kept = static_cast<std::uint32_t>(kept_.size());
        kept_of_voxel_.push_back(last_kept);
        kept_.push_back(p);
        continue;
      }
      last_kept = kept_of_voxel_[voxel];
    }
    if (Vec3& held = kept_[last_kept]; nearer_centre(p, held, centre)) held = p;
  }
  return kept_;
}

}  // namespace ssr::mapping
