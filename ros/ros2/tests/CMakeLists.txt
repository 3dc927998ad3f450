# SPDX-License-Identifier: Apache-2.0
# The `ros2` label: ssrzson_ros2 (Fast DDS) against a client written with Cyclone DDS, whose
# message types idlc generates from the same IDL; each test on its own ROS_DOMAIN_ID.
find_program(SSR_IDLC idlc REQUIRED)
set(cyclone_out ${CMAKE_BINARY_DIR}/ros2_cyclone)
set(cyclone_sources)
foreach(f IN LISTS ros2_idl_files)
  file(RELATIVE_PATH rel ${ros2_idl_dir} ${f})
  string(REGEX REPLACE "\\.idl$" "" rel ${rel})
  list(APPEND cyclone_sources ${cyclone_out}/${rel}.c)
  add_custom_command(
    OUTPUT ${cyclone_out}/${rel}.c ${cyclone_out}/${rel}.h
    COMMAND ${SSR_IDLC} -Wno-implicit-extensibility -I ${ros2_idl_dir} -b ${ros2_idl_dir} -o ${cyclone_out} ${f}
    DEPENDS ${f}
    COMMENT "idlc ${rel}.idl")
endforeach()
enable_language(C)
add_library(ssr_ros2_cyclone_types STATIC ${cyclone_sources})
target_include_directories(ssr_ros2_cyclone_types SYSTEM PUBLIC ${cyclone_out})
target_link_libraries(ssr_ros2_cyclone_types PUBLIC CycloneDDS::ddsc)

add_executable(ssr_ros2_cyclone_client cyclone_client.cpp)
target_link_libraries(ssr_ros2_cyclone_client PRIVATE ssr_ros2_cyclone_types)
ssr_warnings(ssr_ros2_cyclone_client)

set(ros2_test_env
    "SSR_ROS2_NODE=$<TARGET_FILE:ssrzson_ros2>"
    "SSR_ROS2_CLIENT=$<TARGET_FILE:ssr_ros2_cyclone_client>"
    "SSR_SIM_ROS2=$<TARGET_FILE:ssrzson_sim_ros2>"
    "SSR_CLI=$<TARGET_FILE:ssrzson>"
    "SSR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
foreach(mode interop malformed way_pose)
  add_test(NAME ros2.cyclone_${mode} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_ros2_node.py ${mode})
  set_tests_properties(ros2.cyclone_${mode} PROPERTIES LABELS ros2 TIMEOUT 300 ENVIRONMENT "${ros2_test_env}")
endforeach()
add_test(NAME ros2.lockstep_equals_run COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_ros2_lockstep.py)
set_tests_properties(ros2.lockstep_equals_run PROPERTIES LABELS ros2 TIMEOUT 300 ENVIRONMENT "${ros2_test_env}")
