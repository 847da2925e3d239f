find_package(GTest REQUIRED)
include(GoogleTest)

add_library(ssao_test_support STATIC support/cl_test_env.cpp support/test_inputs.cpp
                                     support/effect_runner.cpp support/scene_frame.cpp
                                     support/cli_runner.cpp support/bytes.cpp
                                     support/temp_dir.cpp support/cli_fixture.cpp)
target_include_directories(ssao_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(ssao_test_support PUBLIC ssao_internal ssao_analytic_scene ssao_scene GTest::gtest
                                               nlohmann_json::nlohmann_json
                                        PRIVATE OpenEXR::OpenEXR)
target_compile_definitions(ssao_test_support PRIVATE SSAO_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
                                                      SSAO_CLI="$<TARGET_FILE:ssao_cli>")

file(GLOB SSAO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp)
add_executable(ssao_tests ${SSAO_TEST_SOURCES})
target_link_libraries(ssao_tests PRIVATE ssao_test_support ssao_scene GTest::gtest_main OpenEXR::OpenEXR
                                         PNG::PNG nlohmann_json::nlohmann_json)
target_compile_definitions(ssao_tests PRIVATE SSAO_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
                                              SSAO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                              SSAO_CLI="$<TARGET_FILE:ssao_cli>")
add_dependencies(ssao_tests ssao_cli)

# PoCL and the program cache write compiled kernels: inside the build tree, or inside another
# build of the same kernels (tests/sanitize.sh points its build at build/, whose tests have
# compiled them already: the sanitizers do not change what runs on the device).
set(SSAO_KERNEL_CACHE_ROOT ${CMAKE_BINARY_DIR} CACHE PATH
    "Directory holding the tests' pocl-cache/ and kernel-cache/")
set(SSAO_TEST_ENV POCL_CACHE_DIR=${SSAO_KERNEL_CACHE_ROOT}/pocl-cache
                  SSAO_KERNEL_CACHE=${SSAO_KERNEL_CACHE_ROOT}/kernel-cache)
gtest_discover_tests(ssao_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${SSAO_TEST_ENV}")

# The same kernel tests on tiny images under Oclgrind (label "oclgrind"), when it is installed.
find_program(OCLGRIND oclgrind)
if(OCLGRIND)
  add_test(NAME oclgrind.kernels
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oclgrind_check.sh $<TARGET_FILE:ssao_tests>
                   ${CMAKE_BINARY_DIR}/oclgrind.log)
  set_tests_properties(oclgrind.kernels PROPERTIES LABELS oclgrind ENVIRONMENT
                       "SSAO_KERNEL_CACHE=${CMAKE_BINARY_DIR}/kernel-cache-oclgrind")
endif()

# The kernel and mode tests and the effect on the caller's buffers on a second OpenCL stack,
# Mesa's rusticl on llvmpipe, when its ICD is installed (label "rusticl"): OpenCL C through
# clang, SPIR-V and NIR, the path Mesa takes on Intel and AMD GPUs. The full-HD kernel cases
# run the same code as the smaller sizes.
if(EXISTS /etc/OpenCL/vendors/rusticl.icd)
  set(SSAO_RUSTICL_ENV ${SSAO_TEST_ENV} RUSTICL_ENABLE=llvmpipe SSAO_DEVICE=llvmpipe)
  set(SSAO_RUSTICL_TESTS Sizes/* Modes/* CApi.* CliUsage.EmptySsaoDeviceIsIgnored
                         CliRender.TimingsAreMeasuredOrNullOnRusticl)
  list(JOIN SSAO_RUSTICL_TESTS ":" SSAO_RUSTICL_FILTER)
  add_test(NAME rusticl.kernels_and_modes
           COMMAND ssao_tests --gtest_brief=1 --gtest_filter=${SSAO_RUSTICL_FILTER}:-*1921x1081*)
  add_test(NAME rusticl.device_buffers COMMAND ssao_engine_tests --gtest_brief=1)
  set_tests_properties(rusticl.kernels_and_modes rusticl.device_buffers PROPERTIES
                       LABELS rusticl ENVIRONMENT "${SSAO_RUSTICL_ENV}")
endif()

# The installed package as a program embedding the library uses it (label "install").
add_test(NAME install.package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${CMAKE_BINARY_DIR} ${CMAKE_COMMAND})
set_tests_properties(install.package PROPERTIES LABELS install TIMEOUT 600
                     ENVIRONMENT "${SSAO_TEST_ENV}")
add_subdirectory(stability)

# The effect on the caller's context, queue and buffers: its own program, since cl_calls.cpp
# replaces the OpenCL entry points it counts for the whole executable.
add_executable(ssao_engine_tests engine/test_device_buffers.cpp engine/cl_calls.cpp)
target_link_libraries(ssao_engine_tests PRIVATE ssao_test_support GTest::gtest_main ${CMAKE_DL_LIBS})
gtest_discover_tests(ssao_engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${SSAO_TEST_ENV}")
