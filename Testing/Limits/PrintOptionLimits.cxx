// Prints the engine's option limits (Filters/Engine/OptionLimits.h) as JSON, for
// CheckPluginLimits.py, which compares them with the ParaView XML domains.
#include "OptionLimits.h"

#include <cstdio>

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
  std::printf("}\n");
  return 0;
}
