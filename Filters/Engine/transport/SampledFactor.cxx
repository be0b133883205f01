#include "transport/SampledFactor.h"

#include "kernels/FormFactor.h"
#include "visibility/EmbreeVisibility.h"
#include "visibility/ExactVisibility.h"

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

double SampledFactor::crowdedFactor(const PatchPair& pair, const Vec3& x,
  const BlockerPolygons& blockers, CellScratch& cells, ClipWorkspace& clip) const
{
  // Cutting hundreds of blockers out of the whole emitter costs too much (each splits the
  // fragments the others must cut), but a small part of the emitter is reached by only a
  // few of them: the cells partition the emitter, so the sum of their cut factors is the
  // exact visible factor, not an estimate of it.
  if (cells.levels.size() < static_cast<std::size_t>(MaxCellLevels) + 1)
  {
    cells.levels.resize(MaxCellLevels + 1);
  }
  double f = 0;
  for (const EmitterCell& cell : Cells[pair.target])
  {
    f += crowdedCell(pair, x, cell.a, cell.b, cell.c, 0, blockers, cells, clip);
  }
  return f;
}

double SampledFactor::crowdedCell(const PatchPair& pair, const Vec3& x, const Vec3& a,
  const Vec3& b, const Vec3& c, int level, const BlockerPolygons& parent,
  CellScratch& cells, ClipWorkspace& clip) const
{
  const Vec3& n = pair.from->normal;
  const Patch& e = *pair.to;
  const double term = pointToTriangle(x, n, a, b, c, e.normal);
  if (!(term > 0))
  {
    return 0;
  }
  // The blockers that may hide part of the cell from x: those not wholly outside one of
  // the planes through x and the cell's edges (the cut's own first test).
  const Vec3 corner[3] = { a - x, b - x, c - x };
  const Vec3 inside = corner[0] + corner[1] + corner[2];
  Vec3 view[3];
  for (int i = 0; i < 3; ++i)
  {
    const Vec3 v = cross(corner[i], corner[(i + 1) % 3]);
    view[i] = dot(v, inside) < 0 ? -v : v;
  }
  BlockerPolygons& mine = cells.levels[level];
  mine.clear();
  for (int p = 0; p < parent.size(); ++p)
  {
    bool away = false;
    for (int i = 0; i < 3 && !away; ++i)
    {
      away = true;
      for (int j = parent.starts[p]; j < parent.starts[p + 1] && away; ++j)
      {
        away = dot(view[i], parent.corners[j] - x) < 0;
      }
    }
    if (!away)
    {
      mine.add(parent, p);
    }
  }
  if (mine.size() == 0)
  {
    return term;
  }
  const Vec3 triangle[3] = { a, b, c };
  if (mine.size() <= CellBlockers || level >= MaxCellLevels)
  {
    return visibleConvexFactor(triangle, 3, e.normal, x, n, mine, TheScene.selfHitOffset(), clip);
  }
  const Vec3 ab = (a + b) * 0.5, bc = (b + c) * 0.5, ca = (c + a) * 0.5;
  return crowdedCell(pair, x, a, ab, ca, level + 1, mine, cells, clip) +
    crowdedCell(pair, x, ab, b, bc, level + 1, mine, cells, clip) +
    crowdedCell(pair, x, ca, bc, c, level + 1, mine, cells, clip) +
    crowdedCell(pair, x, ab, bc, ca, level + 1, mine, cells, clip);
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
