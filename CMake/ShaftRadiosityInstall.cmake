# `cmake --install`: the CMake package files of ShaftRadiosity (included from the
# top-level CMakeLists.txt after the module, the wrapping and the plugin are set up).
# The module's library, headers and targets file are installed by vtk_module_build
# (INSTALL_EXPORT ShaftRadiosity), the Python package by vtk_module_wrap_python and the
# __init__.py rule, the plugin by paraview_plugin_build. Here: the config and version
# files that make find_package(ShaftRadiosity) work on top of those.
include(CMakePackageConfigHelpers)

set(SHAFTRADIOSITY_INSTALL_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/ShaftRadiosity")
set(SHAFTRADIOSITY_INSTALL_HEADERS_DIR "${CMAKE_INSTALL_INCLUDEDIR}/ShaftRadiosity")
set(SHAFTRADIOSITY_INSTALL_PLUGIN_DIR
  "${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/ShaftRadiosity")

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/ShaftRadiosityConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/CMakeFiles/ShaftRadiosityConfig.cmake"
  INSTALL_DESTINATION "${SHAFTRADIOSITY_INSTALL_CMAKE_DIR}"
  PATH_VARS SHAFTRADIOSITY_INSTALL_HEADERS_DIR SHAFTRADIOSITY_INSTALL_PLUGIN_DIR
    SHAFTRADIOSITY_PYTHON_DESTINATION)
# 0.x: a minor version may change the API, so only the same minor version matches.
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/CMakeFiles/ShaftRadiosityConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES
    "${CMAKE_BINARY_DIR}/CMakeFiles/ShaftRadiosityConfig.cmake"
    "${CMAKE_BINARY_DIR}/CMakeFiles/ShaftRadiosityConfigVersion.cmake"
  DESTINATION "${SHAFTRADIOSITY_INSTALL_CMAKE_DIR}"
  COMPONENT development)
