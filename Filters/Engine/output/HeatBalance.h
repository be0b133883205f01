// HeatBalance: what a thermal solve means to a thermal engineer. The net radiative heat
// flux leaving a patch is its radiosity less its irradiation, q = B - H (W/m^2); summed
// over a closed enclosure it vanishes, up to what the form-factor rows' closure allows
// (sum A q = sum A B (1 - row sum) by reciprocity) and the solver's residual: both are
// reported beside it.
#pragma once

#include "base/RadiosityTypes.h"
#include "scene/Scene.h"

#include <vector>

namespace sr
{

struct HeatBalance
{
  std::vector<double> netFlux; ///< per patch, W/m^2, leaving it
  /// Per patch: 1 less its row sum (at least 0), the part of its hemisphere no patch
  /// fills; -1 where the solve did not know the row, and on obstructions.
  std::vector<double> skyView;
  double emittedPower = 0; ///< W: sum A E over the patches
  double netPower = 0;     ///< W: sum A q, what leaves the patches (to the sky, if open)
  /// W: sum A B |1 - row sum| over the patches whose row is known: in a closed
  /// enclosure, as far from zero as netPower may be.
  double closurePower = 0;
  /// W: the solver's residual power (RadiosityResult::residual, relative to the power
  /// entering the scene: emitted, and received from the sky).
  double residualPower = 0;
};

/// The first channel's heat balance of a solved scene whose patch areas are in mesh
/// units, `lengthScale` metres each (powers in W), under a sky of `skyRadiosity`
/// (RadiosityOptions::skyRadiosity).
HeatBalance heatBalance(const Scene& scene, const RadiosityResult& result, double lengthScale,
  double skyRadiosity = 0);

} // namespace sr
