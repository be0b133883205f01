// Prints the engine's option limits (Filters/Engine/OptionLimits.h) and its option enums
// (base/RadiosityTypes.h) as JSON, for CheckPluginLimits.py, which compares them with
// the ParaView XML domains and enumerations.
#include "OptionLimits.h"
#include "Radiosity.h"

#include <cstdio>
#include <cstring>

namespace
{

// Each enumerator's name is its identifier, spelled by the preprocessor, so it cannot
// differ from the engine's. The switches have no default: an enumerator the engine adds
// and this list lacks stops the build (-Werror=switch, CMakeLists.txt).
#define SR_NAME(Enum, name)                                                                  \
  case sr::Enum::name:                                                                       \
    return #name

const char* nameOf(sr::VisibilityMode v)
{
  switch (v)
  {
    SR_NAME(VisibilityMode, None);
    SR_NAME(VisibilityMode, AllObjects);
    SR_NAME(VisibilityMode, Hierarchy);
    SR_NAME(VisibilityMode, Shaft);
    SR_NAME(VisibilityMode, Embree);
  }
  return nullptr;
}

const char* nameOf(sr::SolverKind v)
{
  switch (v)
  {
    SR_NAME(SolverKind, ProgressiveRefinement);
    SR_NAME(SolverKind, Gathering);
    SR_NAME(SolverKind, Automatic);
    SR_NAME(SolverKind, Hierarchical);
  }
  return nullptr;
}

const char* nameOf(sr::RadiosityMode v)
{
  switch (v)
  {
    SR_NAME(RadiosityMode, Automatic);
    SR_NAME(RadiosityMode, Radiometric);
    SR_NAME(RadiosityMode, Thermal);
    SR_NAME(RadiosityMode, ViewFactors);
  }
  return nullptr;
}

const char* nameOf(sr::VisibilityEstimator v)
{
  switch (v)
  {
    SR_NAME(VisibilityEstimator, Exact);
    SR_NAME(VisibilityEstimator, Sampled);
  }
  return nullptr;
}

const char* nameOf(sr::FormFactorKernel v)
{
  switch (v)
  {
    SR_NAME(FormFactorKernel, PointToPolygon);
    SR_NAME(FormFactorKernel, Disk);
  }
  return nullptr;
}
#undef SR_NAME

// sr::toString, where the engine has one, must give the same names (they are what its
// messages and GetVisibilityModeAsString say).
bool sameAsEngine(sr::VisibilityMode v, const char* name)
{
  return std::strcmp(sr::toString(v), name) == 0;
}
bool sameAsEngine(sr::SolverKind v, const char* name)
{
  return std::strcmp(sr::toString(v), name) == 0;
}
bool sameAsEngine(sr::RadiosityMode, const char*)
{
  return true;
}
bool sameAsEngine(sr::VisibilityEstimator, const char*)
{
  return true;
}
bool sameAsEngine(sr::FormFactorKernel, const char*)
{
  return true;
}

// `"Property": [[value, "Name"], ...]` for every value of the enum with a name (the
// values tried reach well past any enum's last); false when sr::toString disagrees.
template <typename Enum>
bool printEnumeration(const char* property, bool first)
{
  bool agree = true;
  std::printf("%s    \"%s\": [", first ? "" : ",\n", property);
  const char* separator = "";
  for (int value = 0; value < 64; ++value)
  {
    const Enum e = static_cast<Enum>(value);
    if (const char* name = nameOf(e))
    {
      std::printf("%s[%d, \"%s\"]", separator, value, name);
      separator = ", ";
      agree = agree && sameAsEngine(e, name);
    }
  }
  std::printf("]");
  return agree;
}

} // namespace

int main()
{
  namespace L = sr::limits;
  std::printf("{\n");
  std::printf("  \"EmitterSamples\": {\"min\": %d, \"max\": %d},\n", L::EmitterSamplesMin,
    L::EmitterSamplesMax);
  std::printf("  \"ReceiverSamples\": {\"allowed\": [");
  for (int k = 0; k < L::ReceiverSamplesAllowedCount; ++k)
  {
    std::printf("%s%d", k ? ", " : "", L::ReceiverSamplesAllowed[k]);
  }
  std::printf("]},\n");
  std::printf("  \"TargetError\": {\"min\": %.17g, \"max\": %.17g},\n", L::TargetErrorMin,
    L::TargetErrorMax);
  std::printf("  \"ConvergenceTolerance\": {\"min\": %.17g, \"max\": %.17g},\n",
    L::ConvergenceToleranceMin, L::ConvergenceToleranceMax);
  std::printf("  \"MaxIterations\": {\"min\": %d},\n", L::MaxIterationsMin);
  std::printf("  \"DefaultReflectance\": {\"min\": %.17g, \"max\": %.17g},\n",
    L::DefaultReflectanceMin, L::DefaultReflectanceMax);
  std::printf("  \"NumberOfThreads\": {\"min\": %d},\n", L::NumberOfThreadsMin);
  std::printf("  \"MemoryBudget\": {\"min\": %.17g, \"max\": %.17g}\n", L::MemoryBudgetMin,
    L::MemoryBudgetMax);
  // Later entries start with their comma: each is added without touching the one before.
  std::printf("  ,\"Exposure\": {\"min\": %.17g, \"max\": %.17g}\n", L::ExposureMin,
    L::ExposureMax);
  std::printf("  ,\"MaxSubdivision\": {\"min\": %d, \"max\": %d}\n", L::MaxSubdivisionMin,
    L::MaxSubdivisionMax);
  // The option enums, keyed by the XML property each one is.
  std::printf("  ,\"Enumerations\": {\n");
  bool agree = printEnumeration<sr::VisibilityMode>("VisibilityMode", true);
  agree = printEnumeration<sr::SolverKind>("Solver", false) && agree;
  agree = printEnumeration<sr::VisibilityEstimator>("VisibilityEstimator", false) && agree;
  agree = printEnumeration<sr::RadiosityMode>("Mode", false) && agree;
  agree = printEnumeration<sr::FormFactorKernel>("FormFactorKernel", false) && agree;
  std::printf("\n  }\n");
  std::printf("}\n");
  if (!agree)
  {
    std::fprintf(stderr, "sr::toString names an enumerator otherwise than its identifier\n");
    return 1;
  }
  return 0;
}
