// SPDX-License-Identifier: Apache-2.0
#pragma once
// Embree 3 ray casting against a triangle mesh built from a sim::Scene: walls extruded to
// wall_height as boxes of their thickness, one floor quad (z = 0) and one ceiling quad
// (z = wall_height) covering the scene bounds, and every object as a box rotated by its yaw.
// A scanned scene (scene.mesh set) is cast against its own triangles instead.
// Every triangle maps to an instance: an index into scene.objects (>= 0) or one of the
// negative constants below. Misses and out-of-range hits are expected outcomes (std::nullopt /
// kNoHit); a scene without geometry or a non-unit direction is bad input (ssr::Error).
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "ssr/core/geometry.hpp"
#include "ssr/sim/scene.hpp"

namespace ssr::sim {

inline constexpr int kNoHit = -1;
inline constexpr int kWallInstance = -2;
inline constexpr int kFloorInstance = -3;
inline constexpr int kCeilingInstance = -4;

struct RayHit {
  double distance = 0.0;  ///< along the unit direction, metres
  Vec3 point;             ///< world frame
  int instance =
      kNoHit;  ///< object index (>= 0) or kWallInstance / kFloorInstance / kCeilingInstance
};

/// One ray of a batch.
struct Ray {
  Vec3 origin;
  Vec3 unit_dir;
  double max_range = 0.0;
};

/// The floor rectangle a wall occupies: segment a-b widened by its thickness, no end caps
/// (counter-clockwise corners). The caster extrudes it to wall_height; NavGrid keeps clear of it.
std::array<Vec2, 4> wall_footprint(const Wall& wall);

/// For a grid of rows x cols rays stored row-major: the slot each ray takes in the order to cast
/// them, which is square tiles of tile x tile rays (tiles row-major, rays row-major inside a tile,
/// partial tiles at the right and bottom edges). Rays of a tile stay closer together than a run
/// along one row, so Embree's coherent stream traverses the BVH with fuller packets (about +25 %
/// rays/s on the lidar, docs/real-scans.md §Speed). Every slot in [0, rows * cols) is used once.
std::vector<std::uint32_t> tiled_cast_slots(std::size_t rows, std::size_t cols, std::size_t tile = 4);

class RayCaster {
 public:
  /// Builds the mesh and the BVH (one Embree device per caster). Throws ssr::Error on an empty
  /// scene or if Embree fails. A moved-from caster may only be destroyed or assigned to.
  explicit RayCaster(const Scene& scene);
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /// Nearest hit with 0 <= distance <= max_range, or nullopt. Thread-safe (const).
  std::optional<RayHit> cast(const Vec3& origin, const Vec3& unit_dir, double max_range) const;

  /// Casts `rays` in packets; hits.size() becomes rays.size(), misses have instance == kNoHit
  /// (distance 0). Same results as calling cast() per ray. Thread-safe (const).
  void cast_batch(std::span<const Ray> rays, std::vector<RayHit>& hits) const;
  /// Many directions from one origin (every sensor's case): the hits of the overload above, without
  /// an array of Rays to fill and read.
  void cast_batch(const Vec3& origin, std::span<const Vec3> unit_dirs, double max_range,
                  std::vector<RayHit>& hits) const;

  std::size_t triangle_count() const;
  /// Floor/ceiling quad extent (scene_bounds() plus a margin).
  Box2 bounds() const;
  double ceiling_z() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ssr::sim
