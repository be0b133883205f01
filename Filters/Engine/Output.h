// Output: what leaves the engine besides radiosity: the solve's form-factor matrix as
// files (View3D, Matrix Market) and the tone map that turns radiosity into colours. An
// entry header: the VTK layer includes the engine only through the headers at this
// folder's root.
#pragma once

#include "output/FormFactorExport.h"
#include "output/FormFactorImport.h"
#include "output/HeatBalance.h"
#include "output/ToneMap.h"
