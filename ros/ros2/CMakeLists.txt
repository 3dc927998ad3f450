# SPDX-License-Identifier: Apache-2.0
# ROS 2 on the wire without rclcpp (docs/ros2.md): the message types generated at build time from
# the IDL in idl/ (written from ROS 2 Humble's .msg files) with fastddsgen for the node and the
# bridge, and with Cyclone DDS's idlc for the test client (tests/), so the tests prove the wire
# format across two DDS implementations.

set(ros2_idl_dir ${CMAKE_CURRENT_SOURCE_DIR}/idl)
file(GLOB_RECURSE ros2_idl_files CONFIGURE_DEPENDS ${ros2_idl_dir}/*.idl)
# The types the node and bridge use; fastddsgen generates each with everything it includes.
set(ros2_root_types nav_msgs/msg/Odometry nav_msgs/msg/Path sensor_msgs/msg/PointCloud2
    vision_msgs/msg/Detection3DArray std_msgs/msg/String std_msgs/msg/Bool std_msgs/msg/Float32
    geometry_msgs/msg/PointStamped geometry_msgs/msg/PoseStamped
    visualization_msgs/msg/MarkerArray ssrzson_msgs/msg/PlannerCommand)

# fastddsgen writes every file into one folder; its #includes name <pkg>/msg/<Type>.h, which
# links from include/<pkg>/msg to that folder resolve (type names are unique across packages).
set(fastdds_out ${CMAKE_BINARY_DIR}/ros2_fastdds)
set(fastdds_sources)
set(ros2_packages)
foreach(f IN LISTS ros2_idl_files)
  get_filename_component(name ${f} NAME_WE)
  get_filename_component(pkg ${f} DIRECTORY)
  get_filename_component(pkg ${pkg} DIRECTORY)
  get_filename_component(pkg ${pkg} NAME)
  list(APPEND ros2_packages ${pkg})
  list(APPEND fastdds_sources ${fastdds_out}/flat/${name}.cxx ${fastdds_out}/flat/${name}PubSubTypes.cxx)
endforeach()
list(REMOVE_DUPLICATES ros2_packages)
set(ros2_root_files)
foreach(t IN LISTS ros2_root_types)
  list(APPEND ros2_root_files ${ros2_idl_dir}/${t}.idl)
endforeach()
set(link_commands)
foreach(pkg IN LISTS ros2_packages)
  list(APPEND link_commands COMMAND ${CMAKE_COMMAND} -E make_directory ${fastdds_out}/include/${pkg}
       COMMAND ${CMAKE_COMMAND} -E create_symlink ../../flat ${fastdds_out}/include/${pkg}/msg)
endforeach()
add_custom_command(
  OUTPUT ${fastdds_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fastdds_out}/flat
  COMMAND ${SSR_FASTDDSGEN} -replace -d ${fastdds_out}/flat -I ${ros2_idl_dir} ${ros2_root_files} > ${fastdds_out}/fastddsgen.log
  ${link_commands}
  DEPENDS ${ros2_idl_files}
  COMMENT "Generating the ROS 2 message types with fastddsgen")
add_library(ssr_ros2_types STATIC ${fastdds_sources})
target_include_directories(ssr_ros2_types SYSTEM PUBLIC ${fastdds_out}/flat ${fastdds_out}/include)
target_link_libraries(ssr_ros2_types PUBLIC fastrtps fastcdr)
set_target_properties(ssr_ros2_types PROPERTIES POSITION_INDEPENDENT_CODE ON)

# DDS helpers, conversions and parameters shared by the node and the bridge.
file(GLOB ros2_common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
add_library(ssr_ros2_common STATIC ${ros2_common_sources})
target_include_directories(ssr_ros2_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(ssr_ros2_common PUBLIC ssr_ros_core ssr_ros2_types)
ssr_warnings(ssr_ros2_common)

file(GLOB ros2_node_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/node/*.cpp)
add_executable(ssrzson_ros2 ${ros2_node_sources})
target_link_libraries(ssrzson_ros2 PRIVATE ssr_ros2_common)
ssr_warnings(ssrzson_ros2)
set_target_properties(ssrzson_ros2 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

file(GLOB ros2_bridge_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bridge/*.cpp)
add_executable(ssrzson_sim_ros2 ${ros2_bridge_sources})
target_link_libraries(ssrzson_sim_ros2 PRIVATE ssr_ros2_common ssr_ros_bridge_core)
ssr_warnings(ssrzson_sim_ros2)
set_target_properties(ssrzson_sim_ros2 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(SSR_BUILD_TESTS)
  add_subdirectory(tests)
endif()
