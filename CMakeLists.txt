cmake_minimum_required(VERSION 3.25)
project(ssao VERSION 0.1.0 LANGUAGES CXX)

option(SSAO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SSAO_BUILD_BENCH "Build the benchmark" ON)
option(BUILD_SHARED_LIBS "Build libssao as a shared library" OFF)
option(SSAO_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SSAO_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; ASan and UBSan)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# Undefined behaviour aborts instead of printing and going on, so that a test or fuzz run fails.
set(SSAO_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
if(SSAO_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SSAO_BUILD_FUZZ needs clang for libFuzzer, not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure a new build directory with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  list(APPEND SSAO_SANITIZER_FLAGS -fsanitize=fuzzer-no-link)
endif()
if(SSAO_SANITIZE OR SSAO_BUILD_FUZZ)
  add_compile_options(${SSAO_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 reports std::function inside libstdc++'s <regex> as maybe uninitialized once the
  # sanitizers instrument it: a false positive that would hide real warnings.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
include(GNUInstallDirs)

find_package(OpenCL REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)  # mesh files in scenes

# Kernels are cl/*.cl files; their #include "*.h" lines are inlined and the result embedded
# as string constants, so the library never reads kernels from the working directory.
file(GLOB SSAO_CL_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cl/*.cl ${CMAKE_SOURCE_DIR}/cl/*.h)
set(SSAO_EMBEDDED ${CMAKE_BINARY_DIR}/generated/embedded_kernels.cpp)
add_custom_command(
  OUTPUT ${SSAO_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DCL_DIR=${CMAKE_SOURCE_DIR}/cl -DOUTPUT=${SSAO_EMBEDDED}
          -P ${CMAKE_SOURCE_DIR}/cmake/EmbedKernels.cmake
  DEPENDS ${SSAO_CL_FILES} ${CMAKE_SOURCE_DIR}/cmake/EmbedKernels.cmake
  COMMENT "Embedding OpenCL kernels")

# The library: host/include/ssao is its public API; host/src/<part>/ the parts behind it.
file(GLOB SSAO_LIB_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/host/src/config/*.cpp ${CMAKE_SOURCE_DIR}/host/src/frame/*.cpp
     ${CMAKE_SOURCE_DIR}/host/src/opencl/*.cpp ${CMAKE_SOURCE_DIR}/host/src/reference/*.cpp
     ${CMAKE_SOURCE_DIR}/host/src/io/*.cpp ${CMAKE_SOURCE_DIR}/host/src/metrics/*.cpp
     ${CMAKE_SOURCE_DIR}/host/src/c_api/*.cpp)
# The library's objects, compiled once with hidden visibility: only what the public headers
# declare between SSAO_PUBLIC_BEGIN and SSAO_PUBLIC_END (ssao/export.hpp) is exported from a
# shared libssao. Position-independent either way, so that the static archive links into an
# engine's own shared modules too.
add_library(ssao_objects OBJECT ${SSAO_LIB_SOURCES} ${SSAO_EMBEDDED})
set_target_properties(ssao_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
                                              CXX_VISIBILITY_PRESET hidden
                                              VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(ssao_objects PUBLIC ${CMAKE_SOURCE_DIR}/host/include
                                        PRIVATE ${CMAKE_SOURCE_DIR}/host/src ${CMAKE_SOURCE_DIR}/cl)
# OpenCL 1.2 for <CL/cl.h> (the C API) and the C++ wrapper alike.
set(SSAO_CL_HPP_DEFINITIONS CL_TARGET_OPENCL_VERSION=120 CL_HPP_TARGET_OPENCL_VERSION=120
                            CL_HPP_MINIMUM_OPENCL_VERSION=120 CL_HPP_ENABLE_EXCEPTIONS)
target_compile_definitions(ssao_objects PUBLIC ${SSAO_CL_HPP_DEFINITIONS})
target_link_libraries(ssao_objects PUBLIC OpenCL::OpenCL glm::glm OpenEXR::OpenEXR PNG::PNG
                                          nlohmann_json::nlohmann_json Threads::Threads)

# What a library user links: static or shared by BUILD_SHARED_LIBS.
add_library(ssao $<TARGET_OBJECTS:ssao_objects>)
add_library(ssao::ssao ALIAS ssao)
set_target_properties(ssao PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(ssao PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/host/include>
                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(ssao PUBLIC ${SSAO_CL_HPP_DEFINITIONS})
# nlohmann_json is header-only and used inside the library alone: the installed package does
# not ask its users for it.
target_link_libraries(ssao PUBLIC OpenCL::OpenCL glm::glm
                           PRIVATE OpenEXR::OpenEXR PNG::PNG Threads::Threads ${CMAKE_DL_LIBS})

# The same objects as a static library with the private headers, for the project's own tools
# and tests (the CLI, kernel launchers, the reference, the planner): every symbol, whatever
# BUILD_SHARED_LIBS is.
add_library(ssao_internal STATIC $<TARGET_OBJECTS:ssao_objects>)
target_include_directories(ssao_internal PUBLIC ${CMAKE_SOURCE_DIR}/host/include
                                                ${CMAKE_SOURCE_DIR}/host/src ${CMAKE_SOURCE_DIR}/cl)
target_compile_definitions(ssao_internal PUBLIC ${SSAO_CL_HPP_DEFINITIONS})
target_link_libraries(ssao_internal PUBLIC OpenCL::OpenCL glm::glm OpenEXR::OpenEXR PNG::PNG
                                           Threads::Threads ${CMAKE_DL_LIBS})

# Analytic scenes and their ray-traced ground truth (Embree): ssao scene, the accuracy tests.
file(GLOB SSAO_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/host/src/scene/*.cpp)
add_library(ssao_scene STATIC ${SSAO_SCENE_SOURCES})
target_include_directories(ssao_scene PUBLIC ${CMAKE_SOURCE_DIR}/host/include
                                      PRIVATE ${CMAKE_SOURCE_DIR}/host/src)
target_link_libraries(ssao_scene PUBLIC ssao_internal glm::glm PRIVATE embree assimp::assimp
                                        nlohmann_json::nlohmann_json Threads::Threads)

# Analytic G-buffers (planes, spheres) rasterised exactly: the bench's frame and the tests'.
add_library(ssao_analytic_scene STATIC ${CMAKE_SOURCE_DIR}/host/src/scene/analytic/analytic_scene.cpp)
target_include_directories(ssao_analytic_scene PUBLIC ${CMAKE_SOURCE_DIR}/host/src/scene/analytic)
target_link_libraries(ssao_analytic_scene PUBLIC ssao_internal)

file(GLOB SSAO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/host/cli/*.cpp)
add_executable(ssao_cli ${SSAO_CLI_SOURCES})
set_target_properties(ssao_cli PROPERTIES OUTPUT_NAME ssao)
target_include_directories(ssao_cli PRIVATE ${CMAKE_SOURCE_DIR}/host/cli)
target_link_libraries(ssao_cli PRIVATE ssao_internal ssao_scene nlohmann_json::nlohmann_json)

include(cmake/Install.cmake)

if(SSAO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SSAO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SSAO_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
