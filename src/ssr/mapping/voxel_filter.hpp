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
#include "ssr/mapping/key_index.hpp"

namespace ssr::mapping {

class VoxelFilter {
 public:
  /// The kept points, in the order their voxels first appear; valid until the next call.
  /// `leaf` > 0 (metres).
  std::span<const Vec3> filter(std::span<const Vec3> points, double leaf);

 private:
  std::vector<Vec3> kept_;
  KeyIndex voxels_;                          ///< voxel ids by voxel key
  std::vector<std::uint32_t> kept_of_voxel_; ///< by voxel id: its point's index in kept_
};

}  // namespace ssr::mapping
