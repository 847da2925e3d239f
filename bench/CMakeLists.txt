# Speed: per-kernel device time of the effect (median after warm-up, OpenCL profiling events).
add_executable(ssao_bench bench_effect.cpp)
target_link_libraries(ssao_bench PRIVATE ssao ssao_internal ssao_analytic_scene)

# Accuracy: error against ground truth per scene and mode, as Markdown tables.
add_executable(ssao_accuracy accuracy.cpp)
target_link_libraries(ssao_accuracy PRIVATE ssao ssao_internal ssao_scene nlohmann_json::nlohmann_json)
