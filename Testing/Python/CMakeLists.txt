# Filter tests through the Python wrapping, run by Debian's /usr/bin/python3 (the one
# that sees ParaView's vtkmodules). Every Test*.py here is one test; the ones that
# render need a display (./run test provides one Xvfb for the whole ctest).
file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.py")
list(SORT python_tests)
foreach (test_file IN LISTS python_tests)
  get_filename_component(test_name "${test_file}" NAME_WE)
  add_test(NAME "Python.${test_name}"
    COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}" "${test_file}"
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")
  set_tests_properties("Python.${test_name}" PROPERTIES
    ENVIRONMENT "${SHAFTRADIOSITY_TEST_ENVIRONMENT}"
    LABELS "python"
    TIMEOUT 300)
  # The tests that render take the X display one at a time, with ParaView's
  # (Testing/ParaView): a ParaView window opening beside one of them crashed in XSync.
  file(READ "${test_file}" test_source)
  if (test_source MATCHES "render_offscreen")
    set_tests_properties("Python.${test_name}" PROPERTIES RESOURCE_LOCK x-display)
  endif ()
endforeach ()

shaftradiosity_sanitize_tests(INTERPRETER)
