#include "scene/Thermal.h"

#include <algorithm>
#include <cmath>

namespace sr
{

std::string thermalRadiometry(const std::vector<double>& kelvin,
  const std::vector<double>& emissivity, std::vector<double>& emission,
  std::vector<double>& reflectance, const char* item, long long firstIndex)
{
  const std::size_t n = std::min(kelvin.size(), emissivity.size());
  emission.assign(n, 0.0);
  reflectance.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k)
  {
    const double t = kelvin[k], eps = emissivity[k];
    const std::string which = std::string(item) + " " + std::to_string(firstIndex + static_cast<long long>(k));
    if (!(t >= 0 && t < 1e30))
    {
      return "the temperature of " + which + " is " + std::to_string(t) +
        " K; it must be finite and >= 0";
    }
    if (!(eps > 0 && eps <= 1))
    {
      return "the emissivity of " + which + " is " + std::to_string(eps) +
        "; it must lie in (0, 1] (a surface of emissivity 0 reflects everything: the solve "
        "needs every reflectance below 1)";
    }
    emission[k] = eps * blackbodyExitance(t);
    reflectance[k] = 1 - eps;
  }
  return {};
}

std::string setThermalRadiometry(
  const std::vector<double>& kelvin, const std::vector<double>& emissivity, SceneInput& in)
{
  const std::size_t n = in.polygons.size();
  if (kelvin.size() < n || emissivity.size() < n)
  {
    return "a temperature and an emissivity are needed for each of the " + std::to_string(n) +
      " polygons";
  }
  in.channels = 1;
  const std::vector<double> t(kelvin.begin(), kelvin.begin() + n), e(emissivity.begin(), emissivity.begin() + n);
  return thermalRadiometry(t, e, in.emission, in.reflectance);
}

} // namespace sr
