// Occupancy: the OpenVDB occupancy grid of a shaft (library ShaftRadiosityOccupancy,
// the only OpenVDB code) and the box-only shaft it is cut to. An entry header: the VTK
// layer includes the engine only through the headers at this folder's root. No OpenVDB
// type appears here, so the wrapped VTK headers never see one.
#pragma once

#include "occupancy/OccupancyVoxelizer.h"
#include "occupancy/VoxelSurface.h"
#include "shaft/Shaft.h"
