// SPDX-License-Identifier: Apache-2.0
#include "ssr/sim/ray_caster.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "ssr/core/error.hpp"
#include "ssr/sim/scene_geometry.hpp"
#include "ssr/sim/triangle_mesh.hpp"

namespace ssr::sim {
namespace {

// The floor and ceiling quads overhang the scene extent so that rays leaving through a doorway
// on the outer wall still hit the floor rather than nothing.
constexpr double kFloorMargin = 1.0;
// Rays are processed in streams of this many (rtcIntersect1M).
constexpr std::size_t kStreamSize = 256;
// cast() accepts directions whose length is within this of 1.
constexpr double kUnitTolerance = 1e-6;

std::string embree_error_text(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
    default:
      return "unknown error";
  }
}

void check_device(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE)
    throw Error(std::string("Embree: ") + what + ": " + embree_error_text(code));
}

void fill_ray(RTCRayHit& rh, const Vec3& origin, const Vec3& dir, double max_range) {
  rh.ray.org_x = static_cast<float>(origin.x);
  rh.ray.org_y = static_cast<float>(origin.y);
  rh.ray.org_z = static_cast<float>(origin.z);
  rh.ray.dir_x = static_cast<float>(dir.x);
  rh.ray.dir_y = static_cast<float>(dir.y);
  rh.ray.dir_z = static_cast<float>(dir.z);
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = static_cast<float>(max_range);
  rh.ray.time = 0.0f;
  rh.ray.mask = std::numeric_limits<unsigned>::max();
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

bool is_unit(const Vec3& d) { return std::abs(d.norm() - 1.0) <= kUnitTolerance; }

}  // namespace

std::array<Vec2, 4> wall_footprint(const Wall& w) {
  const Vec2 d = w.b - w.a;
  const double length = d.norm();
  const Vec2 u = length > 0.0 ? d / length : Vec2{1.0, 0.0};
  const Vec2 n = Vec2{-u.y, u.x} * (0.5 * w.thickness);
  return {w.a - n, w.b - n, w.b + n, w.a + n};
}

std::vector<std::uint32_t> tiled_cast_slots(std::size_t rows, std::size_t cols, std::size_t tile) {
  if (tile == 0) throw Error("tiled_cast_slots: tile must be >= 1");
  std::vector<std::uint32_t> slot(rows * cols);
  std::uint32_t next = 0;
  for (std::size_t r0 = 0; r0 < rows; r0 += tile) {
    for (std::size_t c0 = 0; c0 < cols; c0 += tile) {
      for (std::size_t r = r0; r < std::min(rows, r0 + tile); ++r) {
        for (std::size_t c = c0; c < std::min(cols, c0 + tile); ++c) slot[r * cols + c] = next++;
      }
    }
  }
  return slot;
}

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<int> triangle_instance;
  Box2 bounds;
  double ceiling_z = 0.0;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  RayHit to_hit(const RTCRayHit& rh, const Vec3& origin, const Vec3& dir) const {
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return RayHit{};
    const double t = rh.ray.tfar;
    return RayHit{t, origin + dir * t, triangle_instance[rh.hit.primID]};
  }

  // Casts rays 0..count-1, ray i being ray_at(i), in streams of kStreamSize (rtcIntersect1M).
  // A functor rather than a span: rays that share an origin need no array of Rays, whose reads
  // were the largest cost of a batch outside Embree.
  template <typename RayAt>
  void cast_stream(std::size_t count, const RayAt& ray_at, std::vector<RayHit>& hits) const {
    hits.assign(count, RayHit{});
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    std::array<RTCRayHit, kStreamSize> stream;
    for (std::size_t start = 0; start < count; start += kStreamSize) {
      const std::size_t n = std::min(kStreamSize, count - start);
      for (std::size_t i = 0; i < n; ++i) {
        decltype(auto) r = ray_at(start + i);
        if (!is_finite(r.origin) || !is_unit(r.unit_dir)) {
          throw Error("RayCaster::cast_batch: ray " + std::to_string(start + i) +
                      ": origin must be finite and direction a unit vector");
        }
        fill_ray(stream[i], r.origin, r.unit_dir, std::max(r.max_range, 0.0));
      }
      rtcIntersect1M(scene, &context, stream.data(), static_cast<unsigned>(n), sizeof(RTCRayHit));
      for (std::size_t i = 0; i < n; ++i) {
        decltype(auto) r = ray_at(start + i);
        if (r.max_range > 0.0) hits[start + i] = to_hit(stream[i], r.origin, r.unit_dir);
      }
    }
  }
};

// Walls, floor and ceiling quads and object boxes of a box scene.
static TriangleMesh box_scene_mesh(const Scene& scene, const Box2& b) {
  TriangleMesh mesh;
  for (const Wall& w : scene.walls) {
    if ((w.b - w.a).norm() <= 0.0 || !(w.thickness > 0.0)) continue;  // degenerate: nothing to hit
    mesh.add_box(wall_footprint(w), 0.0, scene.wall_height, kWallInstance);
  }
  const std::array<Vec2, 4> quad{b.min, Vec2{b.max.x, b.min.y}, b.max, Vec2{b.min.x, b.max.y}};
  std::array<unsigned, 4> floor{};
  std::array<unsigned, 4> ceiling{};
  for (int i = 0; i < 4; ++i) {
    floor[i] = mesh.add_vertex(quad[i], 0.0);
    ceiling[i] = mesh.add_vertex(quad[i], scene.wall_height);
  }
  mesh.add_quad(floor[0], floor[1], floor[2], floor[3], kFloorInstance);
  mesh.add_quad(ceiling[3], ceiling[2], ceiling[1], ceiling[0], kCeilingInstance);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    if (!(o.size.x > 0.0 && o.size.y > 0.0 && o.size.z > 0.0)) continue;
    mesh.add_box(object_footprint(o), o.center.z - o.size.z * 0.5, o.center.z + o.size.z * 0.5,
                 static_cast<int>(i));
  }
  return mesh;
}

RayCaster::RayCaster(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  TriangleMesh built;
  const TriangleMesh* source = scene.mesh.get();
  if (source) {
    if (source->triangle_count() == 0) throw Error("scene '" + scene.name + "': mesh has no triangles");
    impl_->bounds = mesh_bounds_xy(*source);
    impl_->ceiling_z = mesh_z_range(*source)[1];
  } else {
    if (scene.rooms.empty() && scene.walls.empty() && scene.objects.empty()) {
      throw Error("scene '" + scene.name + "': has no rooms, walls or objects");
    }
    const Box2 extent = scene_bounds(scene);
    if (!(scene.wall_height > 0.0) || !std::isfinite(scene.wall_height)) {
      throw Error("scene '" + scene.name + "': wall_height must be > 0, got " +
                  std::to_string(scene.wall_height));
    }
    impl_->bounds = {extent.min - Vec2{kFloorMargin, kFloorMargin},
                     extent.max + Vec2{kFloorMargin, kFloorMargin}};
    impl_->ceiling_z = scene.wall_height;
    built = box_scene_mesh(scene, impl_->bounds);
    source = &built;
  }
  const TriangleMesh& mesh = *source;

  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device)
    throw Error("Embree: cannot create device: " + embree_error_text(rtcGetDeviceError(nullptr)));
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  const std::size_t vertex_count = mesh.vertices.size() / 3;
  const std::size_t triangle_count = mesh.triangle_instance.size();
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertex_count));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangle_count));
  if (!vb || !ib) {
    rtcReleaseGeometry(geom);
    check_device(impl_->device, "allocating mesh buffers");
    throw Error("Embree: cannot allocate mesh buffers");
  }
  std::copy(mesh.vertices.begin(), mesh.vertices.end(), vb);
  std::copy(mesh.indices.begin(), mesh.indices.end(), ib);
  for (std::size_t i = 0; i < 3 * triangle_count; ++i) {
    if (ib[i] >= vertex_count) {
      rtcReleaseGeometry(geom);
      throw Error("scene '" + scene.name + "': mesh index " + std::to_string(ib[i]) + " out of range");
    }
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl_->scene);
  check_device(impl_->device, "building the scene");
  impl_->triangle_instance = mesh.triangle_instance;
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

std::optional<RayHit> RayCaster::cast(const Vec3& origin, const Vec3& unit_dir,
                                      double max_range) const {
  if (!is_finite(origin) || !is_unit(unit_dir))
    throw Error("RayCaster::cast: origin must be finite and direction a unit vector");
  if (!(max_range > 0.0)) return std::nullopt;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  fill_ray(rh, origin, unit_dir, max_range);
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return impl_->to_hit(rh, origin, unit_dir);
}

void RayCaster::cast_batch(std::span<const Ray> rays, std::vector<RayHit>& hits) const {
  impl_->cast_stream(rays.size(), [&](std::size_t i) -> const Ray& { return rays[i]; }, hits);
}

void RayCaster::cast_batch(const Vec3& origin, std::span<const Vec3> unit_dirs, double max_range,
                           std::vector<RayHit>& hits) const {
  impl_->cast_stream(unit_dirs.size(), [&](std::size_t i) { return Ray{origin, unit_dirs[i], max_range}; }, hits);
}

std::size_t RayCaster::triangle_count() const { return impl_->triangle_instance.size(); }
Box2 RayCaster::bounds() const { return impl_->bounds; }
double RayCaster::ceiling_z() const { return impl_->ceiling_z; }

}  // namespace ssr::sim
