# Fuzzing. FuzzScene.cxx turns bytes into a scene and runs the three filters.
#  - ShaftRadiosityFuzzReplay (any compiler, every build): runs the seed corpus and the
#    regressions (crashes found, kept as files) through it; ctest test Fuzz.Replay.
#  - ShaftRadiosityFuzzScene (clang only, SHAFTRADIOSITY_FUZZ=ON): the libFuzzer
#    target, built by `./run fuzz SECONDS` in its own folder (build-fuzz).
add_executable(ShaftRadiosityFuzzReplay FuzzScene.cxx FuzzReplay.cxx)
target_link_libraries(ShaftRadiosityFuzzReplay PRIVATE ShaftRadiosity::Filters)
add_test(NAME Fuzz.Replay
  COMMAND ShaftRadiosityFuzzReplay
    "${CMAKE_CURRENT_SOURCE_DIR}/corpus" "${CMAKE_CURRENT_SOURCE_DIR}/regressions")
set_tests_properties(Fuzz.Replay PROPERTIES LABELS "fuzz" TIMEOUT 300)

if (SHAFTRADIOSITY_FUZZ)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHAFTRADIOSITY_FUZZ needs clang (libFuzzer): configure with "
      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif ()
  add_executable(ShaftRadiosityFuzzScene FuzzScene.cxx)
  target_link_libraries(ShaftRadiosityFuzzScene PRIVATE ShaftRadiosity::Filters)
  target_link_options(ShaftRadiosityFuzzScene PRIVATE -fsanitize=fuzzer)
endif ()

shaftradiosity_sanitize_tests()
