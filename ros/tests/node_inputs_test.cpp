// SPDX-License-Identifier: Apache-2.0
#include "node_inputs.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace ssr::rosio {
namespace {

TEST(NodeInputs, ClassIdsAreNamesOrIndices) {
  const std::vector<std::string> names{"chair", "toilet"};
  EXPECT_EQ(category_of("toilet", names), "toilet");  // ROS 2: the name
  EXPECT_EQ(category_of("1", names), "toilet");       // ROS 1's int64 id, as text
  EXPECT_EQ(category_of("2", names), "");
  EXPECT_EQ(category_of("-1", names), "");
  EXPECT_EQ(category_of("unicorn", names), "");
  EXPECT_EQ(category_of("", names), "");
}

TEST(NodeInputs, ADetectionWithoutASourceCloudIsNotTakenForASmallOne) {
  const std::vector<std::string> names{"chair"};
  DetectionView ros1;  // ROS 1: a source cloud of 12 points, or an empty one
  ros1.hypotheses = {{"chair", 0.9}};
  ros1.source_points = 12;
  DetectionView empty = ros1;
  empty.source_points = 0;
  DetectionView ros2 = ros1;  // ROS 2's Detection3D has no source cloud
  ros2.source_points.reset();
  const std::vector<DetectionView> views{ros1, empty, ros2};
  const auto readout = read_detections(views, names);
  ASSERT_EQ(readout.detections.size(), 3u);
  EXPECT_EQ(readout.detections[0].pixel_count, 12);
  EXPECT_EQ(readout.detections[1].pixel_count, 0);
  EXPECT_EQ(readout.detections[2].pixel_count, kUnknownSupportPixels);
}

TEST(NodeInputs, TerrainPointsAboveTheThresholdAreUntraversable) {
  // x, y, z, intensity as float32, 16 bytes a point.
  const float points[3][4] = {{1, 2, 0, 0.4f}, {3, 4, 0, 0.6f}, {5, 6, 0, 0.5f}};
  std::vector<std::uint8_t> data(sizeof points);
  std::memcpy(data.data(), points, sizeof points);
  CloudView cloud;
  for (const char* name : {"x", "y", "z", "intensity"})
    cloud.fields.push_back({name, static_cast<std::uint32_t>(4 * cloud.fields.size()), 7, 1});
  cloud.width = 3;
  cloud.height = 1;
  cloud.point_step = 16;
  cloud.row_step = 48;
  cloud.data = data;
  std::vector<Vec2> cells;
  std::string why;
  ASSERT_TRUE(read_untraversable(cloud, 0.5, cells, why)) << why;
  EXPECT_EQ(cells, (std::vector<Vec2>{{3, 4}}));  // 0.5 itself is not above the threshold
  cloud.fields.pop_back();
  EXPECT_FALSE(read_untraversable(cloud, 0.5, cells, why));  // no intensity
}

}  // namespace
}  // namespace ssr::rosio
