// SPDX-License-Identifier: Apache-2.0
// ssrzson_sim_ros: any scene the CLI can load, served as a ROS robot for ssrzson_ros (docs/ros.md).
#include <ros/ros.h>

#include "bridge_cli.hpp"
#include "sim_bridge.hpp"

int main(int argc, char** argv) {
  // ros::init takes the ROS remappings (name:=value) out of argv; CLI11 sees the rest.
  ros::init(argc, argv, "ssrzson_sim_ros");
  return ssr::rosio::bridge_main(argc, argv, "ssrzson_sim_ros", "ssrzson_ros", "_lockstep:=true", true,
                                 ssr::rosio::run_ros1_bridge);
}
