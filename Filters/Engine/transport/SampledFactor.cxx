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
      Cells[p] = emitterCells(scene, p, options.emitterSamples, &CellCorners.emplace_back());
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

double SampledFactor::cellFactor(const PatchPair& pair, const Vec3& x, VisibilityScratch& scratch,
  VisibilityStats& stats, CellScratch& cells, double* cellError) const
{
  // Each visible cell counts with its own exact factor: consistent as cells shrink.
  const std::vector<EmitterCell>& all = Cells[pair.target];
  cells.state.assign(all.size(), -1);
  cells.term.resize(all.size());
  double f = 0;
  if (!pair.unblocked && Visibility.answersInPackets(scratch))
  {
    f = cellFactorInPackets(pair, x, stats, cells);
  }
  else
  {
    const Vec3& n = pair.from->normal;
    const Patch& e = *pair.to;
    for (std::size_t k = 0; k < all.size(); ++k)
    {
      const EmitterCell& cell = all[k];
      const double term = pointToTriangle(x, n, cell.a, cell.b, cell.c, e.normal);
      if (term > 0)
      {
        const bool seen = pair.unblocked || (++stats.raysCast, !Visibility.occluded(x, cell.centre, pair, scratch));
        cells.state[k] = seen ? 1 : 0;
        cells.term[k] = term;
        f += seen ? term : 0.0;
      }
    }
  }
  if (cellError)
  {
    *cellError = pair.unblocked ? 0.0 : cellEdgeError(pair.target, cells);
  }
  return f;
}

double SampledFactor::cellEdgeError(int target, CellScratch& cells) const
{
  const std::vector<EmitterCell>& all = Cells[target];
  cells.touch.assign(std::size_t(CellCorners[target]), 0);
  bool both[2] = { false, false };
  for (std::size_t k = 0; k < all.size(); ++k)
  {
    if (cells.state[k] >= 0)
    {
      both[cells.state[k]] = true;
      for (const int c : all[k].corner)
      {
        cells.touch[c] |= cells.state[k] ? 1 : 2;
      }
    }
  }
  if (!both[0] || !both[1])
  {
    return 0; // no edge between the cells: all seen, or all hidden
  }
  double error = 0;
  for (std::size_t k = 0; k < all.size(); ++k)
  {
    const EmitterCell& cell = all[k];
    const int other = cells.state[k] == 1 ? 2 : 1;
    const int touching = ((cells.touch[cell.corner[0]] & other) ? 1 : 0) +
      ((cells.touch[cell.corner[1]] & other) ? 1 : 0) + ((cells.touch[cell.corner[2]] & other) ? 1 : 0);
    if (cells.state[k] >= 0 && touching >= 2)
    {
      error += CellEdgeShare * cells.term[k];
    }
  }
  return error;
}

double SampledFactor::cellFactorInPackets(const PatchPair& pair, const Vec3& x, VisibilityStats& stats,
  CellScratch& cells) const
{
  // The same sum as cellFactor, in the same order, with one receiver point's rays handed
  // to Embree 16 at a time (its packets are about twice as fast as single rays).
  constexpr int P = EmbreeVisibility::PacketSize;
  const Vec3& n = pair.from->normal;
  const Patch& e = *pair.to;
  ShadowSegment segments[P];
  double terms[P];
  std::size_t which[P];
  bool blocked[P];
  int count = 0;
  double f = 0;
  auto flush = [&] {
    Visibility.occludedInPackets(segments, count, blocked);
    for (int k = 0; k < count; ++k)
    {
      f += blocked[k] ? 0.0 : terms[k];
      cells.state[which[k]] = blocked[k] ? 0 : 1;
      cells.term[which[k]] = terms[k];
    }
    stats.raysCast += count;
    count = 0;
  };
  const std::vector<EmitterCell>& all = Cells[pair.target];
  for (std::size_t c = 0; c < all.size(); ++c)
  {
    const EmitterCell& cell = all[c];
    const double term = pointToTriangle(x, n, cell.a, cell.b, cell.c, e.normal);
    if (term > 0)
    {
      segments[count] = makeShadowSegment(x, n, cell.centre, e.normal, TheScene.selfHitOffset(),
        pair.target, pair.integrated);
      which[count] = c;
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
