#include "output/HeatBalance.h"

#include <algorithm>
#include <cmath>

namespace sr
{

HeatBalance heatBalance(const Scene& scene, const RadiosityResult& result, double lengthScale,
  double skyRadiosity)
{
  HeatBalance h;
  const std::size_t n = scene.patches().size();
  const std::size_t ch = static_cast<std::size_t>(result.channels);
  const double m2 = lengthScale * lengthScale;
  h.netFlux.assign(n, 0.0);
  h.skyView.assign(n, -1.0);
  double entering = 0;
  for (std::size_t i = 0; i < n && result.radiosity.size() >= n * ch; ++i)
  {
    const Patch& p = scene.patches()[i];
    const double B = result.radiosity[i * ch], H = result.irradiance[i * ch];
    h.netFlux[i] = B - H;
    h.emittedPower += p.area * m2 * p.emission[0];
    h.netPower += p.area * m2 * h.netFlux[i];
    if (p.obstruction)
    {
      h.netFlux[i] = 0; // takes no part in the exchange
      continue;
    }
    if (i < result.rowSum.size() && result.rowSum[i] >= 0)
    {
      h.skyView[i] = std::max(0.0, 1 - result.rowSum[i]);
      h.closurePower += p.area * m2 * std::fabs(B) * std::fabs(1 - result.rowSum[i]);
      entering += p.area * m2 * h.skyView[i] * skyRadiosity;
    }
  }
  h.residualPower = result.residual * (h.emittedPower + entering);
  return h;
}

} // namespace sr
