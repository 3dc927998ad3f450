// SPDX-License-Identifier: Apache-2.0
#pragma once
// One point per voxel of a scan, before it is integrated: of the finite points in each cube of
// side `leaf`, the one nearest the cube's centre (ties: the smaller by x, then y, then z), so the
// result does not depend on the points' order. The kept point is a real return at a real height
// (no centroid). Non-finite points pass through, for the grid to count them. Exploration stacks
// downsample scans this way before mapping (the CMU exploration environment's terrain_analysis,
// `scanVoxelSize`); here it is for dense depth images (a 640 x 480 camera gives 307 200 points a
// frame, the planner's map needs one ray per few centimetres of surface).
#include <cstdint>
#include <span>
#include <vector>

#include "ssr/core/geometry.hpp"

namespace ssr::mapping {

class VoxelFilter {
 public:
  /// The kept points, in the order their voxels first appear; valid until the next call.
  /// `leaf` > 0 (metres).
  std::span<const Vec3> filter(std::span<const Vec3> points, double leaf);

 private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t kept = 0;   ///< index into kept_
    std::uint32_t stamp = 0;  ///< the call that filled it; other slots are empty
  };
  Slot& slot_for(std::uint64_t key);
  void grow();

  std::vector<Vec3> kept_;
  std::vector<std::uint64_t> kept_keys_;
  /// Open addressing by voxel key, at most half full. Sized by the voxels kept, not the points
  /// given, so it stays in cache (a table per point cost more than the rays it saved).
  std::vector<Slot> slots_ = std::vector<Slot>(1024);
  std::uint32_t stamp_ = 0;
};

}  // namespace ssr::mapping
