# SPDX-License-Identifier: Apache-2.0
# CPack: `make package` writes one Debian package per install component (cmake/SsrInstall.cmake)
# into build/release, <package>_<version>_<arch>.deb, with prefix /usr:
#   libssrzson-planner-dev  the planner stack for C++: static libraries, headers, CMake package
#                           (find_package(ssrzson COMPONENTS planning)), pkg-config file
#   libssrzson-sim-dev      the simulator's and harness's static libraries (ssr::sim, ssr::eval)
#   ssrzson                 the ssrzson command (planners, simulator, benchmark), configs and data
#   ssrzson-ros             ssrzson_ros and ssrzson_sim_ros, a ROS package with launch and RViz files
#   ssrzson-ros2            ssrzson_ros2 and ssrzson_sim_ros2 (ROS 2 on Fast DDS)
#   python3-ssrzson         the Python module ssrzson
# Depends of the programs and the extension is computed by dpkg-shlibdeps; the -dev packages
# depend on the -dev packages their CMake package finds (a planner user gets no simulator
# dependency). scripts/check-deb.sh (make package-test) installs, uses and removes each.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ssrzson)
set(CPACK_PACKAGE_VENDOR "The SSR-ZSON developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "zero-shot object navigation planner, simulator and benchmark")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # <package>_<version>_<arch>.deb (no Debian revision set)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "The SSR-ZSON developers")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)

set(ssr_same_version "(= ${PROJECT_VERSION})")
set(ssr_planner_dev_depends
    "nlohmann-json3-dev, libyaml-cpp-dev, libfmt-dev, libspdlog-dev, libcurl4-openssl-dev | libcurl-dev, libnanoflann-dev, libboost-dev")

# ssr_package(component package section summary description [depends])
function(ssr_package component package section summary description)
  string(TOUPPER ${component} c)
  set(CPACK_DEBIAN_${c}_PACKAGE_NAME ${package} PARENT_SCOPE)
  set(CPACK_DEBIAN_${c}_PACKAGE_SECTION ${section} PARENT_SCOPE)
  set(CPACK_DEBIAN_${c}_DESCRIPTION "${summary}\n${description}" PARENT_SCOPE)
  set(CPACK_COMPONENT_${c}_DESCRIPTION "${summary}\n${description}" PARENT_SCOPE)
  if(ARGC GREATER 5)
    set(CPACK_DEBIAN_${c}_PACKAGE_DEPENDS "${ARGV5}" PARENT_SCOPE)
  endif()
endfunction()

ssr_package(planner libssrzson-planner-dev libdevel "SSR-ZSON planner stack for C++ (static libraries, headers)"
            "The zero-shot object-navigation planner of SSR-ZSON (core, mapping, reasoning, planning) as static libraries, with the CMake package find_package(ssrzson COMPONENTS planning) and the pkg-config file ssrzson-planner. Needs none of the simulator's dependencies."
            "${ssr_planner_dev_depends}")
ssr_package(sim libssrzson-sim-dev libdevel "SSR-ZSON simulator and benchmark harness for C++ (static libraries, headers)"
            "The simulator (scenes, ray-cast sensors, detector model) and the benchmark harness of SSR-ZSON as static libraries: find_package(ssrzson COMPONENTS sim eval)."
            "libssrzson-planner-dev ${ssr_same_version}, libembree-dev, libtbb-dev, libtinygltf-dev, zlib1g-dev, libcairo2-dev, libgif-dev, pkg-config")
ssr_package(cli ssrzson science "zero-shot object navigation planner, simulator and benchmark"
            "SSR-ZSON: zero-shot object-goal navigation via spatial-semantic relations. The ssrzson command generates houses, runs episodes and benchmarks planners against each other.")
set(CPACK_COMPONENTS_ALL planner sim cli)
if(TARGET ssrzson_ros)
  ssr_package(ros ssrzson-ros science "SSR-ZSON planner node for ROS 1 (ssrzson_ros) and simulator bridge"
              "ssrzson_ros runs the SSR-ZSON planner on a ROS 1 robot with the topics of CMU's TARE planner; ssrzson_sim_ros serves a simulated scene as a robot. A ROS package ssrzson with a launch file and an RViz configuration."
              "python3-roslaunch")
  list(APPEND CPACK_COMPONENTS_ALL ros)
endif()
if(TARGET ssrzson_ros2)
  ssr_package(ros2 ssrzson-ros2 science "SSR-ZSON planner node for ROS 2 (ssrzson_ros2) and simulator bridge"
              "ssrzson_ros2 runs the SSR-ZSON planner on a ROS 2 (Humble, Jazzy) robot over Fast DDS with ROS 2's wire conventions, without rclcpp; ssrzson_sim_ros2 serves a simulated scene as a ROS 2 robot.")
  list(APPEND CPACK_COMPONENTS_ALL ros2)
endif()
if(TARGET _ssrzson)
  ssr_package(python python3-ssrzson python "SSR-ZSON for Python 3 (planners, reasoning, simulator)"
              "The Python module ssrzson: the SSR-ZSON planners, reasoning and simulator, and an agent for habitat-lab's ObjectNav."
              "python3-numpy, ${SSR_PYTHON_DEPENDS}")
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
include(CPack)
