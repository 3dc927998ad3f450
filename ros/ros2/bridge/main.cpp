// SPDX-License-Identifier: Apache-2.0
// ssrzson_sim_ros2: any scene the CLI can load, served as a ROS 2 robot for ssrzson_ros2
// (docs/ros2.md), on ROS_DOMAIN_ID's domain.
#include "bridge_cli.hpp"
#include "ros2_link.hpp"

int main(int argc, char** argv) {
  return ssr::rosio::bridge_main(argc, argv, "ssrzson_sim_ros2", "ssrzson_ros2",
                                 "-p lockstep:=true, and budget_cycles/budget_seconds as printed", false,
                                 ssr::ros2::run_ros2_bridge);
}
