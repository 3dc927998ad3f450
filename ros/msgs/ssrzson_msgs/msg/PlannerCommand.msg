# SPDX-License-Identifier: Apache-2.0
# One planner cycle's decision, published by ssrzson_ros on /ssr/command after every cycle.
# It carries everything the cycle decided in one message, so a follower (ssrzson_sim_ros
# --lockstep) can apply exactly the command the planner returned. A robot uses /way_point.

# stamp = the stamp of the scan the cycle planned on; frame_id = the world frame
Header header

# the planner (~planner), the instruction of the current episode and the goal category parsed from it
string planner
string instruction
string goal_category

# ssr::Command: waypoints in the world frame (z = 0), first one nearest the robot
geometry_msgs/Point[] path
bool stop
string reason

# the planner's mode ("explore", "approach", ...) and the wall time of Policy::step
string mode
float64 planning_ms

# ssr::Command::heading: the yaw to face at the end of the path (rad, world frame), if has_heading
bool has_heading
float64 heading
