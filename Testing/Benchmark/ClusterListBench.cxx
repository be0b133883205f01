// Receiver clusters against per-pair shafts, at 7k and 30k patches: for a few emitter
// rows of the scaling room, the candidate walk of every pair's own shaft (formPatchShaft,
// as the solver forms it) against one walk per cluster of K consecutive receivers (a
// shaft from the emitter's box to the cluster's box, whose list every pair of the
// cluster would then use). Prints walk nodes, list lengths and walk time, per pair and
// per cluster. One thread; engine only.
//
//   build/bin/ShaftRadiosityClusterListBench [--boxes N] [--cluster K] [--quick]
#include "BenchSupport.h"
#include "scene/Bvh.h"
#include "scene/SceneLibrary.h"
#include "shaft/CandidateList.h"
#include "shaft/Shaft.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace
{

double since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

int main(int argc, char** argv)
{
  int boxes = 5000, cluster = 8;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--boxes") && i + 1 < argc)
    {
      boxes = std::max(0, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--cluster") && i + 1 < argc)
    {
      cluster = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--quick"))
    {
      boxes = 100;
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--boxes N] [--cluster K] [--quick]\n", argv[0]);
      return 2;
    }
  }
  const sr::Scene scene = srbench::build(sr::scalingRoom(boxes));
  sr::Bvh bvh;
  bvh.build(scene);
  const std::vector<sr::Patch>& patches = scene.patches();
  const int n = static_cast<int>(patches.size());
  const double offset = scene.selfHitOffset();
  long long pairNodes = 0, pairCandidates = 0, clusterNodes = 0, clusterCandidates = 0;
  long long pairs = 0, clusters = 0;
  double pairSeconds = 0, clusterSeconds = 0;
  sr::CandidateList list;
  for (const int e : { 0, n / 3, 2 * n / 3 })
  {
    for (int first = 0; first + cluster <= n; first += cluster)
    {
      sr::Box box;
      int members = 0;
      for (int j = first; j < first + cluster; ++j)
      {
        if (j == e)
        {
          continue;
        }
        box.expand(patches[j].box.lo);
        box.expand(patches[j].box.hi);
        ++members;
        const auto start = std::chrono::steady_clock::now();
        const sr::Shaft shaft = sr::formPatchShaft(patches[e], patches[j], offset);
        pairNodes += sr::buildCandidateList(shaft, bvh, scene, e, j, list);
        pairSeconds += since(start);
        pairCandidates += static_cast<long long>(list.size());
        ++pairs;
      }
      if (members == 0)
      {
        continue;
      }
      const auto start = std::chrono::steady_clock::now();
      const sr::Shaft shaft = sr::formShaft(patches[e].box, box, offset);
      clusterNodes += sr::buildCandidateList(shaft, bvh, scene, e, -1, list);
      clusterSeconds += since(start);
      clusterCandidates += static_cast<long long>(list.size());
      ++clusters;
    }
  }
  const double p = static_cast<double>(std::max(1LL, pairs));
  const double c = static_cast<double>(std::max(1LL, clusters));
  std::printf("scaling room, %d boxes: %d patches, 3 emitter rows, clusters of %d consecutive receivers\n",
    boxes, n, cluster);
  std::printf("  per pair:    %8.1f walk nodes, %8.1f candidates, %7.1f us walk\n",
    pairNodes / p, pairCandidates / p, 1e6 * pairSeconds / p);
  std::printf("  per cluster: %8.1f walk nodes, %8.1f candidates, %7.1f us walk (%.1f us a pair)\n",
    clusterNodes / c, clusterCandidates / c, 1e6 * clusterSeconds / c, 1e6 * clusterSeconds / p);
  return 0;
}
