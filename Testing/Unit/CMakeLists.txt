# Engine tests: GoogleTest, no VTK. Every *.cxx here goes into one executable.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB unit_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
list(SORT unit_test_sources)
if (NOT unit_test_sources)
  return()
endif ()

add_executable(ShaftRadiosityUnitTests ${unit_test_sources})
target_link_libraries(ShaftRadiosityUnitTests
  PRIVATE
    ShaftRadiosityEngine
    GTest::gtest
    GTest::gtest_main)
target_include_directories(ShaftRadiosityUnitTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Support")
# TestGolden.cxx: the solves recorded bit for bit.
target_compile_definitions(ShaftRadiosityUnitTests PRIVATE
  SR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../Data/Golden")

# One ctest test per gtest case; discovered after the build. Under the sanitizers
# (./run test-sanitize) the engine runs five to ten times slower: the cluttered furnace at
# defaults (Furnace.*, 50 s in a plain build) passes 300 s there.
if (SHAFTRADIOSITY_SANITIZE)
  set(unit_timeout 1800)
else ()
  set(unit_timeout 300)
endif ()
gtest_discover_tests(ShaftRadiosityUnitTests
  TEST_PREFIX "Unit."
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "unit" TIMEOUT ${unit_timeout})
