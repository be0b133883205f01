// Inputs: what a caller hands the engine besides options: the scene (polygons with
// emission and reflectance, SceneInput), the built-in scenes, the user's radiometry
// table that assigns them by key, and View3D's input files. An entry header: the VTK
// layer includes the engine only through the headers at this folder's root.
#pragma once

#include "scene/ClusterTree.h"
#include "scene/RadiometryTable.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"
#include "scene/Thermal.h"
#include "scene/View3DInput.h"
