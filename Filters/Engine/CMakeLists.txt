# The engine: plain C++17, no VTK. Unit-tested with GoogleTest (Testing/Unit).
# One folder per layer (ARCHITECTURE.md); a folder includes only from the folders below
# it (Layout.EngineIncludesGoDownward checks), with paths written from this folder.
add_library(ShaftRadiosityEngine STATIC
  # base/: vectors, boxes, 2D polygons, clipping, ray tests, the executor, options
  base/Executor.cxx
  base/RayTriangle.cxx
  base/SparseMatrix.cxx
  # scene/: the scene, its built-in scenes, faces, contact lines, radiometry, View3D
  # input files, the BVHs
  scene/Bvh.cxx
  scene/ClosedSolids.cxx
  scene/Enclosure.cxx
  scene/ConvexSolids.cxx
  scene/CreaseGraph.cxx
  scene/ClusterTree.cxx
  scene/ContactLines.cxx
  scene/PlanarFaces.cxx
  scene/RadiometryTable.cxx
  scene/Scene.cxx
  scene/SceneLibrary.cxx
  scene/Thermal.cxx
  scene/View3DInput.cxx
  scene/WideBvh.cxx
  # kernels/: point-to-polygon factor, contour integral, sampling
  kernels/ContourIntegral.cxx
  kernels/FormFactor.cxx
  kernels/Sampling.cxx
  # shaft/: the paper's parts 1 and 2 (the shaft, its candidate list) and the proofs
  shaft/CandidateHierarchy.cxx
  shaft/CandidateList.cxx
  shaft/CandidateListReferences.cxx
  shaft/FullyBlocked.cxx
  shaft/Shaft.cxx
  shaft/ShaftPolyhedron.cxx
  # visibility/: the paper's part 3 (shadow rays through the list) and the exact cut
  visibility/ElementBlockers.cxx
  visibility/EmbreeVisibility.cxx
  visibility/ExactVisibility.cxx
  visibility/ShadowCache.cxx
  visibility/ShadowRay.cxx
  visibility/ShadowUnion.cxx
  visibility/Silhouette.cxx
  # transport/: form factors of patch pairs with their errors: the pair's visibility,
  # its integrated side, the receiver quadrature, ray-sampled point factors, the probe
  transport/IntegratedSide.cxx
  transport/PairVisibility.cxx
  transport/ReceiverQuadrature.cxx
  transport/SampledFactor.cxx
  transport/Transport.cxx
  transport/TransportProbe.cxx
  # solve/: gathering, progressive refinement and the hierarchical solve
  solve/ConjugateGradients.cxx
  solve/ClusterShaftProof.cxx
  solve/Distribution.cxx
  solve/GatheringSolver.cxx
  solve/HiddenClusterPairs.cxx
  solve/HierarchicalSolver.cxx
  solve/LinkEstimate.cxx
  solve/Links.cxx
  solve/ProgressiveSolver.cxx
  solve/StoredMatrixBuild.cxx
  # output/: the form-factor files and the tone map
  output/FormFactorExport.cxx
  output/FormFactorImport.cxx
  output/HeatBalance.cxx
  output/ToneMap.cxx
  # the entries
  Radiosity.cxx
  ShaftInspection.cxx
  )
target_include_directories(ShaftRadiosityEngine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(ShaftRadiosityEngine PUBLIC cxx_std_17)
# Contracting a*b-c*d into an FMA would break the exact sign symmetry the watertight
# triangle test relies on for shared edges.
target_compile_options(ShaftRadiosityEngine PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
set_target_properties(ShaftRadiosityEngine PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The exported form-factor files name the version that wrote them.
set_source_files_properties(output/FormFactorExport.cxx PROPERTIES
  COMPILE_DEFINITIONS "SHAFTRADIOSITY_VERSION=\"${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}\"")
find_package(Threads REQUIRED)
target_link_libraries(ShaftRadiosityEngine PUBLIC Threads::Threads)

# The crowded pairs' exact cut: Clipper (Debian: libpolyclipping-dev, which ./run
# installs; Boost licence). Found by path, so that the exported engine names a file.
find_path(POLYCLIPPING_INCLUDE_DIR polyclipping/clipper.hpp REQUIRED)
find_library(POLYCLIPPING_LIBRARY polyclipping REQUIRED)
target_include_directories(ShaftRadiosityEngine PRIVATE ${POLYCLIPPING_INCLUDE_DIR})
target_link_libraries(ShaftRadiosityEngine PRIVATE ${POLYCLIPPING_LIBRARY})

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

# The occupancy grid (OpenVDB): a library of its own.
add_subdirectory(occupancy)
