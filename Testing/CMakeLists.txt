# Tests. Engine tests (GoogleTest, no VTK) in Unit/, filter tests through the Python
# wrapping in Python/, plugin load tests in ParaView/. Benchmarks carry the label
# `bench` and are left out of `./run test`.

# Environment for anything that imports the build's `shaftradiosity` package or loads
# the plugin.
set(SHAFTRADIOSITY_SITE_PACKAGES "${CMAKE_BINARY_DIR}/${SHAFTRADIOSITY_PYTHON_DESTINATION}")
set(SHAFTRADIOSITY_PLUGIN_DIR
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/ShaftRadiosity")
set(SHAFTRADIOSITY_TEST_ENVIRONMENT
  "PYTHONPATH=${SHAFTRADIOSITY_SITE_PACKAGES}"
  "PV_PLUGIN_PATH=${SHAFTRADIOSITY_PLUGIN_DIR}"
  "SHAFTRADIOSITY_PLUGIN_DIR=${SHAFTRADIOSITY_PLUGIN_DIR}"
  "SHAFTRADIOSITY_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "SHAFTRADIOSITY_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")

add_subdirectory(Unit)
add_subdirectory(Python)
add_subdirectory(ParaView)
add_subdirectory(Fuzz)
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Cxx/CMakeLists.txt")
  add_subdirectory(Cxx)
endif ()
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Benchmark/CMakeLists.txt")
  add_subdirectory(Benchmark)
endif ()
