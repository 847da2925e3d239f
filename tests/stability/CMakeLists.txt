# The stability suite: ssao_stability prints the table of failure cases x methods and modes;
# ctest runs it once per group (label "stability"), so that ctest -j runs them side by side.
# A group is a file case_GROUP.cpp, its cases tagged with SSAO_STABILITY_GROUP.
file(GLOB SSAO_STABILITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ssao_stability ${SSAO_STABILITY_SOURCES})
target_link_libraries(ssao_stability PRIVATE ssao_internal ssao_scene ssao_test_support)
target_compile_definitions(ssao_stability PRIVATE SSAO_DATA_DIR="${CMAKE_SOURCE_DIR}/data")

# Every group needs the kernels of every mode: built once, before them.
add_test(NAME stability.build_kernels COMMAND ssao_stability --build)
set_tests_properties(stability.build_kernels PROPERTIES LABELS stability TIMEOUT 600
                     FIXTURES_SETUP stability_kernels ENVIRONMENT "${SSAO_TEST_ENV}")

file(GLOB SSAO_STABILITY_GROUP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/case_*.cpp)
foreach(source ${SSAO_STABILITY_GROUP_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "^case_" "" group ${name})
  set_source_files_properties(${source} PROPERTIES COMPILE_DEFINITIONS SSAO_STABILITY_GROUP="${group}")
  add_test(NAME stability.${group} COMMAND ssao_stability --group ${group})
  set_tests_properties(stability.${group} PROPERTIES LABELS stability TIMEOUT 300
                       FIXTURES_REQUIRED stability_kernels ENVIRONMENT "${SSAO_TEST_ENV}")
endforeach()

# The thresholds can fail: with the blur's depth test off, the ledge's leak rows must fail.
add_test(NAME stability.can_fail
         COMMAND ssao_stability --group discontinuity --set BlurDepthSensitivity=0)
set_tests_properties(stability.can_fail PROPERTIES LABELS stability TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "occluded ledge[^\n]*FAIL"
                     FIXTURES_REQUIRED stability_kernels ENVIRONMENT "${SSAO_TEST_ENV}")

# Its own errors: an unknown group and an unknown --set name, each named in one line.
add_test(NAME stability.unknown_group COMMAND ssao_stability --group no_such_group)
set_tests_properties(stability.unknown_group PROPERTIES LABELS stability
                     PASS_REGULAR_EXPRESSION "no group named 'no_such_group'")
add_test(NAME stability.unknown_setting COMMAND ssao_stability --group grazing --set NoSuchField=1)
set_tests_properties(stability.unknown_setting PROPERTIES LABELS stability
                     PASS_REGULAR_EXPRESSION "unknown name 'NoSuchField'"
                     ENVIRONMENT "${SSAO_TEST_ENV}")
