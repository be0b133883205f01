#include "ToneMap.h"

#include "Scene.h"

#include <algorithm>
#include <cmath>

namespace sr
{

double automaticExposure(const Scene& scene, const std::vector<double>& radiosity, int channels)
{
  double brightestReflector = 0.0;
  double brightest = 0.0;
  const std::vector<Patch>& patches = scene.patches();
  for (std::size_t p = 0; p < patches.size(); ++p)
  {
    const auto& e = patches[p].emission;
    const bool emits = e[0] > 0 || e[1] > 0 || e[2] > 0;
    for (int c = 0; c < channels; ++c)
    {
      const double b = radiosity[p * channels + c];
      if (!(b > 0)) // also skips NaN
      {
        continue;
      }
      brightest = std::max(brightest, b);
      if (!emits)
      {
        brightestReflector = std::max(brightestReflector, b);
      }
    }
  }
  const double white = brightestReflector > 0 ? brightestReflector : brightest;
  return white > 0 ? 1.0 / white : 1.0;
}

std::uint8_t toneMapChannel(double radiosity, double exposure)
{
  const double v = exposure * radiosity;
  if (!(v > 0)) // negative, zero and NaN are black
  {
    return 0;
  }
  const double encoded = std::pow(std::min(v, 1.0), 1.0 / DisplayGamma);
  return static_cast<std::uint8_t>(std::lround(255.0 * encoded));
}

} // namespace sr
