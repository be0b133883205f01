#include "output/ToneMap.h"

#include "scene/Scene.h"

#include <algorithm>
#include <cmath>

namespace sr
{

std::vector<char> emittingPatches(const Scene& scene)
{
  std::vector<char> emits;
  emits.reserve(scene.patches().size());
  for (const Patch& patch : scene.patches())
  {
    const auto& e = patch.emission;
    emits.push_back(e[0] > 0 || e[1] > 0 || e[2] > 0 ? 1 : 0);
  }
  return emits;
}

double automaticExposure(const Scene& scene, const std::vector<double>& radiosity, int channels)
{
  return automaticExposure(emittingPatches(scene), radiosity, channels);
}

double automaticExposure(
  const std::vector<char>& emits, const std::vector<double>& radiosity, int channels)
{
  if (channels < 1)
  {
    return 1.0;
  }
  double brightestReflector = 0.0;
  double brightest = 0.0;
  const std::size_t patches = std::min(emits.size(), radiosity.size() / channels);
  for (std::size_t p = 0; p < patches; ++p)
  {
    for (int c = 0; c < channels; ++c)
    {
      const double b = radiosity[p * channels + c];
      if (!(b > 0)) // also skips NaN
      {
        continue;
      }
      brightest = std::max(brightest, b);
      if (!emits[p])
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
