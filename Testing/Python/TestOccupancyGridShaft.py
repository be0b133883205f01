"""vtkOccupancyGridFilter's shaft restriction, checked against an independent shaft.

The shaft of Haines & Wallace between two boxes is the convex hull of the two boxes.
Here that hull is computed by brute force, sharing no code with the engine: every plane
through three of the 16 box corners that has all corners on one side is a hull face.
A point is inside when it is inside every face plane.

Checks: every output voxel centre is inside the hull (within 1e-9); every occupied
voxel centre (the unrestricted output) strictly inside the hull is output, so the two
sets agree except for centres within 1e-9 of the hull surface; ShaftVoxelCount is the
number output and is <= ActiveVoxelCount.
"""
import itertools
import unittest

import numpy as np
import shaftradiosity
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkPlaneSource, vtkSphereSource

TOL = 1e-9


def quad(origin, p1, p2):
    q = vtkPlaneSource()
    q.SetOrigin(origin)
    q.SetPoint1(p1)
    q.SetPoint2(p2)
    return q


def scene(shift=0.0):
    """Cell 0: emitter quad at z = 1; cell 1: receiver quad on z = 0; blockers between.
    `shift` moves the receiver off the lattice plane z = 0."""
    z = shift
    parts = [
        quad((0.1, 0.1, 1.0), (0.3, 0.1, 1.0), (0.1, 0.3, 1.0)),
        quad((0.6, 0.5, z), (0.9, 0.5, z), (0.6, 0.8, z)),
    ]
    sphere = vtkSphereSource()
    sphere.SetCenter(0.45, 0.4, 0.5)
    sphere.SetRadius(0.22)
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(48)
    box = vtkCubeSource()
    box.SetCenter(0.25, 0.65, 0.35)
    box.SetXLength(0.3)
    box.SetYLength(0.2)
    box.SetZLength(0.4)
    floor = quad((-0.2, -0.2, -0.05), (1.2, -0.2, -0.05), (-0.2, 1.2, -0.05))
    append = vtkAppendPolyData()
    for p in parts + [sphere, box, floor]:
        append.AddInputConnection(p.GetOutputPort())
    append.Update()
    return append.GetOutput()


def cell_box(data, cell_id):
    ids = data.GetCell(cell_id).GetPointIds()
    pts = np.array([data.GetPoint(ids.GetId(i)) for i in range(ids.GetNumberOfIds())])
    return pts.min(axis=0), pts.max(axis=0)


def hull_planes(lo_a, hi_a, lo_b, hi_b):
    """Unit outward normals n and offsets d (n.x <= d inside) of the hull faces."""
    corners = []
    for lo, hi in ((lo_a, hi_a), (lo_b, hi_b)):
        for c in itertools.product(*zip(lo, hi)):
            corners.append(c)
    pts = np.unique(np.array(corners), axis=0)
    planes = []
    for i, j, k in itertools.combinations(range(len(pts)), 3):
        n = np.cross(pts[j] - pts[i], pts[k] - pts[i])
        length = np.linalg.norm(n)
        if length < 1e-12:
            continue
        n = n / length
        d = n @ pts[i]
        s = pts @ n - d
        if np.all(s <= TOL):
            planes.append((n, d))
        elif np.all(s >= -TOL):
            planes.append((-n, -d))
    assert planes
    return np.array([p[0] for p in planes]), np.array([p[1] for p in planes])


def hull_distance(points, normals, offsets):
    """Max over faces of the signed distance (< 0 strictly inside, > 0 outside)."""
    return (points @ normals.T - offsets).max(axis=1)


def voxel_centres(data, h, **props):
    f = shaftradiosity.vtkOccupancyGridFilter()
    f.SetInputData(data)
    f.SetVoxelSize(h)
    f.SetOutputTypeToPoints()
    for name, value in props.items():
        getattr(f, "Set" + name)(value)
    f.Update()
    out = f.GetOutput()
    fd = out.GetFieldData()
    pts = vtk_to_numpy(out.GetPoints().GetData()) if out.GetNumberOfPoints() else np.zeros((0, 3))
    return pts, fd


class TestOccupancyGridShaft(unittest.TestCase):
    def check(self, h, shift):
        data = scene(shift)
        lo_a, hi_a = cell_box(data, 0)
        lo_b, hi_b = cell_box(data, 1)
        normals, offsets = hull_planes(lo_a, hi_a, lo_b, hi_b)

        everything, fd_all = voxel_centres(data, h)
        restricted, fd = voxel_centres(data, h, ShaftEmitterId=0, ShaftReceiverId=1)
        total = fd.GetArray("ActiveVoxelCount").GetValue(0)
        shaft_count = fd.GetArray("ShaftVoxelCount").GetValue(0)
        self.assertIsNone(fd_all.GetArray("ShaftVoxelCount"))
        self.assertEqual(total, fd_all.GetArray("ActiveVoxelCount").GetValue(0))
        self.assertEqual(len(everything), total)
        self.assertEqual(len(restricted), shaft_count)
        self.assertGreater(shaft_count, 0)
        self.assertLess(shaft_count, total)

        # 1. every output voxel centre lies in the shaft
        self.assertLessEqual(hull_distance(restricted, normals, offsets).max(), TOL)
        # 2. the output is exactly the occupied voxels in the shaft (up to the boundary)
        dist = hull_distance(everything, normals, offsets)
        keys = lambda pts: set(map(tuple, np.rint(pts / h).astype(np.int64)))
        out_keys = keys(restricted)
        self.assertTrue(out_keys <= keys(everything))
        self.assertTrue(keys(everything[dist < -TOL]) <= out_keys)
        self.assertEqual(len(out_keys), shaft_count)
        inside = int((dist < -TOL).sum())
        boundary = int((np.abs(dist) <= TOL).sum())
        self.assertTrue(inside <= shaft_count <= inside + boundary, (inside, boundary, shaft_count))
        return inside, boundary

    def test_shaft_restriction(self):
        # h = 1/40: lattice planes on both quads, so many centres lie on the shaft's
        # boundary (either answer is right there). h = 0.0173 with the receiver shifted:
        # no centre on the boundary, the sets must agree exactly.
        for h, shift in ((1.0 / 40, 0.0), (0.0173, 0.0041)):
            with self.subTest(h=h):
                inside, boundary = self.check(h, shift)
                if shift:
                    self.assertEqual(boundary, 0)

    def test_swapped_ids_same_shaft(self):
        data = scene()
        a, fa = voxel_centres(data, 0.02, ShaftEmitterId=0, ShaftReceiverId=1)
        b, fb = voxel_centres(data, 0.02, ShaftEmitterId=1, ShaftReceiverId=0)
        self.assertEqual(fa.GetArray("ShaftVoxelCount").GetValue(0),
                         fb.GetArray("ShaftVoxelCount").GetValue(0))

    def test_cubes_output_with_shaft(self):
        f = shaftradiosity.vtkOccupancyGridFilter()
        f.SetInputData(scene())
        f.SetVoxelSize(0.02)
        f.SetShaftEmitterId(0)
        f.SetShaftReceiverId(1)
        f.Update()
        self.assertGreater(f.GetOutput().GetNumberOfPolys(), 0)
        self.assertGreater(f.GetOutput().GetFieldData().GetArray("ShaftVoxelCount").GetValue(0), 0)


if __name__ == "__main__":
    unittest.main()
