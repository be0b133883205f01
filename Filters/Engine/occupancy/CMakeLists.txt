# The occupancy grid (OpenVDB) for vtkOccupancyGridFilter: a library of its own, so that
# the engine and its unit tests never link OpenVDB, and OpenVDB is compiled in this one
# translation unit only.
add_library(ShaftRadiosityOccupancy STATIC OccupancyVoxelizer.cxx VoxelSurface.cxx)
# Includes are written from the engine's root, as everywhere in the engine.
target_include_directories(ShaftRadiosityOccupancy PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_compile_features(ShaftRadiosityOccupancy PUBLIC cxx_std_17)
set_target_properties(ShaftRadiosityOccupancy PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(ShaftRadiosityOccupancy PRIVATE OpenVDB::openvdb)
# The engine's floating-point contract (no FMA contraction), as for every engine target.
target_compile_options(ShaftRadiosityOccupancy PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
