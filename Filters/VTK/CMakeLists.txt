# The VTK module ShaftRadiosity::Filters: thin VTK wrappers over the engine
# (Filters/Engine). One class per filter or reader; add new ones to `classes`.
set(classes
  vtkAssignRadiometryFilter
  vtkCornellBoxSource
  vtkOccupancyGridFilter
  vtkShaftGeometryFilter
  vtkShaftRadiosityFilter
  vtkView3DReader
  )

# Not wrapped (they include engine headers): shared helpers for the wrappers.
set(private_headers
  vtkShaftRadiosityColor.h
  vtkShaftRadiosityDistributed.h
  vtkShaftRadiosityExecutor.h
  vtkShaftRadiosityFieldData.h
  vtkShaftRadiositySceneInput.h
  vtkShaftRadiosityThermal.h
  )
set(sources
  vtkShaftRadiosityColor.cxx
  vtkShaftRadiosityDistributed.cxx
  vtkShaftRadiosityExecutor.cxx
  vtkShaftRadiositySceneInput.cxx
  vtkShaftRadiosityThermal.cxx
  )

vtk_module_add_module(ShaftRadiosity::Filters
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_HEADERS ${private_headers}
  )

# The wrapped vtkShaftRadiosityFilter.h clamps to the engine's OptionLimits.h (plain
# constants, no other engine header reaches a wrapped one).
vtk_module_include(ShaftRadiosity::Filters
  PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../Engine>"
  )
# Installed beside the module's headers, where the installed header finds it.
vtk_module_install_headers(FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Engine/OptionLimits.h")

# The engine is a static PIC library folded into this module, and so is its OpenVDB
# part (ShaftRadiosityOccupancy, which brings OpenVDB along): no OpenVDB header reaches
# a header the wrappers parse.
vtk_module_link(ShaftRadiosity::Filters
  PRIVATE
    ShaftRadiosityEngine
    ShaftRadiosityOccupancy
  )
