# A program using ShaftRadiosity's installed CMake package. Build it against an install:
#
#   cmake -S Examples/Cxx -B build-example -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-example
#   build-example/cornell_box cornell_box.vtp
#
# (<prefix> is what `cmake --install build --prefix <prefix>` used; see README.md.)
cmake_minimum_required(VERSION 3.16)
project(ShaftRadiosityCornellBox LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# ShaftRadiosity first: it finds the VTK it was built against (ParaView's, on Debian),
# so the find_package(VTK) below gets that same VTK.
find_package(ShaftRadiosity REQUIRED)
find_package(VTK REQUIRED COMPONENTS IOXML)

add_executable(cornell_box cornell_box.cxx)
target_link_libraries(cornell_box PRIVATE ShaftRadiosity::Filters VTK::IOXML)
# VTK's object-factory registration for the modules linked (needed as soon as a
# program adds rendering; harmless here).
vtk_module_autoinit(TARGETS cornell_box MODULES ShaftRadiosity::Filters VTK::IOXML)
