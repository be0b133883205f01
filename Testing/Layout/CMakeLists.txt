# The engine's folders are its layers: no include goes up a floor (CheckEngineLayout.py).
add_test(NAME Layout.EngineIncludesGoDownward
  COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/CheckEngineLayout.py"
    "${PROJECT_SOURCE_DIR}")
set_tests_properties(Layout.EngineIncludesGoDownward PROPERTIES LABELS "python" TIMEOUT 60)
# ARCHITECTURE.md names every engine file under its folder (CheckArchitecturePage.py).
add_test(NAME Layout.ArchitectureNamesEveryEngineFile
  COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/CheckArchitecturePage.py"
    "${PROJECT_SOURCE_DIR}")
set_tests_properties(Layout.ArchitectureNamesEveryEngineFile PROPERTIES LABELS "python" TIMEOUT 60)
