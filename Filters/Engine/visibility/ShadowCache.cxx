#include "visibility/ShadowCache.h"

#include "visibility/ShadowRay.h"

#include <algorithm>

namespace sr
{

void RowShadowCache::setCapacity(int capacity)
{
  Capacity = std::max(capacity, 0);
  if (static_cast<int>(Recent.size()) > Capacity)
  {
    Recent.resize(Capacity);
  }
}

bool RowShadowCache::occludes(const Scene& scene, const Bvh& bvh, const ShadowSegment& s)
{
  return !Recent.empty() && occludedByCandidates(scene, bvh, Recent, s);
}

void RowShadowCache::remember(const Candidate& blocker)
{
  if (Capacity == 0)
  {
    return;
  }
  auto held = std::find_if(Recent.begin(), Recent.end(),
    [&](const Candidate& c) { return c.kind == blocker.kind && c.index == blocker.index; });
  if (held == Recent.end())
  {
    if (static_cast<int>(Recent.size()) < Capacity)
    {
      Recent.push_back(blocker);
    }
    else
    {
      Recent.back() = blocker;
    }
    held = Recent.end() - 1;
  }
  std::rotate(Recent.begin(), held, held + 1);
}

} // namespace sr
