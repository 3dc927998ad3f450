# SPDX-License-Identifier: Apache-2.0
# Unit tests of the ROS edge code (plain gtest, no master) and the `ros` label: end-to-end tests
# that each start their own rosmaster on a free port (rostest_support.py) and talk to the
# binaries with rospy.
add_executable(ssr_ros_unit_tests lookahead_test.cpp yaw_quaternion_test.cpp conversions_test.cpp
               geofence_test.cpp node_inputs_test.cpp)
target_link_libraries(ssr_ros_unit_tests PRIVATE ssr_ros_common GTest::gtest GTest::gtest_main)
ssr_warnings(ssr_ros_unit_tests)
gtest_discover_tests(ssr_ros_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ros_unit)

set(ros_test_env
    "PYTHONPATH=${CMAKE_BINARY_DIR}/ros_msgs/python:${CMAKE_CURRENT_SOURCE_DIR}"
    "SSR_ROS_NODE=$<TARGET_FILE:ssrzson_ros>"
    "SSR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
if(TARGET ssrzson_sim_ros)
  list(APPEND ros_test_env "SSR_SIM_ROS=$<TARGET_FILE:ssrzson_sim_ros>" "SSR_CLI=$<TARGET_FILE:ssrzson>")
endif()

# ros_test(NAME <name> SCRIPT <file.py> [ARGS <arg>...])
function(ros_test)
  cmake_parse_arguments(T "" "NAME;SCRIPT" "ARGS" ${ARGN})
  add_test(NAME ros.${T_NAME} COMMAND ${SSR_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${T_SCRIPT} ${T_ARGS})
  set_tests_properties(ros.${T_NAME} PROPERTIES LABELS ros TIMEOUT 240 ENVIRONMENT "${ros_test_env}")
endfunction()

ros_test(NAME way_point_in_free_space SCRIPT test_way_point.py)
ros_test(NAME way_pose_for_a_narrow_camera SCRIPT test_way_pose.py)
ros_test(NAME bad_messages SCRIPT test_bad_messages.py)
ros_test(NAME master_restart SCRIPT test_master_restart.py)
ros_test(NAME fail_safe SCRIPT test_fail_safe.py)
if(TARGET ssrzson_sim_ros)
  ros_test(NAME lockstep_equals_run SCRIPT test_lockstep_equals_run.py)
  ros_test(NAME lockstep_equals_run_narrow SCRIPT test_lockstep_equals_run.py ARGS narrow)
  ros_test(NAME bag_replay SCRIPT test_bag_replay.py)
endif()
