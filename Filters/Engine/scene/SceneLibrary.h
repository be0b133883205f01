// SceneLibrary: the built-in scenes (the demo's Cornell box, the benchmark's cluttered room),
// as plain polygons so that the engine tests, the VTK source and the benchmark share
// one definition.
#pragma once

#include "scene/Scene.h"

namespace sr
{

/// The Cornell box (Cornell Program of Computer Graphics data, in millimetres) with its
/// two blocks, RGB. Every wall is meshed into about `subdivisions` x `subdivisions`
/// quads; each surface has its own points (no point shared across a crease).
SceneInput cornellBox(int subdivisions = 8);

/// A closed room (walls meshed `subdivisions` x `subdivisions`) with a ceiling light and
/// `boxes` small boxes (0.1 to 0.5 m) at pseudo-random positions from `seed`.
SceneInput clutteredRoom(int boxes = 200, int subdivisions = 8, unsigned seed = 1);

/// The closed cluttered white furnace: a unit cube room, `subdivisions` x `subdivisions`
/// quads per wall facing in, holding `boxes` (at most 16) non-overlapping boxes of one
/// quad per face facing out; every other box rests `floorGap` above the floor, the rest
/// float. Every patch emits 1 and reflects `reflectance`, so the exact radiosity is
/// 1 / (1 - reflectance) everywhere, whatever the occlusion.
SceneInput clutteredFurnace(double reflectance, double floorGap = 0.01, int boxes = 10,
  int subdivisions = 6, unsigned seed = 7);

/// The scaling benchmark's room: a unit cube room, `subdivisions` x `subdivisions` quads per wall
/// facing in, a 2 x 2-quad ceiling light, and `boxes` boxes of 0.02 to 0.08 at random
/// (from `seed`; they may overlap). 200 / 1000 / 5000 boxes give 2 068 / 6 868 / 30 868
/// patches.
SceneInput scalingRoom(int boxes, int subdivisions = 12, unsigned seed = 1);

/// A closed room of `boxes` boxes (0.1 to 0.5 m, from `seed`) at a constant density: its side
/// grows as cbrt(boxes) (one cubic metre a box, so the boxes fill about 3% of it whatever
/// their count), walls meshed into quads of side 1 / `subdivisions` m, a ceiling light of
/// a fifth of the side. 40 / 200 / 1000 / 4500 boxes at 2 give about 540 / 2 100 /
/// 8 400 / 33 500 patches.
SceneInput densityRoom(int boxes, int subdivisions = 2, unsigned seed = 1);

/// A room of side 4 (6 x 6 quads a wall, a ceiling light) holding four spheres of radius
/// 0.6, each a latitude-longitude mesh of `rings` bands cut into 4 rings^2 - 4 rings
/// triangles facing out: rings 6 / 12 / 24 / 48 give about 700 / 2 300 / 9 100 / 36 300
/// patches.
SceneInput sphereRoom(int rings, unsigned seed = 1);

/// An open scene: a ground plane of n x n quads, a large sky-side light above it facing
/// down, and `objects` boxes standing on the ground (most shafts between ground patches
/// and the light are empty).
SceneInput openGround(int objects = 6, int n = 24, unsigned seed = 3);

/// Large planar occluders: a unit room (n x n quads per wall, a ceiling light over the
/// first bay) cut into bays by `partitions` thin walls across x, each with a small door
/// at the floor. Most shafts between two bays are blocked whole by a partition.
SceneInput partitionedRoom(int partitions = 3, int n = 12);

/// The thermal benchmark's urban canopy, open to the sky: a square ground of quads of
/// side 3 cut into plots of 6 x 6 quads, each holding one box building (footprint 2 to 4
/// quads a side, 1 to 6 quads high, from `seed`; plots keep them apart) meshed into quads
/// of that size, walls and roof, no floor; the ground under a building is left out. The
/// plots are as many as bring the facets closest to `facets` (about 80 a plot). Every
/// facet emits 1 and reflects nothing: the radiosity is each patch's row sum of view
/// factors, what a view-factor export wants.
SceneInput urbanCanopy(int facets, unsigned seed = 1);

/// Appends the six faces of the box lo..hi, each split n x n, facing into the box
/// (`inward`: a room) or out of it. Neighbouring faces' edges meet point for point.
void appendBoxFaces(SceneInput& scene, const Vec3& lo, const Vec3& hi, int n, bool inward,
  const double* emission, const double* reflectance);

/// Appends an axis-aligned box's six outward-facing quads (no points shared with others).
void appendBox(SceneInput& scene, const Vec3& lo, const Vec3& hi, const double* emission,
  const double* reflectance);

/// Appends the quad a, b, c, d (in order) split into n x m quads.
void appendGrid(SceneInput& scene, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
  int n, int m, const double* emission, const double* reflectance);

} // namespace sr
