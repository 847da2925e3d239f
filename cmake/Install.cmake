# What `cmake --install` puts under the prefix: the public headers, libssao, the ssao tool, a
# CMake package (find_package(ssao CONFIG) -> ssao::ssao) and ssao.pc for pkg-config. The
# project's own helpers (ssao_scene, ssao_internal, tests, bench) stay in the build tree.
include(CMakePackageConfigHelpers)

set(SSAO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ssao)
get_target_property(SSAO_LIBRARY_TYPE ssao TYPE)

install(DIRECTORY ${CMAKE_SOURCE_DIR}/host/include/ssao DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
install(TARGETS ssao EXPORT ssaoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The tool finds a shared libssao beside it, wherever the prefix is moved.
set_target_properties(ssao_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS ssao_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(EXPORT ssaoTargets NAMESPACE ssao:: DESTINATION ${SSAO_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/ssaoConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/generated/ssaoConfig.cmake
                              INSTALL_DESTINATION ${SSAO_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/generated/ssaoConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/generated/ssaoConfig.cmake
              ${CMAKE_BINARY_DIR}/generated/ssaoConfigVersion.cmake
        DESTINATION ${SSAO_CMAKE_DIR})

# ssao.pc locates the prefix from its own directory (${pcfiledir}), so it stays right for
# `cmake --install --prefix` and for a moved prefix. Its Cflags carry the CL_* definitions
# of the target; a static libssao also lists what it links (the C++ runtime too, for C programs).
file(RELATIVE_PATH SSAO_PC_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" SSAO_PC_PREFIX "${SSAO_PC_PREFIX}")
if(SSAO_LIBRARY_TYPE STREQUAL "STATIC_LIBRARY")
  set(SSAO_PC_REQUIRES_PRIVATE "Requires.private: OpenEXR libpng")
  set(SSAO_PC_LIBS_PRIVATE "Libs.private: -lstdc++ -lm -pthread -ldl")
else()
  set(SSAO_PC_REQUIRES_PRIVATE "")
  set(SSAO_PC_LIBS_PRIVATE "")
endif()
get_target_property(SSAO_PC_DEFINITIONS ssao INTERFACE_COMPILE_DEFINITIONS)
list(TRANSFORM SSAO_PC_DEFINITIONS PREPEND "-D")
list(JOIN SSAO_PC_DEFINITIONS " " SSAO_PC_DEFINITIONS)
configure_file(${CMAKE_SOURCE_DIR}/cmake/ssao.pc.in ${CMAKE_BINARY_DIR}/generated/ssao.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/generated/ssao.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
