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

# Examples/cornell_box.pvsm opened in the GUI: its screenshot must show the lit box.
if (PARAVIEW_EXECUTABLE)
  add_test(NAME ParaView.GUI.StateFile
    COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunGuiScript.py"
      "${PARAVIEW_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/GuiLoadState.py"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/ParaViewGUIState.marker")
  set_tests_properties(ParaView.GUI.StateFile PROPERTIES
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

# The filters under MPI: mpirun -np 2 and 3 pvbatch --sym against a serial pvbatch run
# (RunMpiTest.py says what it compares). OpenMPI's launcher, which ParaView is built with.
find_program(SHAFTRADIOSITY_MPIEXEC NAMES mpiexec.openmpi mpiexec mpirun
  HINTS /usr/bin ${MPIEXEC_EXECUTABLE})
if (PVBATCH_EXECUTABLE AND SHAFTRADIOSITY_MPIEXEC)
  add_test(NAME ParaView.MPI
    COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunMpiTest.py"
      "${PVBATCH_EXECUTABLE}" "${SHAFTRADIOSITY_MPIEXEC}" "${plugin_file}"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/mpi")
  set_tests_properties(ParaView.MPI PROPERTIES
    LABELS "paraview;mpi" TIMEOUT 600
    ENVIRONMENT "${SHAFTRADIOSITY_TEST_ENVIRONMENT}")
endif ()

# The plugin's proxies, one test per Test*.py here (run by /usr/bin/python3, which starts
# pvpython on a script; srtesting.py comes from ../Python).
file(GLOB paraview_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.py")
list(SORT paraview_tests)
set(paraview_test_environment ${SHAFTRADIOSITY_TEST_ENVIRONMENT})
list(FILTER paraview_test_environment EXCLUDE REGEX "^PYTHONPATH=")
list(APPEND paraview_test_environment
  "PYTHONPATH=${SHAFTRADIOSITY_SITE_PACKAGES}:${PROJECT_SOURCE_DIR}/Testing/Python")
foreach (test_file IN LISTS paraview_tests)
  get_filename_component(test_name "${test_file}" NAME_WE)
  add_test(NAME "ParaView.${test_name}"
    COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}" "${test_file}"
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")
  set_tests_properties("ParaView.${test_name}" PROPERTIES
    ENVIRONMENT "${paraview_test_environment}"
    LABELS "paraview"
    TIMEOUT 300)
endforeach ()

# The first Apply in the GUI shows the lit scene: a photograph of the whole window
# (xwd -root, Debian's x11-apps), checked for the red and green walls and the light.
if (PARAVIEW_EXECUTABLE)
  add_test(NAME ParaView.GUI.FirstApplyScreenshot
    COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/GuiScreenshot.py"
      "${PARAVIEW_EXECUTABLE}" "${CMAKE_BINARY_DIR}/Testing/Temporary")
  set_tests_properties(ParaView.GUI.FirstApplyScreenshot PROPERTIES
    LABELS "paraview" TIMEOUT 300
    ENVIRONMENT "${SHAFTRADIOSITY_TEST_ENVIRONMENT}")
endif ()
shaftradiosity_sanitize_tests(INTERPRETER)

# ParaView's windows one at a time on the shared X display: under ctest -j on a loaded
# machine, two of them starting together have failed to get a window
# (vtkXOpenGLRenderWindow::CreateAWindow aborting), a flake of the display, not of the
# plugin. The other tests still run beside them.
get_property(paraview_test_names DIRECTORY PROPERTY TESTS)
set_tests_properties(${paraview_test_names} PROPERTIES RESOURCE_LOCK x-display)
