# The install as a user gets it: `cmake --install` into a fresh prefix (the fixture
# Install.Prefix), then the C++ example built against the installed CMake package, the
# installed Python package and the installed plugin, each with nothing of the build
# tree in reach (no build PYTHONPATH or PV_PLUGIN_PATH; the checks also look at what
# each process loaded).
if (SHAFTRADIOSITY_SANITIZE)
  # An instrumented module library would need the example built and run instrumented
  # too; these tests check the packaging, which the plain build covers.
  return ()
endif ()

set(install_prefix "${CMAKE_BINARY_DIR}/Testing/Temporary/install-prefix")
set(install_work "${CMAKE_BINARY_DIR}/Testing/Temporary/install-work")
file(MAKE_DIRECTORY "${install_work}")
set(install_plugin_dir
  "${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/ShaftRadiosity")
set(installed_site_packages "${install_prefix}/${SHAFTRADIOSITY_PYTHON_DESTINATION}")
# Only the installed package and these helpers: the build tree's package is out of reach.
set(install_test_environment
  "PYTHONPATH=${installed_site_packages}:${CMAKE_CURRENT_SOURCE_DIR}"
  "PV_PLUGIN_PATH="
  "LD_LIBRARY_PATH=")

add_test(NAME Install.Prefix
  COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/InstallPrefix.py"
    "${CMAKE_COMMAND}" "${CMAKE_BINARY_DIR}" "${install_prefix}"
    "${CMAKE_INSTALL_LIBDIR}" "${install_plugin_dir}" "${SHAFTRADIOSITY_PYTHON_DESTINATION}"
    "${CMAKE_CXX_COMPILER}"
    "$<TARGET_PROPERTY:VTK::CommonExecutionModel,INTERFACE_INCLUDE_DIRECTORIES>")
set_tests_properties(Install.Prefix PROPERTIES
  FIXTURES_SETUP ShaftRadiosityInstall
  LABELS "install" TIMEOUT 300)

add_test(NAME Install.CxxExample
  COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestInstalledCxxExample.py"
    "${CMAKE_COMMAND}" "${CMAKE_GENERATOR}" "${CMAKE_CXX_COMPILER}" "${install_prefix}"
    "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}" "${install_work}")

add_test(NAME Install.Python
  COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestInstalledPython.py" "${install_prefix}" "${CMAKE_BINARY_DIR}")
set_tests_properties(Install.CxxExample Install.Python PROPERTIES
  FIXTURES_REQUIRED ShaftRadiosityInstall
  ENVIRONMENT "${install_test_environment}"
  LABELS "install" TIMEOUT 600)

# The plugin through PV_PLUGIN_PATH, both ways README documents: the plugin's own
# folder, and the plugins folder above it (ParaView loads <dir>/<name>/<name>.so).
find_program(PVPYTHON_EXECUTABLE NAMES pvpython HINTS /usr/bin)
if (PVPYTHON_EXECUTABLE)
  foreach (variant IN ITEMS PluginFolder PluginsFolder)
    if (variant STREQUAL "PluginFolder")
      set(plugin_path "${install_prefix}/${install_plugin_dir}")
    else ()
      get_filename_component(plugin_path "${install_prefix}/${install_plugin_dir}" DIRECTORY)
    endif ()
    add_test(NAME "Install.pvpython.${variant}"
      COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/InstalledPluginPipeline.py"
        "${install_prefix}" "${CMAKE_BINARY_DIR}")
    set(environment ${install_test_environment})
    list(FILTER environment EXCLUDE REGEX "^PV_PLUGIN_PATH=")
    list(APPEND environment "PV_PLUGIN_PATH=${plugin_path}")
    set_tests_properties("Install.pvpython.${variant}" PROPERTIES
      FIXTURES_REQUIRED ShaftRadiosityInstall
      ENVIRONMENT "${environment}"
      LABELS "install;paraview" TIMEOUT 300)
  endforeach ()
endif ()
