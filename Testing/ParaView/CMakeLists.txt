# The plugin loads in pvpython, pvbatch and the paraview GUI, and its proxies run.
find_program(PVPYTHON_EXECUTABLE NAMES pvpython HINTS /usr/bin)
find_program(PVBATCH_EXECUTABLE NAMES pvbatch HINTS /usr/bin)
find_program(PARAVIEW_EXECUTABLE NAMES paraview HINTS /usr/bin)

set(plugin_file "${SHAFTRADIOSITY_PLUGIN_DIR}/ShaftRadiosity.so")
set(script "${CMAKE_CURRENT_SOURCE_DIR}/PluginPipeline.py")

# Explicit LoadPlugin, no PV_PLUGIN_PATH.
if (PVPYTHON_EXECUTABLE)
  add_test(NAME ParaView.pvpython.LoadPlugin
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering "${script}" --load "${plugin_file}")
  set_tests_properties(ParaView.pvpython.LoadPlugin PROPERTIES
    LABELS "paraview" TIMEOUT 300
    ENVIRONMENT "PV_PLUGIN_PATH=")
endif ()

# Autoload through PV_PLUGIN_PATH.
if (PVBATCH_EXECUTABLE)
  add_test(NAME ParaView.pvbatch.AutoLoad
    COMMAND "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering "${script}")
  set_tests_properties(ParaView.pvbatch.AutoLoad PROPERTIES
    LABELS "paraview" TIMEOUT 300
    ENVIRONMENT "${SHAFTRADIOSITY_TEST_ENVIRONMENT}")
endif ()

# The GUI: --script exits 0 even when the script fails, so the script leaves a
# marker file and the driver checks it.
if (PARAVIEW_EXECUTABLE)
  add_test(NAME ParaView.GUI.AutoLoad
    COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunGuiScript.py"
      "${PARAVIEW_EXECUTABLE}" "${script}"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/ParaViewGUI.marker")
  set_tests_properties(ParaView.GUI.AutoLoad PROPERTIES
    LABELS "paraview" TIMEOUT 300
    ENVIRONMENT "${SHAFTRADIOSITY_TEST_ENVIRONMENT}")
endif ()

# The ParaView example as a user runs it, and a look at its picture.
if (PVPYTHON_EXECUTABLE)
  add_test(NAME ParaView.pvpython.ExampleScreenshot
    COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/ExampleScreenshot.py"
      "${PVPYTHON_EXECUTABLE}" "${CMAKE_BINARY_DIR}/Testing/Temporary")
  set_tests_properties(ParaView.pvpython.ExampleScreenshot PROPERTIES
    LABELS "paraview" TIMEOUT 300
    ENVIRONMENT "${SHAFTRADIOSITY_TEST_ENVIRONMENT}")
endif ()

shaftradiosity_sanitize_tests(INTERPRETER)
