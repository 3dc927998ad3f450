# SPDX-License-Identifier: Apache-2.0
# The robot adapters. common/: the node logic shared by both nodes (no ROS header). ROS 1
# (docs/ros.md): the planner node ssrzson_ros and the simulator bridge ssrzson_sim_ros, plain
# CMake against roscpp's pkg-config files (Debian 12, or Noetic after `source
# /opt/ros/noetic/setup.bash`). ROS 2 (ros2/, docs/ros2.md): ssrzson_ros2 and ssrzson_sim_ros2 on
# Fast DDS. Nothing under src/ includes a ROS or DDS header.

file(GLOB ros_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
add_library(ssr_ros_core STATIC ${ros_core_sources})
target_include_directories(ssr_ros_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(ssr_ros_core PUBLIC ssr_planning)
ssr_warnings(ssr_ros_core)

# The simulator bridges' episode loop (both ROS versions), on the simulator's side.
if(SSR_BUILD_SIM)
  file(GLOB ros_bridge_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bridge_core/*.cpp)
  add_library(ssr_ros_bridge_core STATIC ${ros_bridge_core_sources} ${PROJECT_SOURCE_DIR}/apps/ssrzson/reasoning_flags.cpp)
  target_include_directories(ssr_ros_bridge_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bridge_core)
  target_include_directories(ssr_ros_bridge_core PRIVATE ${PROJECT_SOURCE_DIR}/apps/ssrzson)
  target_link_libraries(ssr_ros_bridge_core PUBLIC ssr_ros_core ssr_eval CLI11::CLI11)
  ssr_warnings(ssr_ros_bridge_core)
endif()

if(SSR_WITH_ROS2)
  add_subdirectory(ros2)
endif()
if(NOT SSR_WITH_ROS)
  return()
endif()

# Message headers and Python modules for the message packages in ros/msgs, generated with the
# installed genmsg/gencpp/genpy (as catkin would).
find_path(SSR_GENCPP_TEMPLATES msg.h.template
          PATHS /usr/share/gencpp $ENV{ROS_ROOT}/../gencpp /opt/ros/noetic/share/gencpp REQUIRED)
set(SSR_ROS_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with genmsg, gencpp, genpy and the message modules")
file(GLOB ros_msg_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/msgs/*/msg/*.msg)
set(ros_msg_out ${CMAKE_BINARY_DIR}/ros_msgs)
set(ros_msg_headers)
foreach(f IN LISTS ros_msg_files)
  get_filename_component(name ${f} NAME_WE)
  get_filename_component(pkg_dir ${f} DIRECTORY)
  get_filename_component(pkg_dir ${pkg_dir} DIRECTORY)
  get_filename_component(pkg ${pkg_dir} NAME)
  list(APPEND ros_msg_headers ${ros_msg_out}/include/${pkg}/${name}.h)
endforeach()
add_custom_command(
  OUTPUT ${ros_msg_headers}
  COMMAND ${SSR_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/msgs/generate_messages.py
          --gencpp-templates ${SSR_GENCPP_TEMPLATES} --out ${ros_msg_out}
          ${CMAKE_CURRENT_SOURCE_DIR}/msgs/vision_msgs ${CMAKE_CURRENT_SOURCE_DIR}/msgs/ssrzson_msgs
  DEPENDS ${ros_msg_files} ${CMAKE_CURRENT_SOURCE_DIR}/msgs/generate_messages.py
  COMMENT "Generating ROS messages (vision_msgs, ssrzson_msgs)")
add_custom_target(ssr_ros_messages DEPENDS ${ros_msg_headers})

# rosbag's storage library (bag replay in the node, --record in the bridge). Debian's
# rosbag_storage.pc names a pluginlib.pc that Debian does not ship, so the library is found
# directly (on Noetic, CMAKE_PREFIX_PATH from setup.bash finds it the same way).
find_path(SSR_ROSBAG_INCLUDE rosbag/bag.h REQUIRED)
find_library(SSR_ROSBAG_STORAGE rosbag_storage REQUIRED)
find_library(SSR_ROSLZ4 roslz4 REQUIRED)
find_library(SSR_CONSOLE_BRIDGE console_bridge REQUIRED)
add_library(ssr_rosbag INTERFACE)
target_include_directories(ssr_rosbag SYSTEM INTERFACE ${SSR_ROSBAG_INCLUDE})
# Debian's rosbag/bag.h includes pluginlib/class_loader.hpp from the ROS 2 pluginlib package,
# whose headers (and those they include) sit one directory deeper.
foreach(dir pluginlib class_loader rcpputils rcutils ament_index_cpp)
  if(IS_DIRECTORY ${SSR_ROSBAG_INCLUDE}/${dir}/${dir})
    target_include_directories(ssr_rosbag SYSTEM INTERFACE ${SSR_ROSBAG_INCLUDE}/${dir})
  endif()
endforeach()
target_link_libraries(ssr_rosbag INTERFACE ${SSR_ROSBAG_STORAGE} ${SSR_ROSLZ4} ${SSR_CONSOLE_BRIDGE})

# ROS 1 message conversions and markers shared by the node and the bridge.
file(GLOB ros_common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros1/*.cpp)
add_library(ssr_ros_common STATIC ${ros_common_sources})
add_dependencies(ssr_ros_common ssr_ros_messages)
target_include_directories(ssr_ros_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ros1)
target_include_directories(ssr_ros_common SYSTEM PUBLIC ${ros_msg_out}/include)
target_link_libraries(ssr_ros_common PUBLIC ssr_ros_core PkgConfig::ROS)
ssr_warnings(ssr_ros_common)

file(GLOB ros_node_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/node/*.cpp)
add_executable(ssrzson_ros ${ros_node_sources})
target_link_libraries(ssrzson_ros PRIVATE ssr_ros_common ssr_rosbag)
ssr_warnings(ssrzson_ros)
set_target_properties(ssrzson_ros PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The bridge links the simulator (ssr_eval).
file(GLOB ros_bridge_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bridge/*.cpp)
add_executable(ssrzson_sim_ros ${ros_bridge_sources})
target_link_libraries(ssrzson_sim_ros PRIVATE ssr_ros_common ssr_rosbag ssr_ros_bridge_core)
ssr_warnings(ssrzson_sim_ros)
set_target_properties(ssrzson_sim_ros PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(SSR_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# A package `ssrzson` in the build tree (package.xml + links to the binaries), so that
# `ROS_PACKAGE_PATH=build/release/ros_package roslaunch ros/launch/ssrzson.launch` finds the node.
set(ros_package_dir ${CMAKE_BINARY_DIR}/ros_package/ssrzson)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/package.xml.in ${ros_package_dir}/package.xml @ONLY)
foreach(binary ssrzson_ros ssrzson_sim_ros)
  if(TARGET ${binary})
    add_custom_command(TARGET ${binary} POST_BUILD
                       COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:${binary}> ${ros_package_dir}/${binary})
  endif()
endforeach()
