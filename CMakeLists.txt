# ShaftRadiosity: radiosity with shaft-culled ray-cast visibility (Haines & Wallace 1991)
# as a plain C++ engine (Filters/Engine), a VTK module (Filters/VTK), its Python
# wrapping (package `shaftradiosity`) and a ParaView plugin (Plugin/).
#
# Built against Debian's ParaView 5.11 and the VTK 9.2 bundled with it; see
# README.md and ./run for the packages and commands.
cmake_minimum_required(VERSION 3.16)
project(ShaftRadiosity VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Without a build type VTK's test driver turns floating-point exceptions on.
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# ParaView's VTK is MPI-enabled: MPI C must be found before ParaView/VTK.
find_package(MPI REQUIRED COMPONENTS C)
# Plain find_package(ParaView) wants Qt5, GDAL, HDF5... these components are enough.
find_package(ParaView REQUIRED COMPONENTS RemotingServerManager RemotingApplication)

# OpenVDB 10 on Debian ships only a find module (and its FindTBB beside it).
list(APPEND CMAKE_MODULE_PATH "/usr/lib/x86_64-linux-gnu/cmake/OpenVDB")
find_package(OpenVDB REQUIRED)

# Python for tests and the wrapping: always Debian's interpreter (it sees vtkmodules).
set(SHAFTRADIOSITY_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH
  "Python interpreter that imports ParaView's vtkmodules")

# --- Sanitizers and fuzzing: instrument everything built here ----------------
# `./run test-sanitize` (build-sanitize, GCC) and `./run fuzz` (build-fuzz, clang).
# ParaView, VTK and Python are not instrumented: Testing/Sanitizers/ says how tests
# that load our libraries into them are run.
option(SHAFTRADIOSITY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHAFTRADIOSITY_FUZZ "Build the libFuzzer target (clang; instruments for coverage)" OFF)
if (SHAFTRADIOSITY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  if (CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # clang (./run fuzz): UBSan stays recoverable so that Testing/Sanitizers/ubsan.supp
    # applies (TBB header code); ./run sets halt_on_error=1, so every finding not
    # suppressed still stops the run. GCC (./run test-sanitize): any UB halts, no
    # suppression (none was needed).
  else ()
    add_compile_options(-fno-sanitize-recover=undefined)
  endif ()
  add_link_options(-fsanitize=address,undefined)
endif ()
if (SHAFTRADIOSITY_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif ()

# --- The engine: plain C++, no VTK -----------------------------------------------------
add_subdirectory(Filters/Engine)

# --- The VTK module ShaftRadiosity::Filters --------------------------------------------
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Filters/VTK/vtk.module"
  REQUEST_MODULES   ShaftRadiosity::Filters
  PROVIDES_MODULES  shaftradiosity_modules
  ENABLE_TESTS      OFF
  HIDE_MODULES_FROM_CACHE ON)

# INSTALL_HEADERS: the headers, the targets file (ShaftRadiosity::Filters) and the module
# properties go into the install too (CMake/ShaftRadiosityInstall.cmake adds the config).
vtk_module_build(
  MODULES             ${shaftradiosity_modules}
  PACKAGE             ShaftRadiosity
  INSTALL_EXPORT      ShaftRadiosity
  INSTALL_HEADERS     ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/ShaftRadiosity"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/ShaftRadiosity"
  TEST_DIRECTORY_NAME NONE)

# --- Python wrapping: package `shaftradiosity` -----------------------------------------
set(SHAFTRADIOSITY_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3.11/site-packages")
vtk_module_wrap_python(
  MODULES               ${shaftradiosity_modules}
  TARGET                ShaftRadiosity::Python
  PYTHON_PACKAGE        shaftradiosity
  MODULE_DESTINATION    "${SHAFTRADIOSITY_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION   "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION     "${CMAKE_INSTALL_LIBDIR}/cmake/ShaftRadiosity"
  INSTALL_HEADERS       OFF
  BUILD_STATIC          OFF
  INSTALL_EXPORT        ShaftRadiosityPython)

# Without an __init__.py `import shaftradiosity` gives an empty namespace package.
set(shaftradiosity_init_py
  "${CMAKE_BINARY_DIR}/${SHAFTRADIOSITY_PYTHON_DESTINATION}/shaftradiosity/__init__.py")
file(GENERATE OUTPUT "${shaftradiosity_init_py}" CONTENT
"\"\"\"ShaftRadiosity: radiosity with shaft-culled ray-cast visibility, for VTK.\"\"\"
import vtkmodules
from .ShaftRadiosityFilters import *
")
install(FILES "${shaftradiosity_init_py}"
  DESTINATION "${SHAFTRADIOSITY_PYTHON_DESTINATION}/shaftradiosity")

# --- The ParaView plugin ----------------------------------------------------------------
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS  shaftradiosity_plugins
  HIDE_PLUGINS_FROM_CACHE ON)

paraview_plugin_build(
  PLUGINS              ${shaftradiosity_plugins}
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  TARGET               ShaftRadiosity::Plugins
  INSTALL_HEADERS      OFF
  DISABLE_XML_DOCUMENTATION ON)

# --- Install: find_package(ShaftRadiosity) ---------------------------------------------
include(CMake/ShaftRadiosityInstall.cmake)

# --- Tests ------------------------------------------------------------------------------
include(CTest)
enable_testing()
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
