# SPDX-License-Identifier: Apache-2.0
# Google Benchmarks: one executable per bench/*_bench.cpp, run by `make bench`.
# The planner-side ones link the planner stack alone, so they also build without the simulator
# (SSR_BUILD_SIM=OFF, the arm64 cross-build); the others link eval.
set(planner_benches buffer_bench mapping_bench planner_bench reasoning_bench viewpoint_bench)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  if(name IN_LIST planner_benches)
    set(stack ssr_planning)
  elseif(SSR_BUILD_SIM)
    set(stack ssr_eval)
  else()
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${stack} benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE SSR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  ssr_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
