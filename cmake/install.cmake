# `cmake --install build --prefix P`: P/bin/brdfgen (templates embedded), the CMake package
# P/lib/cmake/brdfgen/ (brdfgen::brdfgen, brdfgen_add_include), the docs in P/share/doc/brdfgen.
# The golden includes are not installed: they are brdfgen's regression fixtures; an engine
# generates its includes in its own build (brdfgen_add_include), the same bytes for the same
# brdfgen version, so no copy can go stale. `cpack -G DEB` in the build tree makes a .deb.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# A vendored brdfgen (add_subdirectory) installs nothing into its engine's install by default.
option(BRDFGEN_INSTALL "install brdfgen (the CLI, the CMake package, the docs)" ${PROJECT_IS_TOP_LEVEL})
if(NOT BRDFGEN_INSTALL)
  return()
endif()

set(BRDFGEN_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/brdfgen" CACHE STRING
    "where the CMake package is installed, relative to the prefix")
install(TARGETS brdfgen EXPORT brdfgenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT brdfgenTargets NAMESPACE brdfgen:: DESTINATION ${BRDFGEN_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/brdfgenConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/brdfgenConfig.cmake INSTALL_DESTINATION ${BRDFGEN_CMAKE_DIR})
# 0.x: a minor version may change the include's contract, so only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/brdfgenConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/brdfgenConfig.cmake ${PROJECT_BINARY_DIR}/brdfgenConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/brdfgenFunctions.cmake
        DESTINATION ${BRDFGEN_CMAKE_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples
        FILES_MATCHING PATTERN "*.toml")

# The .deb: run-time dependencies from dpkg-shlibdeps (libvulkan1, libfmt9, libegl1, ...), and
# a Vulkan driver recommended (lavapipe, in mesa-vulkan-drivers, is what `check` runs on by default).
if(PROJECT_IS_TOP_LEVEL)
  set(CPACK_PACKAGE_NAME brdfgen)
  set(CPACK_PACKAGE_VENDOR "brdfgen")
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "BRDF shader includes (GLSL/HLSL), generated, compiled and checked on a device")
  set(CPACK_PACKAGE_CONTACT "brdfgen maintainers <brdfgen@localhost>")
  set(CPACK_GENERATOR DEB)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PACKAGE_SECTION devel)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "mesa-vulkan-drivers")
  set(CPACK_DEBIAN_PACKAGE_SUGGESTS "glslang-tools")
  set(CPACK_STRIP_FILES ON)
  include(CPack)
endif()
