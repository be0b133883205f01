#include "transport/SampledFactor.h"

#include "kernels/FormFactor.h"
#include "visibility/EmbreeVisibility.h"

namespace sr
{

SampledFactor::SampledFactor(
  const Scene& scene, const TransportOptions& options, const PairVisibility& visibility)
  : TheScene(scene)
  , Visibility(visibility)
{
  const int n = static_cast<int>(scene.patches().size());
  if (options.kernel == FormFactorKernel::Disk)
  {
    DiskSamples.resize(n);
    for (int p = 0; p < n; ++p)
    {
      DiskSamples[p] = emitterSamples(scene, p, options.emitterSamples);
    }
  }
  else
  {
    Cells.resize(n);
    for (int p = 0; p < n; ++p)
    {
      Cells[p] = emitterCells(scene, p, options.emitterSamples);
    }
  }
}

double SampledFactor::diskFactor(
  const PatchPair& pair, const Vec3& x, VisibilityScratch& scratch, VisibilityStats& stats) const
{
  // The disk approximation (an approximation: it converges to the disk kernel's value).
  const Vec3& n = pair.from->normal;
  const Patch& e = *pair.to;
  double f = 0;
  for (const SamplePoint& q : DiskSamples[pair.target])
  {
    const double term = diskFormFactor(x, n, q.position, e.normal, e.area * q.weight);
    if (term > 0 && (pair.unblocked || (++stats.raysCast, !Visibility.occluded(x, q.position, pair, scratch))))
    {
      f += term;
    }
  }
  return f;
}

double SampledFactor::cellFactor(
  const PatchPair& pair, const Vec3& x, VisibilityScratch& scratch, VisibilityStats& stats) const
{
  // Each visible cell counts with its own exact factor: consistent as cells shrink.
  if (!pair.unblocked && Visibility.answersInPackets(scratch))
  {
    return cellFactorInPackets(pair, x, stats);
  }
  const Vec3& n = pair.from->normal;
  const Patch& e = *pair.to;
  double f = 0;
  for (const EmitterCell& cell : Cells[pair.target])
  {
    const double term = pointToTriangle(x, n, cell.a, cell.b, cell.c, e.normal);
    if (term > 0 && (pair.unblocked || (++stats.raysCast, !Visibility.occluded(x, cell.centre, pair, scratch))))
    {
      f += term;
    }
  }
  return f;
}

double SampledFactor::cellFactorInPackets(const PatchPair& pair, const Vec3& x, VisibilityStats& stats) const
{
  // The same sum as cellFactor, in the same order, with one receiver point's rays handed
  // to Embree 16 at a time (its packets are about twice as fast as single rays).
  constexpr int P = EmbreeVisibility::PacketSize;
  const Vec3& n = pair.from->normal;
  const Patch& e = *pair.to;
  ShadowSegment segments[P];
  double terms[P];
  bool blocked[P];
  int count = 0;
  double f = 0;
  auto flush = [&] {
    Visibility.occludedInPackets(segments, count, blocked);
    for (int k = 0; k < count; ++k)
    {
      f += blocked[k] ? 0.0 : terms[k];
    }
    stats.raysCast += count;
    count = 0;
  };
  for (const EmitterCell& cell : Cells[pair.target])
  {
    const double term = pointToTriangle(x, n, cell.a, cell.b, cell.c, e.normal);
    if (term > 0)
    {
      segments[count] = makeShadowSegment(x, n, cell.centre, e.normal, TheScene.selfHitOffset(),
        pair.target, pair.integrated);
      terms[count++] = term;
      if (count == P)
      {
        flush();
      }
    }
  }
  if (count > 0)
  {
    flush();
  }
  return f;
}

} // namespace sr
