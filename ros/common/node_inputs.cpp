// SPDX-License-Identifier: Apache-2.0
#include "node_inputs.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>

namespace ssr::rosio {
namespace {

std::size_t field_size(std::uint8_t datatype) {
  if (datatype == static_cast<std::uint8_t>(FieldType::kFloat32)) return 4;
  if (datatype == static_cast<std::uint8_t>(FieldType::kFloat64)) return 8;
  return 0;
}

double read_value(const std::uint8_t* at, std::uint8_t datatype) {
  if (datatype == static_cast<std::uint8_t>(FieldType::kFloat32)) {
    float v;
    std::memcpy(&v, at, sizeof v);
    return v;
  }
  double v;
  std::memcpy(&v, at, sizeof v);
  return v;
}

/// Calls `visit(values)` with the named fields of every point, in row order; false (with `why`)
/// on a malformed layout.
template <std::size_t N, class Visit>
bool for_each_point(const CloudView& cloud, const std::array<std::string_view, N>& names,
                    std::string& why, Visit&& visit) {
  if (cloud.is_bigendian) {
    why = "big-endian point data";
    return false;
  }
  std::array<const CloudField*, N> fields{};
  for (std::size_t i = 0; i < N; ++i) {
    for (const CloudField& f : cloud.fields) {
      if (f.name == names[i]) fields[i] = &f;
    }
    const CloudField* f = fields[i];
    if (!f || f->count != 1 || field_size(f->datatype) == 0 ||
        std::size_t{f->offset} + field_size(f->datatype) > cloud.point_step) {
      why = std::string(names[i]) + " must be a single FLOAT32 or FLOAT64 field inside point_step";
      return false;
    }
  }
  if (cloud.point_step == 0 ||
      std::size_t{cloud.row_step} < std::size_t{cloud.width} * cloud.point_step ||
      cloud.data.size() < std::size_t{cloud.row_step} * cloud.height) {
    why = "width, height, point_step, row_step and data size do not add up";
    return false;
  }
  std::array<double, N> values{};
  for (std::uint32_t row = 0; row < cloud.height; ++row) {
    const std::uint8_t* base = cloud.data.data() + std::size_t{row} * cloud.row_step;
    for (std::uint32_t col = 0; col < cloud.width; ++col) {
      const std::uint8_t* point = base + std::size_t{col} * cloud.point_step;
      for (std::size_t i = 0; i < N; ++i)
        values[i] = read_value(point + fields[i]->offset, fields[i]->datatype);
      visit(values);
    }
  }
  return true;
}

}  // namespace

bool read_cloud(const CloudView& cloud, PointCloud& points, std::string& why) {
  points.clear();
  points.reserve(cloud.points());
  return for_each_point<3>(cloud, {"x", "y", "z"}, why, [&](const std::array<double, 3>& v) {
    points.push_back({v[0], v[1], v[2]});
  });
}

bool read_untraversable(const CloudView& cloud, double threshold, std::vector<Vec2>& cells,
                        std::string& why) {
  cells.clear();
  return for_each_point<3>(cloud, {"x", "y", "intensity"}, why,
                           [&](const std::array<double, 3>& v) {
                             if (v[2] > threshold && std::isfinite(v[0]) && std::isfinite(v[1]))
                               cells.push_back({v[0], v[1]});
                           });
}

bool read_odometry(const Vec3& p, const Quaternion& q, Pose2& pose, Vec3& position) {
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!is_finite(p) || !std::isfinite(norm)) return false;
  if (std::abs(norm - 1.0) > 0.01) return false;
  pose = {p.x, p.y, yaw_of(q)};
  position = p;
  return true;
}

std::string category_of(std::string_view class_id, const std::vector<std::string>& class_names) {
  if (std::find(class_names.begin(), class_names.end(), class_id) != class_names.end())
    return std::string(class_id);
  std::uint64_t index = 0;
  const char* end = class_id.data() + class_id.size();
  const auto [at, error] = std::from_chars(class_id.data(), end, index);
  if (class_id.empty() || error != std::errc() || at != end || index >= class_names.size())
    return {};
  return class_names[static_cast<std::size_t>(index)];
}

DetectionReadout read_detections(std::span<const DetectionView> detections,
                                 const std::vector<std::string>& class_names) {
  DetectionReadout out;
  for (const DetectionView& d : detections) {
    if (d.hypotheses.empty()) {
      ++out.malformed;
      continue;
    }
    const auto best =
        std::max_element(d.hypotheses.begin(), d.hypotheses.end(),
                         [](const auto& a, const auto& b) { return a.score < b.score; });
    std::string category = category_of(best->class_id, class_names);
    if (category.empty()) {
      ++out.unknown_class;
      continue;
    }
    Detection det;
    det.category = std::move(category);
    det.confidence = best->score;
    det.position = d.centre;
    det.pixel_count = d.source_points ? static_cast<int>(std::min<std::size_t>(*d.source_points, kUnknownSupportPixels))
                                      : kUnknownSupportPixels;
    out.detections.push_back(det);
  }
  return out;
}

}  // namespace ssr::rosio
