// Thermal: a gray, diffuse surface at temperature T with emissivity eps as radiometry.
// It emits eps sigma T^4 and reflects 1 - eps (Kirchhoff's law for a gray, opaque body),
// so the solve's radiosity and irradiation come out in W/m^2 whatever the mesh's units:
// form factors have none.
#pragma once

#include "scene/Scene.h"

#include <string>
#include <vector>

namespace sr
{

/// The Stefan-Boltzmann constant, W m^-2 K^-4 (CODATA 2018).
constexpr double StefanBoltzmann = 5.670374419e-8;

/// sigma T^4: what a black body at `kelvin` emits, W/m^2.
inline double blackbodyExitance(double kelvin)
{
  const double t2 = kelvin * kelvin;
  return StefanBoltzmann * t2 * t2;
}

/// Emission eps sigma T^4 and reflectance 1 - eps from `kelvin` and `emissivity`, value
/// by value (the shorter length of the two). Returns an error naming the first value
/// (as `item` number firstIndex + k) whose temperature is not finite and >= 0 or whose
/// emissivity is not in (0, 1], or empty.
std::string thermalRadiometry(const std::vector<double>& kelvin,
  const std::vector<double>& emissivity, std::vector<double>& emission,
  std::vector<double>& reflectance, const char* item = "polygon", long long firstIndex = 0);

/// One grey channel of thermalRadiometry for each of the input's polygons (one value per
/// polygon in `kelvin` and `emissivity`).
std::string setThermalRadiometry(
  const std::vector<double>& kelvin, const std::vector<double>& emissivity, SceneInput& in);

} // namespace sr
