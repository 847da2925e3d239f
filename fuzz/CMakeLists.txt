# libFuzzer targets (SSAO_BUILD_FUZZ): the top level builds everything with ASan, UBSan and
# fuzzer-no-link instrumentation; the targets add libFuzzer's main. Run them with fuzz/run.sh.
set(SSAO_FUZZ_TARGETS fuzz_exr_camera fuzz_camera_json fuzz_scene_json fuzz_set)
foreach(target IN LISTS SSAO_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ssao_internal ssao_scene)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

add_executable(ssao_fuzz_seeds make_seeds.cpp)
target_link_libraries(ssao_fuzz_seeds PRIVATE ssao_internal OpenEXR::OpenEXR)
add_custom_target(fuzz_all DEPENDS ${SSAO_FUZZ_TARGETS} ssao_fuzz_seeds)
