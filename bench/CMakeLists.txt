# Speed: per-kernel device time of the effect (median after warm-up, OpenCL profiling events).
add_executable(ssao_bench bench_effect.cpp)
target_link_libraries(ssao_bench PRIVATE ssao_internal ssao_bench_frame)

# Accuracy: error against ground truth per scene and mode, as Markdown tables.
add_executable(ssao_accuracy accuracy.cpp)
target_link_libraries(ssao_accuracy PRIVATE ssao_internal ssao_scene nlohmann_json::nlohmann_json)

# The bench's analytic frame and its timing, shared by ssao_bench and ssao_sweep.
add_library(ssao_bench_frame STATIC bench_frame.cpp)
target_include_directories(ssao_bench_frame PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ssao_bench_frame PUBLIC ssao_internal ssao_analytic_scene)

# Speed against accuracy of every configuration, with the roofline and the charts (gnuplot).
# bench/roofline.cl is embedded as a string, after the kernels' own hash and sky predicate
# (cl/hash.h, cl/sky.h), and built at run time.
file(READ ${CMAKE_SOURCE_DIR}/cl/hash.h SSAO_ROOFLINE_HASH)
file(READ ${CMAKE_SOURCE_DIR}/cl/sky.h SSAO_ROOFLINE_SKY)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/roofline.cl SSAO_ROOFLINE_BODY)
set(SSAO_ROOFLINE_CL "${SSAO_ROOFLINE_HASH}${SSAO_ROOFLINE_SKY}${SSAO_ROOFLINE_BODY}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/roofline_cl.hpp
     CONTENT "#pragma once\n// bench/roofline.cl\nconstexpr const char* kRooflineSource = R\"CL(${SSAO_ROOFLINE_CL})CL\";\n"
     @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/roofline.cl
             ${CMAKE_SOURCE_DIR}/cl/hash.h ${CMAKE_SOURCE_DIR}/cl/sky.h)
add_executable(ssao_sweep sweep.cpp sweep_configs.cpp sweep_timing.cpp sweep_accuracy.cpp
                          ground_truth.cpp roofline.cpp sweep_result.cpp sweep_output.cpp
                          sweep_charts.cpp progress.cpp)
target_include_directories(ssao_sweep PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ssao_sweep PRIVATE ssao_bench_frame ssao_internal ssao_scene
                                         nlohmann_json::nlohmann_json)
target_compile_definitions(ssao_sweep PRIVATE SSAO_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
                           SSAO_BENCH_OUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/out"
                           SSAO_GNUPLOT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/gnuplot")

# The sweep in --quick mode, its outputs checked (label "bench"), so that it keeps working.
if(SSAO_BUILD_TESTS)
  add_test(NAME bench.sweep_quick
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.sh $<TARGET_FILE:ssao_sweep>)
  set_tests_properties(bench.sweep_quick PROPERTIES LABELS bench TIMEOUT 300 ENVIRONMENT
                       "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache;SSAO_KERNEL_CACHE=${CMAKE_BINARY_DIR}/kernel-cache")
  # The sequence cost and the single-run breakdown on a few frames, so that both keep working.
  add_test(NAME bench.sequence_cost
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sequence_cost.sh $<TARGET_FILE:ssao_cli> 5)
  add_test(NAME bench.single_run_breakdown
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/single_run_breakdown.sh $<TARGET_FILE:ssao_cli>
                   ${CMAKE_SOURCE_DIR}/data/blender/sphere_on_floor.exr 2)
  add_test(NAME bench.input
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_input.sh $<TARGET_FILE:ssao_bench>
                   ${CMAKE_SOURCE_DIR}/data/blender/sphere_on_floor.exr)
  set_tests_properties(bench.sequence_cost bench.single_run_breakdown bench.input PROPERTIES LABELS bench
                       TIMEOUT 300 ENVIRONMENT
                       "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache;SSAO_KERNEL_CACHE=${CMAKE_BINARY_DIR}/kernel-cache")
endif()
