# The engine: plain C++17, no VTK. Unit-tested with GoogleTest (Testing/Unit).
add_library(ShaftRadiosityEngine STATIC
  Bvh.cxx
  CandidateHierarchy.cxx
  CandidateList.cxx
  CandidateListReferences.cxx
  ContactLines.cxx
  ContourIntegral.cxx
  ElementBlockers.cxx
  EmbreeVisibility.cxx
  ExactVisibility.cxx
  Executor.cxx
  FormFactor.cxx
  FormFactorExport.cxx
  FullyBlocked.cxx
  PlanarFaces.cxx
  RadiometryTable.cxx
  Radiosity.cxx
  RayTriangle.cxx
  Sampling.cxx
  Scene.cxx
  SceneLibrary.cxx
  Shaft.cxx
  ShaftInspection.cxx
  ShaftPolyhedron.cxx
  ShadowCache.cxx
  ShadowRay.cxx
  Solver.cxx
  ToneMap.cxx
  Transport.cxx
  WideBvh.cxx
  )
target_include_directories(ShaftRadiosityEngine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(ShaftRadiosityEngine PUBLIC cxx_std_17)
# Contracting a*b-c*d into an FMA would break the exact sign symmetry the watertight
# triangle test relies on for shared edges.
target_compile_options(ShaftRadiosityEngine PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
set_target_properties(ShaftRadiosityEngine PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The exported form-factor files name the version that wrote them.
set_source_files_properties(FormFactorExport.cxx PROPERTIES
  COMPILE_DEFINITIONS "SHAFTRADIOSITY_VERSION=\"${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}\"")
find_package(Threads REQUIRED)
target_link_libraries(ShaftRadiosityEngine PUBLIC Threads::Threads)

# VisibilityMode::Embree: Intel Embree 3 (Debian: libembree-dev, which ./run installs).
# Optional: without it the mode is refused with a message and everything else works.
find_package(embree 3 QUIET)
if (embree_FOUND)
  target_link_libraries(ShaftRadiosityEngine PRIVATE embree)
  target_compile_definitions(ShaftRadiosityEngine PRIVATE SR_WITH_EMBREE)
  message(STATUS "ShaftRadiosity: Embree ${embree_VERSION} found, VisibilityMode Embree built")
else ()
  message(STATUS "ShaftRadiosity: Embree 3 not found, VisibilityMode Embree not built")
endif ()

# The occupancy grid (OpenVDB) for vtkOccupancyGridFilter: a library of its own, so that
# the engine and its unit tests never link OpenVDB, and OpenVDB is compiled in this one
# translation unit only.
add_library(ShaftRadiosityOccupancy STATIC OccupancyVoxelizer.cxx VoxelSurface.cxx)
target_include_directories(ShaftRadiosityOccupancy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(ShaftRadiosityOccupancy PUBLIC cxx_std_17)
set_target_properties(ShaftRadiosityOccupancy PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(ShaftRadiosityOccupancy PRIVATE OpenVDB::openvdb)
