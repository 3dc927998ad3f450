// SPDX-License-Identifier: Apache-2.0
#include "conversions.hpp"

#include <algorithm>
#include <cstring>

#include "yaw_quaternion.hpp"

namespace ssr::ros2 {

msg::Time time_of(const rosio::Stamp& stamp) {
  msg::Time t;
  t.sec(static_cast<std::int32_t>(stamp.sec));
  t.nanosec(stamp.nsec);
  return t;
}

rosio::CloudView cloud_view(const msg::PointCloud2& cloud) {
  rosio::CloudView view;
  for (const auto& f : cloud.fields()) view.fields.push_back({f.name(), f.offset(), f.datatype(), f.count()});
  view.width = cloud.width();
  view.height = cloud.height();
  view.point_step = cloud.point_step();
  view.row_step = cloud.row_step();
  view.is_bigendian = cloud.is_bigendian();
  view.data = {cloud.data().data(), cloud.data().size()};
  return view;
}

std::vector<rosio::DetectionView> detection_views(const msg::Detection3DArray& detections) {
  std::vector<rosio::DetectionView> out;
  out.reserve(detections.detections().size());
  for (const auto& d : detections.detections()) {
    rosio::DetectionView view;
    for (const auto& h : d.results())
      view.hypotheses.push_back({h.hypothesis().class_id(), h.hypothesis().score()});
    const auto& c = d.bbox().center().position();
    view.centre = {c.x(), c.y(), c.z()};
    out.push_back(std::move(view));  // ROS 2's Detection3D has no source cloud: support unknown
  }
  return out;
}

msg::Odometry make_odometry(const Pose2& pose, double z, const std::string& frame,
                            const std::string& child, const rosio::Stamp& stamp) {
  msg::Odometry m;
  m.header().frame_id(frame);
  m.header().stamp(time_of(stamp));
  m.child_frame_id(child);
  auto& p = m.pose().pose();
  p.position().x(pose.x);
  p.position().y(pose.y);
  p.position().z(z);
  const rosio::Quaternion q = rosio::quaternion_of_yaw(pose.yaw);
  p.orientation().x(q.x);
  p.orientation().y(q.y);
  p.orientation().z(q.z);
  p.orientation().w(q.w);
  return m;
}

msg::PointCloud2 make_cloud(std::span<const Vec3> points, const std::string& frame,
                            const rosio::Stamp& stamp) {
  msg::PointCloud2 m;
  m.header().frame_id(frame);
  m.header().stamp(time_of(stamp));
  m.height(1);
  m.width(static_cast<std::uint32_t>(points.size()));
  const char* names[3] = {"x", "y", "z"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    msg::PointField f;
    f.name(names[i]);
    f.offset(8 * i);
    f.datatype(static_cast<std::uint8_t>(rosio::FieldType::kFloat64));
    f.count(1);
    m.fields().push_back(f);
  }
  m.point_step(24);
  m.row_step(24 * m.width());
  m.is_dense(true);
  m.data().resize(m.row_step());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double xyz[3] = {points[i].x, points[i].y, points[i].z};
    std::memcpy(m.data().data() + i * 24, xyz, sizeof xyz);
  }
  return m;
}

msg::Detection3DArray make_detections(const std::vector<Detection>& detections,
                                      const std::vector<std::string>& class_names,
                                      const std::string& frame, const rosio::Stamp& stamp,
                                      int& unknown) {
  msg::Detection3DArray m;
  m.header().frame_id(frame);
  m.header().stamp(time_of(stamp));
  unknown = 0;
  for (const Detection& d : detections) {
    if (std::find(class_names.begin(), class_names.end(), d.category) == class_names.end()) {
      ++unknown;
      continue;
    }
    msg::Detection3D det;
    det.header(m.header());
    msg::ObjectHypothesisWithPose h;
    h.hypothesis().class_id(d.category);
    h.hypothesis().score(d.confidence);
    auto& position = h.pose().pose().position();
    position.x(d.position.x);
    position.y(d.position.y);
    position.z(d.position.z);
    h.pose().pose().orientation().w(1);
    det.bbox().center(h.pose().pose());
    det.results().push_back(h);
    m.detections().push_back(det);
  }
  return m;
}

}  // namespace ssr::ros2
