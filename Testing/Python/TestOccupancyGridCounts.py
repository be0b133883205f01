"""vtkOccupancyGridFilter: voxel counts of known shapes against their analytic counts.

"Occupied" (see vtkOccupancyGridFilter.h): the voxel centre lies within r = h*sqrt(3)/2
of the surface (or, with FillInterior, inside it). Voxel centres sit at (i, j, k) * h.
Expected counts are lattice-point counts of those sets:

* Axis-aligned unit cube centred at the origin, h = 1/20: the faces lie on lattice
  planes (+-10 h). A centre at distance <= 0.866 h from the surface must lie ON the
  surface (the next lattice plane is 1 h away), so the count is exact: the lattice
  points with max(|i|, |j|, |k|) = 10, i.e. 21^3 - 19^3 = 2402.
* The same cube rotated and shifted (no lattice alignment): the count approaches the
  volume of the set of points within r of the surface, over h^3. That set is the outer
  parallel body minus the inner one (Steiner):
      outside: 6 r + 3 pi r^2 (12 quarter cylinders) + 4/3 pi r^3 (8 corner eighths)
      inside:  1 - (1 - 2r)^3 = 6 r - 12 r^2 + 8 r^3
  so V = 12 r + (3 pi - 12) r^2 + (4/3 pi + 8) r^3 (4126.2 voxels at h = 1/20).
  Tolerance 1.5 % (lattice-sampling noise of a 1.7-voxel-thick shell; observed < 0.3 %).
* Sphere of radius R (vtkSphereSource 256 x 256, inscribed polygon error < 2e-5 R):
  filled, the set is the ball of radius R + r: 4/3 pi (R + r)^3 / h^3; shell only, the
  spherical shell 4/3 pi ((R + r)^3 - (R - r)^3) / h^3. Tolerance 1 % (observed < 0.2 %).
  The plain ball volume 4/3 pi R^3 / h^3 is met within (1 + r/R)^3 - 1 (5.3 % at
  h = R/50), checked too.
"""
import math
import unittest

import shaftradiosity
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource


def voxelize(port, h, fill=False, points=True):
    f = shaftradiosity.vtkOccupancyGridFilter()
    f.SetInputConnection(port)
    f.SetVoxelSize(h)
    f.SetFillInterior(fill)
    if points:
        f.SetOutputTypeToPoints()
    f.Update()
    out = f.GetOutput()
    count = out.GetFieldData().GetArray("ActiveVoxelCount").GetValue(0)
    return count, out


def cube_shell_volume(r):
    return 12 * r + (3 * math.pi - 12) * r ** 2 + (4 * math.pi / 3 + 8) * r ** 3


class TestOccupancyGridCounts(unittest.TestCase):
    def test_aligned_cube_exact(self):
        cube = vtkCubeSource()  # unit cube centred at the origin, 6 quads
        count, out = voxelize(cube.GetOutputPort(), 1.0 / 20)
        self.assertEqual(count, 21 ** 3 - 19 ** 3)
        self.assertEqual(out.GetNumberOfPoints(), count)
        self.assertAlmostEqual(out.GetFieldData().GetArray("VoxelSize").GetValue(0), 0.05)
        # Every centre is on the surface: max |coordinate| = 0.5.
        for i in range(0, out.GetNumberOfPoints(), 97):
            p = out.GetPoint(i)
            self.assertAlmostEqual(max(abs(c) for c in p), 0.5, places=12)

    def test_rotated_cube_shell(self):
        h = 1.0 / 20
        expected = cube_shell_volume(h * math.sqrt(3) / 2) / h ** 3
        cube = vtkCubeSource()
        for angles in ((17.3, 31.1, 7.7), (40.0, 10.0, 60.0)):
            t = vtkTransform()
            t.Translate(0.0123, 0.0371, -0.0217)
            t.RotateX(angles[0])
            t.RotateY(angles[1])
            t.RotateZ(angles[2])
            moved = vtkTransformFilter()
            moved.SetTransform(t)
            moved.SetInputConnection(cube.GetOutputPort())
            count, _ = voxelize(moved.GetOutputPort(), h)
            self.assertLess(abs(count / expected - 1), 0.015, (angles, count, expected))

    def test_sphere(self):
        R, h = 0.5, 1.0 / 100
        r = h * math.sqrt(3) / 2
        sphere = vtkSphereSource()
        sphere.SetRadius(R)
        sphere.SetCenter(0.013, 0.021, -0.007)
        sphere.SetThetaResolution(256)
        sphere.SetPhiResolution(256)
        filled, out = voxelize(sphere.GetOutputPort(), h, fill=True)
        self.assertEqual(out.GetNumberOfPoints(), filled)
        expected = 4 / 3 * math.pi * (R + r) ** 3 / h ** 3
        self.assertLess(abs(filled / expected - 1), 0.01, (filled, expected))
        ball = 4 / 3 * math.pi * R ** 3 / h ** 3
        self.assertLess(abs(filled / ball - 1), (1 + r / R) ** 3 - 1 + 0.005, (filled, ball))

        shell, _ = voxelize(sphere.GetOutputPort(), h, fill=False)
        expected = 4 / 3 * math.pi * ((R + r) ** 3 - (R - r) ** 3) / h ** 3
        self.assertLess(abs(shell / expected - 1), 0.01, (shell, expected))
        self.assertLess(shell, filled)

    def test_fill_interior_of_slit_sphere(self):
        # A sphere with a meridian slit (EndTheta < 360) is not closed. FillInterior
        # fills it when the slit is below ~1.7 voxels (the rims' shells meet) and
        # leaves only the shell when the slit is 2 voxels or more (documented).
        R, h = 0.5, 1.0 / 40
        for end_theta, slit_voxels, filled_expected in ((358.0, 0.7, True), (350.0, 3.5, False)):
            with self.subTest(slit_voxels=slit_voxels):
                sphere = vtkSphereSource()
                sphere.SetRadius(R)
                sphere.SetThetaResolution(720)
                sphere.SetPhiResolution(128)
                sphere.SetEndTheta(end_theta)
                self.assertAlmostEqual(2 * math.pi * R * (360 - end_theta) / 360 / h,
                                       slit_voxels, places=1)
                shell, _ = voxelize(sphere.GetOutputPort(), h, fill=False)
                filled, _ = voxelize(sphere.GetOutputPort(), h, fill=True)
                if filled_expected:
                    ball = 4 / 3 * math.pi * (R + h * math.sqrt(3) / 2) ** 3 / h ** 3
                    self.assertLess(abs(filled / ball - 1), 0.01, (filled, ball))
                else:
                    self.assertEqual(filled, shell)

    def test_cubes_output_is_closed_boundary(self):
        # Cubes output of a filled sphere: only the outer boundary of the voxel union,
        # a closed quad surface (every edge shared by an even number of quads).
        sphere = vtkSphereSource()
        sphere.SetRadius(0.5)
        sphere.SetThetaResolution(64)
        sphere.SetPhiResolution(64)
        count, out = voxelize(sphere.GetOutputPort(), 1.0 / 25, fill=True, points=False)
        self.assertGreater(out.GetNumberOfPolys(), 0)
        self.assertLess(out.GetNumberOfPolys(), 6 * count)
        edges = {}
        ids = out.GetPolys()
        ids.InitTraversal()
        from vtkmodules.vtkCommonCore import vtkIdList
        cell = vtkIdList()
        while ids.GetNextCell(cell):
            self.assertEqual(cell.GetNumberOfIds(), 4)
            for k in range(4):
                a, b = cell.GetId(k), cell.GetId((k + 1) % 4)
                key = (min(a, b), max(a, b))
                edges[key] = edges.get(key, 0) + 1
        self.assertTrue(all(n % 2 == 0 for n in edges.values()))
        # Cell normals: unit, axis-aligned and outward (a filled ball's boundary faces
        # point away from its centre).
        normals = out.GetCellData().GetNormals()
        self.assertIsNotNone(normals)
        self.assertEqual(normals.GetNumberOfTuples(), out.GetNumberOfPolys())
        from vtkmodules.vtkFiltersCore import vtkCellCenters
        centres = vtkCellCenters()
        centres.SetInputData(out)
        centres.Update()
        for i in range(out.GetNumberOfPolys()):
            n = normals.GetTuple3(i)
            self.assertEqual(sorted(abs(c) for c in n), [0.0, 0.0, 1.0])
            c = centres.GetOutput().GetPoint(i)
            self.assertGreater(sum(n[k] * c[k] for k in range(3)), 0.0)
        # Bounds: voxel cubes reach half a voxel beyond the outermost occupied centres.
        b = out.GetBounds()
        self.assertLess(b[1], 0.5 + 0.5 / 25 + 1.0 / 25 + 1e-9)
        self.assertGreater(b[1], 0.5)

    def test_automatic_voxel_size(self):
        cube = vtkCubeSource()
        f = shaftradiosity.vtkOccupancyGridFilter()
        f.SetInputConnection(cube.GetOutputPort())
        self.assertEqual(f.GetVoxelSize(), 0.0)
        f.Update()
        h = f.GetOutput().GetFieldData().GetArray("VoxelSize").GetValue(0)
        self.assertAlmostEqual(h, math.sqrt(3) / 100)


if __name__ == "__main__":
    unittest.main()
