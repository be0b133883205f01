// ElementBlockers: the blockers one quadrature element keeps hide, from every point of
// the element, exactly what all the scene's triangles hide; a dark element is dark at
// every point; a lit one sees the whole target. Checked against every triangle of the
// scene cut one by one, not against the shaft's candidate list.
#include "scene/SceneLibrary.h"
#include "UnitTestSupport.h"
#include "visibility/ElementBlockers.h"
#include "visibility/ExactVisibility.h"

#include <random>

namespace
{

// A random element of patch p: one of its triangles, quartered `depth` times at random.
void randomElement(const sr::Scene& scene, const sr::Patch& p, std::mt19937& rng, sr::Vec3 (&out)[3])
{
  const int t = p.firstTriangle + std::uniform_int_distribution<int>(0, p.triangleCount - 1)(rng);
  for (int c = 0; c < 3; ++c)
  {
    out[c] = scene.vertex(t, c);
  }
  const int depth = std::uniform_int_distribution<int>(0, 3)(rng);
  for (int d = 0; d < depth; ++d)
  {
    const sr::Vec3 a = out[0], b = out[1], c = out[2];
    const sr::Vec3 ab = (a + b) * 0.5, bc = (b + c) * 0.5, ca = (c + a) * 0.5;
    const sr::Vec3 quarters[4][3] = { { a, ab, ca }, { ab, b, bc }, { ca, bc, c }, { ab, bc, ca } };
    const int k = std::uniform_int_distribution<int>(0, 3)(rng);
    for (int c2 = 0; c2 < 3; ++c2)
    {
      out[c2] = quarters[k][c2];
    }
  }
}

sr::Vec3 randomPointOf(const sr::Vec3 (&t)[3], std::mt19937& rng)
{
  std::uniform_real_distribution<double> unit(0, 1);
  double u = unit(rng), v = unit(rng);
  if (u + v > 1)
  {
    u = 1 - u;
    v = 1 - v;
  }
  return t[0] * (1 - u - v) + t[1] * u + t[2] * v;
}

struct Tally
{
  int dark = 0, lit = 0, partial = 0, points = 0;
  long long kept = 0, all = 0;
  double worst = 0;
};

void checkScene(const sr::Scene& scene, int elements, unsigned seed, Tally& tally)
{
  std::mt19937 rng(seed);
  const double offset = scene.selfHitOffset();
  sr::ClipWorkspace work;
  sr::ElementHull hull;
  sr::BlockerPolygons kept;
  for (int done = 0; done < elements; ++done)
  {
    const auto [e, r] = srtest::randomFacingPair(scene, rng);
    const sr::Patch& pr = scene.patches()[r];
    const sr::BlockerPolygons all = srtest::everyTriangleBut(scene, e, r);
    sr::Vec3 element[3];
    randomElement(scene, pr, rng, element);
    sr::setElementTarget(scene, e, hull);
    sr::formElementHull(element, pr.normal, hull);
    const sr::ElementView view = sr::cullBlockers(hull, all, offset, kept);
    tally.dark += view == sr::ElementView::Dark;
    tally.lit += view == sr::ElementView::Lit;
    tally.partial += view == sr::ElementView::Partial;
    tally.all += all.size();
    tally.kept += view == sr::ElementView::Dark ? 0 : kept.size();
    for (int k = 0; k < 8; ++k)
    {
      // The element's corners too: the points of the adaptive rule's corner check.
      const sr::Vec3 x = k < 3 ? element[k] : randomPointOf(element, rng);
      const double unoccluded = sr::pointToPatch(scene, e, x, pr.normal);
      const double reference = sr::visiblePointToPatch(scene, e, x, pr.normal, all, offset, work);
      double culled = 0;
      if (view != sr::ElementView::Dark)
      {
        culled = sr::visiblePointToPatch(scene, e, x, pr.normal, kept, offset, work);
      }
      // Rounding: cutting a polygon that hides nothing may still split a fragment, and a
      // grazing point's factor (1e-18) is all rounding.
      const double allowed = 1e-9 * unoccluded + 1e-15;
      if (view == sr::ElementView::Lit)
      {
        EXPECT_NEAR(culled, unoccluded, allowed);
      }
      const double off = std::fabs(culled - reference);
      tally.worst = std::max(tally.worst, off / std::max(unoccluded, 1e-12));
      EXPECT_LE(off, allowed) << "patch " << r << " to " << e << ", view " << int(view)
                              << ": culled " << culled << ", every triangle " << reference
                              << ", unoccluded " << unoccluded;
      ++tally.points;
    }
  }
}

} // namespace

TEST(ElementBlockers, CulledBlockersHideWhatEveryTriangleHides)
{
  Tally cornell, room, rotated;
  checkScene(srtest::buildScene(sr::cornellBox(8)), 1500, 3, cornell);
  checkScene(srtest::buildScene(sr::clutteredRoom(40, 2, 5)), 1500, 4, room);
  sr::SceneInput in = sr::clutteredRoom(30, 2, 6);
  const srtest::Rotation turn = srtest::rotationFromAngles(0.5, -0.8, 1.9);
  for (sr::Vec3& p : in.points)
  {
    p = turn(p) + sr::Vec3{ 3.25, -7.5, 11 };
  }
  checkScene(srtest::buildScene(in), 1500, 5, rotated);
  for (const auto& [name, t] :
    { std::pair<const char*, const Tally&>{ "Cornell box", cornell }, { "cluttered room", room },
      { "rotated room", rotated } })
  {
    std::cout << "  " << name << ": " << t.dark << " dark, " << t.lit << " lit, " << t.partial
              << " partial elements; blockers kept " << t.kept << " of " << t.all
              << "; worst difference " << t.worst << " over " << t.points << " points\n";
    // Every kind occurs, and the culling does cull: the test is not vacuous.
    EXPECT_GT(t.dark, 4) << name;
    EXPECT_GT(t.lit, 100) << name;
    EXPECT_GT(t.partial, 100) << name;
    EXPECT_LT(t.kept * 10, t.all) << name;
  }
}

TEST(ElementBlockers, ThePairHullDropsOnlyWhatHidesNothing)
{
  // The pair-level cut (Transport drops a pair's blockers outside the hull of its two
  // whole patches before anything else): what it drops must hide nothing from any point
  // of the integrated patch. The Cornell box's twisted red wall is where it matters.
  for (const auto& [name, scene] :
    { std::pair<const char*, sr::Scene>{ "Cornell box", srtest::buildScene(sr::cornellBox(8)) },
      { "cluttered room", srtest::buildScene(sr::clutteredRoom(40, 2, 7)) } })
  {
    std::mt19937 rng(11);
    const double offset = scene.selfHitOffset();
    sr::ClipWorkspace work;
    sr::ElementHull hull;
    long long dropped = 0, all = 0;
    int points = 0;
    for (int done = 0; done < 600; ++done)
    {
      const auto [e, r] = srtest::randomFacingPair(scene, rng);
      const sr::Patch& pr = scene.patches()[r];
      const sr::BlockerPolygons every = srtest::everyTriangleBut(scene, e, r);
      sr::setElementTarget(scene, e, hull);
      sr::formPairHull(scene, r, hull);
      sr::BlockerPolygons kept;
      for (int b = 0; b < every.size(); ++b)
      {
        const int first = every.starts[b], count = every.starts[b + 1] - first;
        if (sr::outsideHull(hull, &every.corners[first], count, offset))
        {
          ++dropped;
          continue;
        }
        kept.add(every, b);
      }
      all += every.size();
      for (int k = 0; k < 6; ++k)
      {
        sr::Vec3 element[3];
        randomElement(scene, pr, rng, element);
        const sr::Vec3 x = k < 3 ? element[k] : randomPointOf(element, rng);
        const double unoccluded = sr::pointToPatch(scene, e, x, pr.normal);
        const double reference = sr::visiblePointToPatch(scene, e, x, pr.normal, every, offset, work);
        const double culled = sr::visiblePointToPatch(scene, e, x, pr.normal, kept, offset, work);
        EXPECT_LE(std::fabs(culled - reference), 1e-9 * unoccluded + 1e-15)
          << name << ": patch " << r << " to " << e;
        ++points;
      }
    }
    std::cout << "  " << name << ": the pair hulls dropped " << dropped << " of " << all
              << " triangles; " << points << " points checked\n";
    EXPECT_GT(dropped * 2, all) << name; // the cut does cut
  }
}
