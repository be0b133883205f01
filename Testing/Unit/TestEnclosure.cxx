// Enclosure: which scenes are proven closed (every row of form factors sums to 1), and
// the error bound that uses each row's known signed error: it must still cover the true
// error, per patch, and be tight where the plain bound is not (a white furnace).
#include "Radiosity.h"
#include "base/Executor.h"
#include "scene/Enclosure.h"
#include "scene/Scene.h"
#include "scene/SceneLibrary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace
{

using sr::Vec3;

const double Dark[1] = { 0 }, Grey[1] = { 0.5 };

sr::Scene built(const sr::SceneInput& input)
{
  sr::Scene scene;
  std::string error;
  EXPECT_TRUE(scene.build(input, error)) << error;
  return scene;
}

std::string notClosedBecause(const sr::SceneInput& input)
{
  const sr::EnclosureProof proof = sr::proveEnclosure(built(input));
  return proof.closed ? std::string("closed") : proof.reason;
}

sr::SceneInput room(int subdivisions = 2)
{
  sr::SceneInput s;
  sr::appendBoxFaces(s, { 0, 0, 0 }, { 1, 1, 1 }, subdivisions, true, Dark, Grey);
  return s;
}

sr::RadiosityResult solve(const sr::Scene& scene, sr::SolverKind solver, double targetError = 1e-3)
{
  sr::Executor executor;
  executor.threads = 2;
  sr::RadiosityOptions options;
  options.solver = solver;
  options.targetError = targetError;
  return sr::solveRadiosity(scene, options, executor);
}

} // namespace

TEST(Enclosure, TheClutteredFurnaceIsClosedAndItsRowsSumToOne)
{
  const sr::Scene scene = built(sr::clutteredFurnace(0.9, 0.01, 10, 4));
  const sr::EnclosureProof proof = sr::proveEnclosure(scene);
  ASSERT_TRUE(proof.closed) << proof.reason;
  // The claim checked against the transport, which knows nothing of the proof: every row
  // it integrates sums to 1 within its own error.
  const sr::RadiosityResult r = solve(scene, sr::SolverKind::Gathering);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.provenClosed);
  double worst = 0;
  for (std::size_t i = 0; i < scene.patches().size(); ++i)
  {
    worst = std::max(worst, std::fabs(r.rowSum[i] - 1) / (r.rowSumError[i] + 1e-6));
  }
  std::cout << "  worst |row sum - 1| over its error: " << worst << "\n";
  EXPECT_LE(worst, 1.0);
}

TEST(Enclosure, WhatIsNotProvenClosed)
{
  // Boxes resting on the floor: the floor under them sees their insides, and its row
  // falls short of 1 by far more than its error, which is why touching is refused.
  const sr::SceneInput resting = sr::clutteredFurnace(0.9, 0.0, 10, 4);
  EXPECT_EQ(notClosedBecause(resting), "two closed surfaces touch or cross");
  {
    const sr::Scene scene = built(resting);
    const sr::RadiosityResult r = solve(scene, sr::SolverKind::Gathering);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.provenClosed);
    double shortest = 0;
    for (std::size_t i = 0; i < scene.patches().size(); ++i)
    {
      shortest = std::max(shortest, (1 - r.rowSum[i]) - r.rowSumError[i]);
    }
    std::cout << "  resting boxes: a row short of 1 by " << shortest << " past its error\n";
    EXPECT_GT(shortest, 1e-3);
  }
  EXPECT_EQ(notClosedBecause(room()), "closed");
  // A wall left out.
  {
    sr::SceneInput open = room();
    open.polygons.resize(open.polygons.size() - 4);
    open.emission.resize(open.polygons.size());
    open.reflectance.resize(open.polygons.size());
    EXPECT_EQ(notClosedBecause(open), "a surface has an open edge (a gap, a T-junction or a flipped patch)");
  }
  // Boxes in the room: outside it, one inside another, two crossing, one through the
  // ceiling.
  struct Boxes
  {
    std::vector<std::pair<Vec3, Vec3>> boxes;
    const char* reason;
  };
  const Boxes cases[] = {
    { { { { 1.5, 0.2, 0.2 }, { 1.8, 0.5, 0.5 } } }, "a solid lies outside the room" },
    { { { { 0.2, 0.2, 0.2 }, { 0.8, 0.8, 0.8 } }, { { 0.4, 0.4, 0.4 }, { 0.6, 0.6, 0.6 } } },
      "a solid lies inside another" },
    { { { { 0.2, 0.2, 0.2 }, { 0.5, 0.5, 0.5 } }, { { 0.4, 0.4, 0.4 }, { 0.7, 0.7, 0.7 } } },
      "two closed surfaces touch or cross" },
    { { { { 0.2, 0.2, 0.5 }, { 0.5, 0.5, 1.2 } } }, "two closed surfaces touch or cross" },
  };
  for (const Boxes& c : cases)
  {
    sr::SceneInput in = room();
    for (const auto& box : c.boxes)
    {
      sr::appendBox(in, box.first, box.second, Dark, Grey);
    }
    EXPECT_EQ(notClosedBecause(in), c.reason);
  }
  {
    sr::SceneInput blocked = room();
    sr::appendBox(blocked, { 0.2, 0.2, 0.2 }, { 0.5, 0.5, 0.5 }, Dark, Grey);
    blocked.obstruction.assign(blocked.polygons.size(), 0);
    blocked.obstruction.back() = 1;
    EXPECT_EQ(notClosedBecause(blocked), "an obstruction blocks light without receiving any");
  }
  {
    sr::SceneInput boxes;
    sr::appendBox(boxes, { 0, 0, 0 }, { 1, 1, 1 }, Dark, Grey);
    EXPECT_EQ(notClosedBecause(boxes), "no surface faces inward (nothing encloses the scene)");
  }
  {
    sr::SceneInput two = room();
    sr::appendBoxFaces(two, { 2, 0, 0 }, { 3, 1, 1 }, 1, true, Dark, Grey);
    EXPECT_EQ(notClosedBecause(two), "more than one surface faces inward");
  }
  {
    // One closed surface crossing itself: a room whose floor opens into a pillar that
    // rises through the ceiling. The ceiling inside the pillar sees only its insides.
    sr::SceneInput pillar;
    sr::appendBoxFaces(pillar, { 0, 0, 0 }, { 10, 10, 10 }, 5, true, Dark, Grey);
    sr::appendBoxFaces(pillar, { 4, 4, 0 }, { 6, 6, 12 }, 1, false, Dark, Grey);
    sr::SceneInput cut;
    cut.points = pillar.points;
    for (std::size_t p = 0; p < pillar.polygons.size(); ++p)
    {
      bool hole = true;
      for (const std::int64_t id : pillar.polygons[p])
      {
        const Vec3& x = pillar.points[id];
        hole = hole && x.z == 0 && x.x >= 4 && x.x <= 6 && x.y >= 4 && x.y <= 6;
      }
      if (!hole)
      {
        cut.polygons.push_back(pillar.polygons[p]);
        cut.emission.push_back(0);
        cut.reflectance.push_back(0.5);
      }
    }
    EXPECT_EQ(notClosedBecause(cut), "a closed surface touches or crosses itself");
  }
  {
    // A sheet meshed on both sides: closed, but it faces both ways and holds nothing.
    sr::SceneInput sheet = room();
    const std::int64_t first = static_cast<std::int64_t>(sheet.points.size());
    sheet.points.insert(sheet.points.end(), { { 0.3, 0.3, 0.5 }, { 0.7, 0.3, 0.5 }, { 0.7, 0.7, 0.5 }, { 0.3, 0.7, 0.5 } });
    sheet.polygons.push_back({ first, first + 1, first + 2, first + 3 });
    sheet.polygons.push_back({ first + 3, first + 2, first + 1, first });
    sheet.emission.resize(sheet.polygons.size(), 0.0);
    sheet.reflectance.resize(sheet.polygons.size(), 0.5);
    EXPECT_EQ(notClosedBecause(sheet), "a closed surface encloses no volume (a sheet meshed on both sides)");
  }
  // The Cornell box's blocks stand on its floor.
  EXPECT_NE(notClosedBecause(sr::cornellBox(2)), "closed");
}

// In a white furnace the exact radiosity is 1 / (1 - rho) everywhere; the plain bound
// sums the rows' errors by magnitude and overstates the worst patch's error 20 times.
// At TargetError 0.1 (depth 6) some rows' errors sum below the rows' known signed error:
// taken as they are, the worst patch's estimate fell short of its true error.
TEST(Enclosure, FurnaceErrorsCoverTheClosedFormAndStayTight)
{
  const double rho = 0.9;
  const sr::Scene scene = built(sr::clutteredFurnace(rho, 0.01, 3, 3));
  struct Case
  {
    sr::SolverKind solver;
    double targetError;
    int depth;
  };
  for (const Case c : { Case{ sr::SolverKind::Gathering, 1e-3, 0 }, Case{ sr::SolverKind::Hierarchical, 1e-3, 0 },
         Case{ sr::SolverKind::Gathering, 0.1, 6 }, Case{ sr::SolverKind::Hierarchical, 0.1, 6 } })
  {
    const sr::SolverKind solver = c.solver;
    sr::Executor executor;
    executor.threads = 2;
    sr::RadiosityOptions options;
    options.solver = solver;
    options.targetError = c.targetError;
    options.maxSubdivision = c.depth;
    const sr::RadiosityResult r = sr::solveRadiosity(scene, options, executor);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.provenClosed);
    double worst = 0;
    int outside = 0;
    for (std::size_t i = 0; i < scene.patches().size(); ++i)
    {
      const double error = std::fabs(r.radiosity[i] - 1 / (1 - rho));
      worst = std::max(worst, error * (1 - rho));
      outside += error > r.radiosityError[i] ? 1 : 0;
    }
    std::cout << "  " << sr::toString(solver) << ", TargetError " << c.targetError
              << ": worst relative error " << worst
              << ", ErrorEstimate " << r.errorEstimate << " (" << r.errorEstimate / worst
              << " times)\n";
    EXPECT_EQ(outside, 0);
    EXPECT_GE(r.errorEstimate, worst);
    EXPECT_LE(r.errorEstimate, 3 * worst);
  }
}

// A closed room whose light comes from half its ceiling: the radiosity varies more than
// threefold (its reflectance 0.9 evens it out), so the row sums' known error bounds less, and every patch must still lie within
// its error of a converged gathering solve (TargetError 1e-5, labelled as such).
TEST(Enclosure, AClosedRoomLitFromHalfItsCeilingKeepsEveryPatchWithinItsError)
{
  sr::SceneInput input = sr::clutteredFurnace(0.9, 0.01, 6, 4);
  for (std::size_t p = 0; p < input.polygons.size(); ++p)
  {
    bool lit = true;
    for (const std::int64_t id : input.polygons[p])
    {
      lit = lit && input.points[id].z == 1.0 && input.points[id].x <= 0.5;
    }
    input.emission[p] = lit ? 1.0 : 0.0;
  }
  const sr::Scene scene = built(input);
  const sr::RadiosityResult reference = solve(scene, sr::SolverKind::Gathering, 1e-5);
  ASSERT_TRUE(reference.ok) << reference.error;
  for (const sr::SolverKind solver : { sr::SolverKind::Gathering, sr::SolverKind::Hierarchical })
  {
    const sr::RadiosityResult r = solve(scene, solver);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.provenClosed);
    int judged = 0, outside = 0;
    double brightest = 0, darkest = 1e300;
    for (std::size_t i = 0; i < scene.patches().size(); ++i)
    {
      brightest = std::max(brightest, reference.radiosity[i]);
      darkest = std::min(darkest, reference.radiosity[i]);
      const double d = std::fabs(r.radiosity[i] - reference.radiosity[i]);
      if (reference.radiosityError[i] < d / 3)
      {
        ++judged;
        outside += d > r.radiosityError[i] + reference.radiosityError[i] ? 1 : 0;
      }
    }
    std::cout << "  " << sr::toString(solver) << ": " << judged << " patches judged, "
              << outside << " outside their errors; radiosity from " << darkest << " to "
              << brightest << "\n";
    EXPECT_GT(brightest, 3 * darkest);
    EXPECT_GE(judged, 10);
    EXPECT_EQ(outside, 0);
  }
}
