# SPDX-License-Identifier: Apache-2.0
# install(): the CLI, the module libraries and their headers, configs/ and data/ under
# share/ssrzson, the CMake package `ssrzson` (targets ssr::core ... ssr::eval) and a pkg-config
# file for the planner stack. docs/packaging.md shows how another project uses them.
# Each rule belongs to one install component, and each component is one Debian package
# (cmake/SsrPackage.cmake): planner (the planner stack for C++ users: libraries, headers, CMake
# and pkg-config files), sim (the simulator's and harness's libraries), cli (the ssrzson command,
# configs and data), ros (the ROS 1 node and bridge, a ROS package `ssrzson`), python (the module).
include(CMakePackageConfigHelpers)

set(SSR_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/ssrzson")
set(SSR_PLANNER_MODULES core mapping reasoning planning)
set(SSR_SIM_MODULES sim eval)

# One export set per stack, so that an installed planner-only build (SSR_BUILD_SIM=OFF, the arm64
# cross-build) needs none of the simulator's dependencies.
function(ssr_install_modules export_set component)
  foreach(module IN LISTS ARGN)
    install(TARGETS ssr_${module} EXPORT ${export_set} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            COMPONENT ${component})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/ssr/${module} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ssr
            COMPONENT ${component} FILES_MATCHING PATTERN "*.hpp")
  endforeach()
  install(EXPORT ${export_set} NAMESPACE ssr:: DESTINATION ${SSR_INSTALL_CMAKEDIR} COMPONENT ${component})
endfunction()

# Every package carries the licence and notice in share/doc/<package> (Debian's rule).
function(ssr_install_notices component package)
  install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/NOTICE
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${package} COMPONENT ${component})
endfunction()

ssr_install_modules(ssrzsonPlannerTargets planner ${SSR_PLANNER_MODULES})
ssr_install_notices(planner libssrzson-planner-dev)
if(SSR_BUILD_SIM)
  ssr_install_modules(ssrzsonSimTargets sim ${SSR_SIM_MODULES})
  ssr_install_notices(sim libssrzson-sim-dev)
  install(TARGETS ssrzson RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
  # The shipped configs and data: the CLI has them compiled in; these copies are starting points
  # for --config files and the provenance of the priors (NOTICE).
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs ${PROJECT_SOURCE_DIR}/data
          DESTINATION ${CMAKE_INSTALL_DATADIR}/ssrzson COMPONENT cli)
  install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/NOTICE ${PROJECT_SOURCE_DIR}/README.md
                ${PROJECT_SOURCE_DIR}/CHANGELOG.md
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/ssrzson COMPONENT cli)
endif()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ssrzsonConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/ssrzsonConfig.cmake
                              INSTALL_DESTINATION ${SSR_INSTALL_CMAKEDIR})
# 0.x: a new minor version may break the interface, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ssrzsonConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ssrzsonConfig.cmake ${PROJECT_BINARY_DIR}/ssrzsonConfigVersion.cmake
        DESTINATION ${SSR_INSTALL_CMAKEDIR} COMPONENT planner)

# pkg-config: prefix relative to the .pc file, so the tree can be moved (and packaged with DESTDIR).
set(SSR_PKGCONFIG_DIR "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
file(RELATIVE_PATH SSR_PKGCONFIG_TO_PREFIX "/prefix/${SSR_PKGCONFIG_DIR}" "/prefix")
string(REGEX REPLACE "/$" "" SSR_PKGCONFIG_TO_PREFIX "${SSR_PKGCONFIG_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/ssrzson-planner.pc.in ${PROJECT_BINARY_DIR}/ssrzson-planner.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/ssrzson-planner.pc DESTINATION ${SSR_PKGCONFIG_DIR} COMPONENT planner)

# The ROS 1 node and bridge as Debian's ROS packages lay themselves out: the executables in
# lib/<package> (where roslaunch looks for a node's type), package.xml, launch/ and rviz/ in
# share/<package> (where rospkg finds a package), and links on PATH.
if(TARGET ssrzson_ros)
  install(TARGETS ssrzson_ros ssrzson_sim_ros RUNTIME DESTINATION lib/ssrzson COMPONENT ros)
  install(FILES ${PROJECT_BINARY_DIR}/ros_package/ssrzson/package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/ssrzson
          COMPONENT ros)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/ros/launch ${PROJECT_SOURCE_DIR}/ros/rviz
          DESTINATION ${CMAKE_INSTALL_DATADIR}/ssrzson COMPONENT ros)
  foreach(binary ssrzson_ros ssrzson_sim_ros)
    install(CODE "file(MAKE_DIRECTORY \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
                  file(CREATE_LINK ../lib/ssrzson/${binary}
                       \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/${binary}\" SYMBOLIC)"
            COMPONENT ros)
  endforeach()
  ssr_install_notices(ros ssrzson-ros)
endif()

# The ROS 2 node and bridge (plain DDS programs, no ROS 2 package layout needed): on PATH.
if(TARGET ssrzson_ros2)
  install(TARGETS ssrzson_ros2 ssrzson_sim_ros2 RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ros2)
  ssr_install_notices(ros2 ssrzson-ros2)
endif()
