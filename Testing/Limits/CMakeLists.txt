# One home for each option's allowed values (Filters/Engine/OptionLimits.h) and each
# option enum (the engine's RadiosityTypes.h): a tiny program prints them, and the check
# compares them with the Plugin XML domains and enumerations and with the clamps of the
# wrapped VTK setters.
add_executable(ShaftRadiosityOptionLimits PrintOptionLimits.cxx)
target_link_libraries(ShaftRadiosityOptionLimits PRIVATE ShaftRadiosityEngine)
# An engine enumerator missing from the printer's lists is a build error, not a silent gap.
target_compile_options(ShaftRadiosityOptionLimits PRIVATE -Werror=switch)
set_target_properties(ShaftRadiosityOptionLimits PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

add_test(NAME Limits.PluginXmlMatchesEngine
  COMMAND "${SHAFTRADIOSITY_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/CheckPluginLimits.py"
    "$<TARGET_FILE:ShaftRadiosityOptionLimits>" "${PROJECT_SOURCE_DIR}/Plugin/ShaftRadiosityFilter.xml")
set_tests_properties(Limits.PluginXmlMatchesEngine PROPERTIES
  ENVIRONMENT "${SHAFTRADIOSITY_TEST_ENVIRONMENT}"
  LABELS "python"
  TIMEOUT 120)
shaftradiosity_sanitize_tests(INTERPRETER)
