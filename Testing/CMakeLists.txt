# Tests. Engine tests (GoogleTest, no VTK) in Unit/, filter tests through the Python
# wrapping in Python/, plugin tests (loading, proxies) in ParaView/. Benchmarks carry the label
# `bench` and are left out of `./run test`.

# Environment for anything that imports the build's `shaftradiosity` package or loads
# the plugin.
set(SHAFTRADIOSITY_SITE_PACKAGES "${CMAKE_BINARY_DIR}/${SHAFTRADIOSITY_PYTHON_DESTINATION}")
set(SHAFTRADIOSITY_PLUGIN_DIR
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/ShaftRadiosity")
set(SHAFTRADIOSITY_TEST_ENVIRONMENT
  "PYTHONPATH=${SHAFTRADIOSITY_SITE_PACKAGES}"
  "PV_PLUGIN_PATH=${SHAFTRADIOSITY_PLUGIN_DIR}"
  "SHAFTRADIOSITY_PLUGIN_DIR=${SHAFTRADIOSITY_PLUGIN_DIR}"
  "SHAFTRADIOSITY_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "SHAFTRADIOSITY_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")

# With SHAFTRADIOSITY_SANITIZE (./run test-sanitize): our libraries are instrumented,
# python3, pvpython and paraview are not, so the ASan runtime is preloaded into those
# test processes (it must come first; the C++ executables have it linked). There leak
# detection is off: at exit CPython, numpy, boost.python (pyopenvdb), OpenMPI's hwloc
# and modules already unloaded (no name to suppress) leave thousands of allocations,
# none of them ours (no frame of ours or of VTK in any of them).
# Leaks are checked in the C++ executables: the unit tests and Fuzz.Replay, which runs
# all three filters over the fuzz corpus. Addressability and UB are checked everywhere.
# Runtime options otherwise come from ./run's environment (Testing/Sanitizers/).
# shaftradiosity_sanitize_tests([INTERPRETER]) applies this to the tests of the calling
# directory (set_property(TEST) reaches only those before CMake 3.28).
set(SHAFTRADIOSITY_SANITIZER_ENVIRONMENT)
if (SHAFTRADIOSITY_SANITIZE)
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
    OUTPUT_VARIABLE shaftradiosity_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  # libstdc++ too: python3 is not C++, and without it loaded when ASan starts, ASan's
  # __cxa_throw interceptor finds no real __cxa_throw and aborts at the first C++
  # exception (a std::ios_base::failure of the .vdb writer, say).
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libstdc++.so
    OUTPUT_VARIABLE shaftradiosity_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(SHAFTRADIOSITY_SANITIZER_ENVIRONMENT
    "LD_PRELOAD=${shaftradiosity_libasan}:${shaftradiosity_libstdcxx}"
    "ASAN_OPTIONS=detect_leaks=0:detect_stack_use_after_return=0:check_initialization_order=1")
endif ()
function (shaftradiosity_sanitize_tests)
  if (NOT SHAFTRADIOSITY_SANITIZE)
    return ()
  endif ()
  get_property(tests DIRECTORY PROPERTY TESTS)
  if (NOT tests)
    return ()
  endif ()
  if ("INTERPRETER" IN_LIST ARGN)
    set_property(TEST ${tests} APPEND PROPERTY ENVIRONMENT ${SHAFTRADIOSITY_SANITIZER_ENVIRONMENT})
  endif ()
  # Instrumented code runs 5 to 12 times slower (OpenVDB's templates are compiled in).
  set_property(TEST ${tests} PROPERTY TIMEOUT 1800)
endfunction ()

add_subdirectory(Unit)
add_subdirectory(Python)
add_subdirectory(ParaView)
add_subdirectory(Limits)
add_subdirectory(Layout)
add_subdirectory(Fuzz)
add_subdirectory(Install)
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Benchmark/CMakeLists.txt")
  add_subdirectory(Benchmark)
endif ()
