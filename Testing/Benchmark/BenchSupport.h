// What the benchmark programs need: medians of repeated timings, and a scene that
// must build (a benchmark has no use for a scene that does not).
#pragma once

#include "scene/Scene.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace srbench
{

inline double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

inline sr::Scene build(const sr::SceneInput& input)
{
  sr::Scene scene;
  std::string error;
  if (!scene.build(input, error))
  {
    std::fprintf(stderr, "scene: %s\n", error.c_str());
    std::exit(1);
  }
  return scene;
}

} // namespace srbench
