# The benchmark: plain engine, no VTK. `./run bench` runs it; ctest has it under the
# label `bench`, which `./run test` leaves out (long benchmarks are not tests).
add_executable(ShaftRadiosityBench ShaftRadiosityBench.cxx)
target_link_libraries(ShaftRadiosityBench PRIVATE ShaftRadiosityEngine)
set_target_properties(ShaftRadiosityBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
add_test(NAME Bench.ShaftRadiosity COMMAND ShaftRadiosityBench --quick)
set_tests_properties(Bench.ShaftRadiosity PROPERTIES LABELS bench)

# Against Intel Embree 3 (Debian: libembree-dev), on the solver's own shadow rays. Built
# only where Embree is found; `./run bench` runs it after the main benchmark.
find_package(embree 3 QUIET)
if (embree_FOUND)
  add_executable(ShaftRadiosityEmbreeBench EmbreeComparison.cxx)
  target_link_libraries(ShaftRadiosityEmbreeBench PRIVATE ShaftRadiosityEngine embree)
  # As the engine: no FMA contraction, so the ray generator's dot products match Transport's.
  target_compile_options(ShaftRadiosityEmbreeBench PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
  set_target_properties(ShaftRadiosityEmbreeBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  add_test(NAME Bench.EmbreeComparison COMMAND ShaftRadiosityEmbreeBench --quick)
  set_tests_properties(Bench.EmbreeComparison PROPERTIES LABELS bench)
endif ()

# Error against run time on scenes with known answers: `./run bench-accuracy` (CSV + plot).
add_executable(ShaftRadiosityAccuracyBench AccuracyBench.cxx)
target_link_libraries(ShaftRadiosityAccuracyBench PRIVATE ShaftRadiosityEngine)
target_include_directories(ShaftRadiosityAccuracyBench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Support")
if (embree_FOUND)
  # The Monte Carlo reference's rays (Testing/Support/MonteCarloReference.h).
  target_link_libraries(ShaftRadiosityAccuracyBench PRIVATE embree)
  target_compile_definitions(ShaftRadiosityAccuracyBench PRIVATE SR_REFERENCE_EMBREE)
endif ()
set_target_properties(ShaftRadiosityAccuracyBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# The whole default solve of the demo's Cornell box and of the cluttered white furnace.
add_executable(ShaftRadiosityDefaultSolveBench DefaultSolveBench.cxx)
target_link_libraries(ShaftRadiosityDefaultSolveBench PRIVATE ShaftRadiosityEngine)
set_target_properties(ShaftRadiosityDefaultSolveBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
add_test(NAME Bench.DefaultSolve COMMAND ShaftRadiosityDefaultSolveBench --quick)
set_tests_properties(Bench.DefaultSolve PROPERTIES LABELS bench)

# Visibility modes against scene size: rooms of 200 to 5000 boxes, an open
# scene and large occluders, emitter rows in every mode; `./run bench-scaling` (CSV + plot).
add_executable(ShaftRadiosityScalingBench ScalingBench.cxx)
target_link_libraries(ShaftRadiosityScalingBench PRIVATE ShaftRadiosityEngine)
set_target_properties(ShaftRadiosityScalingBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
add_test(NAME Bench.Scaling COMMAND ShaftRadiosityScalingBench --quick)
set_tests_properties(Bench.Scaling PROPERTIES LABELS bench)

# Receiver clusters against per-pair shafts: walk nodes and list lengths.
add_executable(ShaftRadiosityClusterListBench ClusterListBench.cxx)
target_link_libraries(ShaftRadiosityClusterListBench PRIVATE ShaftRadiosityEngine)
set_target_properties(ShaftRadiosityClusterListBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
add_test(NAME Bench.ClusterList COMMAND ShaftRadiosityClusterListBench --quick)
set_tests_properties(Bench.ClusterList PROPERTIES LABELS bench)

# Gathering against the hierarchical solver as scenes grow: rooms at a constant density,
# the urban canopy, a room of tessellated spheres; `./run bench-hierarchical` (CSV + plot;
# not in ctest's default runs: label bench).
add_executable(ShaftRadiosityHierarchicalBench HierarchicalBench.cxx)
target_link_libraries(ShaftRadiosityHierarchicalBench PRIVATE ShaftRadiosityEngine)
# The Monte Carlo reference, where gathering does not run.
target_include_directories(ShaftRadiosityHierarchicalBench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Support")
if (embree_FOUND)
  target_link_libraries(ShaftRadiosityHierarchicalBench PRIVATE embree)
  target_compile_definitions(ShaftRadiosityHierarchicalBench PRIVATE SR_REFERENCE_EMBREE)
endif ()
set_target_properties(ShaftRadiosityHierarchicalBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
add_test(NAME Bench.Hierarchical COMMAND ShaftRadiosityHierarchicalBench --quick)
set_tests_properties(Bench.Hierarchical PROPERTIES LABELS bench)

# What a thermal engineer with a View3D model sees: every facet's view factors of an
# urban canopy to a Matrix Market file, with View3D beside it where VIEW3D names one;
# `./run bench-thermal`.
add_executable(ShaftRadiosityThermalBench ThermalBench.cxx)
target_link_libraries(ShaftRadiosityThermalBench PRIVATE ShaftRadiosityEngine)
set_target_properties(ShaftRadiosityThermalBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
add_test(NAME Bench.Thermal COMMAND ShaftRadiosityThermalBench --quick)
set_tests_properties(Bench.Thermal PROPERTIES LABELS bench)
