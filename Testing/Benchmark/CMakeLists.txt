# The benchmark: plain engine, no VTK. `./run bench` runs it; ctest has it under the
# label `bench`, which `./run test` leaves out (long benchmarks are not tests).
add_executable(ShaftRadiosityBench ShaftRadiosityBench.cxx)
target_link_libraries(ShaftRadiosityBench PRIVATE ShaftRadiosityEngine)
set_target_properties(ShaftRadiosityBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
add_test(NAME Bench.ShaftRadiosity COMMAND ShaftRadiosityBench --quick)
set_tests_properties(Bench.ShaftRadiosity PROPERTIES LABELS bench)
