// OptionLimits: the one home of every option's allowed values. The engine's option check
// (Radiosity.cxx), the VTK setters (vtkSetClampMacro in vtkShaftRadiosityFilter.h), the
// quadrature rules (Sampling.cxx) and the ParaView XML domains (Plugin/*.xml, checked by
// the test Limits.PluginXmlMatchesEngine) all use these numbers. Every range is closed:
// min and max are allowed values. Plain constants, no includes: the wrapped VTK header
// includes this one.
#pragma once

namespace sr
{
namespace limits
{

/// Shadow-ray targets (emitter cells or disk samples) per emitter patch.
constexpr int EmitterSamplesMin = 1;
constexpr int EmitterSamplesMax = 1024;

/// Quadrature points per receiver triangle: the rules the engine has (no 4-point rule:
/// its negative weight could make an average of positive values negative).
constexpr int ReceiverSamplesAllowed[] = { 1, 3, 6, 7 };
constexpr int ReceiverSamplesAllowedCount = 4;
constexpr int ReceiverSamplesMin = 1;
constexpr int ReceiverSamplesMax = 7;

/// True when `n` is one of ReceiverSamplesAllowed.
constexpr bool isAllowedReceiverSamples(int n)
{
  for (int k = 0; k < ReceiverSamplesAllowedCount; ++k)
  {
    if (ReceiverSamplesAllowed[k] == n)
    {
      return true;
    }
  }
  return false;
}

/// The smallest allowed receiver sample count >= n (ReceiverSamplesMax above them all).
constexpr int roundUpReceiverSamples(int n)
{
  for (int k = 0; k < ReceiverSamplesAllowedCount; ++k)
  {
    if (n <= ReceiverSamplesAllowed[k])
    {
      return ReceiverSamplesAllowed[k];
    }
  }
  return ReceiverSamplesMax;
}

/// Relative radiosity error aimed at by the adaptive integration.
constexpr double TargetErrorMin = 1e-9;
constexpr double TargetErrorMax = 0.5;

/// Unshot (or residual) power over total power at which the solver stops. Zero could
/// never be reached and one would stop before the first shot.
constexpr double ConvergenceToleranceMin = 1e-12;
constexpr double ConvergenceToleranceMax = 0.5;

/// Subdivision levels of a pair's integral (engine only; not a VTK property); 0 = automatic.
constexpr int MaxSubdivisionMin = 0;
constexpr int MaxSubdivisionMax = 12;

/// Shots or sweeps; 0 = automatic. No upper limit but the type's.
constexpr int MaxIterationsMin = 0;

/// The reflectance given to every patch when the input has none: below 1, so that the
/// radiosity stays finite.
constexpr double DefaultReflectanceMin = 0.0;
constexpr double DefaultReflectanceMax = 0.999;

/// Threads; 0 = all cores.
constexpr int NumberOfThreadsMin = 0;

/// The filters' memory budget in MiB; 0 = automatic (a quarter of physical memory).
constexpr double MemoryBudgetMin = 0.0;
constexpr double MemoryBudgetMax = 1e12;

/// The display exposure of RadiosityColor (a factor on the radiosity before the clamp to
/// white); 0 = automatic (the brightest non-emitting patch maps to white, ToneMap.h).
constexpr double ExposureMin = 0.0;
constexpr double ExposureMax = 1e12;

} // namespace limits
} // namespace sr
