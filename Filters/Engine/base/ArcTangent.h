// ArcTangent: atan2 for the form factors' inner loops. Lambert's formula takes one
// atan2 per edge at every receiver point, and the contour integral one per quadrature
// node; the C library's took a tenth of the default Cornell solve. This one is within
// two units in the last place of the exact value (TestArcTangent checks that against
// long double) and takes about two thirds of the time.
//
// How: the ratio r = small / big in [0, 1] is moved to the nearest node c = k / 32, and
// atan r = atan c + atan t with t = (r - c) / (1 + r c), |t| <= 1/64. There the Taylor
// series to t^9 is exact to 1e-19 relative: no fitted coefficients to trust.
//
// kernels/FormFactor.cxx repeats this arithmetic in four AVX lanes (fourAtan2Avx), bit
// for bit: a change here must be made there too (Unit.EdgeTerms.* compares the two).
#pragma once

#include <algorithm>
#include <cmath>

namespace sr
{
namespace detail
{

/// atan(k / 32) for k = 0..32, as the nearest double and the rest (mpmath, 50 digits).
struct AtanNode
{
  double hi, lo;
};
constexpr int AtanNodeCount = 32;
constexpr AtanNode AtanNodes[AtanNodeCount + 1] = { { 0.0, 0.0 },
{ 0.031239833430268277, -1.188442711587748e-18 },
{ 0.06241880999595735, -1.5490756308295046e-18 },
{ 0.09347678115858947, -6.2844725995420954e-18 },
{ 0.12435499454676144, -3.1253241424539383e-18 },
{ 0.15499674192394097, 9.585415594114324e-18 },
{ 0.18534794999569476, 4.180692268843079e-18 },
{ 0.21535769969773805, 4.738160130078733e-19 },
{ 0.24497866312686414, 1.0698755618734451e-17 },
{ 0.2741674511196588, 8.261353575163773e-18 },
{ 0.3028848683749714, -1.1010827903001369e-17 },
{ 0.3310960767041321, -7.952610375793799e-18 },
{ 0.35877067027057225, -2.4623815582638635e-17 },
{ 0.38588266939807375, 2.378822732491941e-17 },
{ 0.4124104415973873, -1.587652227770689e-17 },
{ 0.43833655985795783, -2.494277030626541e-17 },
{ 0.4636476090008061, 2.2698777452961687e-17 },
{ 0.48833395105640554, -1.1373236189329585e-17 },
{ 0.5123894603107377, -2.5462781472855804e-17 },
{ 0.5358112379604637, -4.0637956834825575e-18 },
{ 0.5585993153435624, -5.4556305485916264e-18 },
{ 0.5807563535676704, -1.441464378193067e-17 },
{ 0.6022873461349642, 2.950430737228402e-17 },
{ 0.6231993299340659, 2.672403885140095e-17 },
{ 0.6435011087932844, 1.5834785051444286e-17 },
{ 0.6632029927060933, -3.076054864429649e-17 },
{ 0.6823165548747481, 6.943223671560008e-18 },
{ 0.7008544078844502, -1.987626234335816e-17 },
{ 0.7188299996216245, -2.1478388444456983e-17 },
{ 0.7362574289814281, 3.473937648299457e-17 },
{ 0.7531512809621944, -2.4256934659182068e-17 },
{ 0.7695264804056583, -3.704991905602721e-17 },
{ 0.7853981633974483, 3.061616997868383e-17 } };

constexpr double HalfPi = 1.5707963267948966, HalfPiLo = 6.123233995736766e-17;
constexpr double Pi = 3.141592653589793, PiLo = 1.2246467991473532e-16;

/// atan(num / den) for 0 <= num <= den, 0 < den < 1e300: the part below `hi` in `lo`.
inline void atanInUnit(double num, double den, double& hi, double& lo)
{
  const int k = static_cast<int>(num / den * AtanNodeCount + 0.5);
  const double c = k * (1.0 / AtanNodeCount);
  const double t = (num - c * den) / (den + c * num);
  const double u = t * t;
  const double p = u * (-1.0 / 3 + u * (1.0 / 5 + u * (-1.0 / 7 + u * (1.0 / 9))));
  hi = AtanNodes[k].hi;
  lo = t + (AtanNodes[k].lo + t * p);
}

} // namespace detail

/// std::atan2(y, x), to within two units in the last place. Zeros, infinities, NaN,
/// magnitudes from 1e300 on and below 1e-290 (where c * den and t lose bits to
/// underflow) go to the C library.
inline double fastAtan2(double y, double x)
{
  const double ay = std::fabs(y), ax = std::fabs(x);
  const double big = std::max(ay, ax);
  if (!(ay < 1e300 && ax < 1e300) || !(big >= 1e-290)) // NaN fails the comparisons
  {
    return std::atan2(y, x);
  }
  double hi = 0, lo = 0;
  detail::atanInUnit(std::min(ay, ax), big, hi, lo);
  // Folded into the first quadrant's other half and then the left half-plane, each
  // constant's own rest kept with the small part until the last sum. By products with
  // 0 and +-1 (exact), not branches: which half is as good as random, and a
  // mispredicted branch cost more than all the sums.
  const double steep = ay > ax ? 1.0 : 0.0;
  const double flip = 1 - 2 * steep;
  hi = steep * detail::HalfPi + flip * hi;
  lo = steep * detail::HalfPiLo + flip * lo;
  const double left = x < 0 ? 1.0 : 0.0;
  const double mirror = 1 - 2 * left;
  hi = left * detail::Pi + mirror * hi;
  lo = left * detail::PiLo + mirror * lo;
  return std::copysign(hi + lo, y);
}

} // namespace sr
