# SPDX-License-Identifier: Apache-2.0
# One GoogleTest executable per module: tests/<module>/*_test.cpp -> ssr_<module>_tests.
include(GoogleTest)

function(ssr_test_suite module)
  cmake_parse_arguments(T "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(ssr_${module}_tests ${srcs})
  target_link_libraries(ssr_${module}_tests PRIVATE ${T_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(ssr_${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set(cli_path "")  # no CLI in planner-only builds (SSR_BUILD_SIM=OFF)
  if(TARGET ssrzson)
    set(cli_path SSR_CLI_PATH="$<TARGET_FILE:ssrzson>")
  endif()
  target_compile_definitions(ssr_${module}_tests PRIVATE
    SSR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${cli_path} SSR_PROJECT_VERSION="${PROJECT_VERSION}")
  ssr_warnings(ssr_${module}_tests)
  ssr_unity(ssr_${module}_tests)
  gtest_discover_tests(ssr_${module}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
endfunction()

ssr_test_suite(core DEPS ssr_core)
ssr_test_suite(mapping DEPS ssr_mapping)
# The openai backend tests start a local server (cpp-httplib; Debian ships it as a compiled library).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
ssr_test_suite(reasoning DEPS ssr_reasoning PkgConfig::HTTPLIB)
ssr_test_suite(planning DEPS ssr_planning)
if(SSR_BUILD_SIM)
  ssr_test_suite(sim DEPS ssr_sim)
  ssr_test_suite(eval DEPS ssr_eval)
  # Headless Chromium over the HTML replay: label `browser`, so the sanitizer suite skips it.
  ssr_test_suite(browser DEPS ssr_eval)
  ssr_test_suite(cli DEPS ssr_eval)
  if(TARGET ssr_cli_tests)
    add_dependencies(ssr_cli_tests ssrzson)
  endif()
endif()

# The planner side must link without the simulator or eval (docs/architecture.md): this executable links
# ssr_planning alone, so any reference into sim/eval fails the build.
add_executable(planning_boundary_check ${CMAKE_CURRENT_SOURCE_DIR}/boundary/planning_boundary_check.cpp)
target_link_libraries(planning_boundary_check PRIVATE ssr_planning)
ssr_warnings(planning_boundary_check)
add_test(NAME boundary.planning_links_without_sim COMMAND planning_boundary_check)
add_test(NAME boundary.includes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/boundary/check_includes.sh ${PROJECT_SOURCE_DIR})
# The repository stands alone: no file refers to a document outside it or to a missing doc.
add_test(NAME boundary.self_contained
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/boundary/check_self_contained.sh ${PROJECT_SOURCE_DIR})

# The installed tree (cmake/SsrInstall.cmake): an outside project finds it with find_package and with
# pkg-config and steps `ssr`; the installed CLI runs its demo without touching the checkout.
if(SSR_BUILD_SIM AND NOT CMAKE_CROSSCOMPILING)
  foreach(mode IN ITEMS find_package pkg_config demo)
    add_test(NAME install.${mode}
             COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                     -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-${mode}
                     -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
    set_tests_properties(install.${mode} PROPERTIES LABELS install TIMEOUT 900)
  endforeach()
  # The planner's component alone in one prefix, with the simulator's in another: the planner-only
  # find_package opens none of the simulator's -dev packages (tests/consumer/planner_only_test.sh).
  set(work ${CMAKE_CURRENT_BINARY_DIR}/install-planner-only)
  add_test(NAME install.planner_only
           COMMAND sh -c "rm -rf '${work}' && \
             ${CMAKE_COMMAND} --install '${PROJECT_BINARY_DIR}' --component planner --prefix '${work}/planner' >/dev/null && \
             ${CMAKE_COMMAND} --install '${PROJECT_BINARY_DIR}' --component planner --prefix '${work}/full' >/dev/null && \
             ${CMAKE_COMMAND} --install '${PROJECT_BINARY_DIR}' --component sim --prefix '${work}/full' >/dev/null && \
             '${CMAKE_CURRENT_SOURCE_DIR}/consumer/planner_only_test.sh' '${work}/planner' '${PROJECT_SOURCE_DIR}' '${work}/check' '${work}/full'")
  set_tests_properties(install.planner_only PROPERTIES LABELS install TIMEOUT 900)
  # The wheel (scripts/build-wheel.sh) pip-installed into fresh virtual environments.
  if(SSR_WITH_PYTHON)
    add_test(NAME install.wheel
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/wheel_venv_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/install-wheel)
    set_tests_properties(install.wheel PROPERTIES LABELS install TIMEOUT 600)
  endif()
endif()

# The shell blocks of README.md and docs/*.md run against this build (tests/docs/run_doc_commands.py,
# label docs): each document's blocks in order, in a fresh directory, unless marked as needing a
# robot, a cluster, a dataset or hours.
if(SSR_BUILD_SIM)
  add_test(NAME docs.commands
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_commands.py
                   --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR})
  set_tests_properties(docs.commands PROPERTIES LABELS docs TIMEOUT 1800)
endif()

# scripts/house-bootstrap.py, the house-level interval of docs/evaluation-results.md (label python).
add_test(NAME scripts.house_bootstrap
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/house_bootstrap_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.house_bootstrap PROPERTIES LABELS python TIMEOUT 60)
# scripts/variance-decomposition.py, the variance decomposition of docs/evaluation-results.md.
add_test(NAME scripts.variance_decomposition
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/variance_decomposition_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.variance_decomposition PROPERTIES LABELS python TIMEOUT 60)

# scripts/count-room-layouts.py, which wrote data/knowledge/layouts.yaml from DomestiGraph's homes.
add_test(NAME scripts.count_room_layouts
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/count_room_layouts_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.count_room_layouts PROPERTIES LABELS python TIMEOUT 60)

# Real-scan formats: a Habitat dataset written by an independent Python script (stdlib + numpy)
# evaluated end to end (docs/real-scans.md). Label python: it needs /usr/bin/python3 with numpy.
if(SSR_BUILD_SIM)
  add_test(NAME habitat.independent_dataset
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/habitat/independent_dataset_test.sh $<TARGET_FILE:ssrzson> ${PROJECT_SOURCE_DIR})
  set_tests_properties(habitat.independent_dataset PROPERTIES LABELS python TIMEOUT 600)
  add_test(NAME habitat.independent_mp3d_dataset
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/habitat/independent_dataset_test.sh $<TARGET_FILE:ssrzson> ${PROJECT_SOURCE_DIR} mp3d)
  set_tests_properties(habitat.independent_mp3d_dataset PROPERTIES LABELS python TIMEOUT 600)
endif()

# `ssrzson sweep` on a real single-node Slurm cluster that the test starts and stops itself
# (scripts/slurm-cluster.sh): a 4-shard array, one task cancelled and requeued, the merge equal to
# a single-process eval. Label slurm; skipped (77) only when not root. RUN_SERIAL: it needs the
# machine's 2 CPUs and Slurm's ports.
if(SSR_BUILD_SIM)
  add_test(NAME slurm.sweep_requeue
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/sweep_requeue_test.sh $<TARGET_FILE:ssrzson> ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm.sweep_requeue PROPERTIES LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
