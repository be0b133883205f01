// ToneMap: radiosity (light leaving a surface, any unit) as display colour bytes. Radiosity
// has no upper bound and a light is often 50 times brighter than any wall, so a colour
// map over the data range shows the walls as one colour: an exposure scales the values
// first, then they are clamped to [0, 1] and gamma-encoded for the screen.
#pragma once

#include <cstdint>
#include <vector>

namespace sr
{
class Scene;

/// The display gamma the bytes are encoded for (about sRGB).
constexpr double DisplayGamma = 2.2;

/// One flag per patch of `scene`: 1 where any channel of its emission is > 0.
std::vector<char> emittingPatches(const Scene& scene);

/// The exposure that maps the brightest channel of the brightest non-emitting patch to
/// white (emitters then saturate, as a light does in a photograph). `radiosity` holds
/// patches * channels values, as sr::RadiosityResult::radiosity, `emits` one flag per
/// patch. Where no non-emitting patch is lit, the brightest patch of all maps to white;
/// where nothing is lit, 1.
double automaticExposure(
  const std::vector<char>& emits, const std::vector<double>& radiosity, int channels);

/// The same with the flags taken from `scene`.
double automaticExposure(const Scene& scene, const std::vector<double>& radiosity, int channels);

/// One channel: round(255 * clamp(exposure * radiosity, 0, 1) ^ (1 / DisplayGamma)).
/// NaN gives 0.
std::uint8_t toneMapChannel(double radiosity, double exposure);

} // namespace sr
