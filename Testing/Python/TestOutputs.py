"""The Cornell box through the filter: output arrays, field data, history, abort."""
import unittest

import shaftradiosity
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkTable

from srtesting import ErrorCounter, finite

FIELDS = ("RaysCast", "ShaftsBuilt", "ShaftsEmpty", "MeanCandidates", "Iterations",
          "Residual", "SolveSeconds", "VisibilitySeconds", "SkippedCells",
          "BackFacingPairs", "ElementsDark", "ElementsLit", "PairsAnsweredByShadowCache",
          "PairsAtDepthLimit", "CrowdedPairs", "PairsShortOfTarget",
          "ShortOfTargetErrorShare")


def cornell(subdivisions=3, **options):
    source = shaftradiosity.vtkCornellBoxSource()
    source.SetSubdivisions(subdivisions)
    f = shaftradiosity.vtkShaftRadiosityFilter()
    f.SetInputConnection(source.GetOutputPort())
    for name, value in options.items():
        getattr(f, "Set" + name)(value)
    return source, f


class TestOutputs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.source, cls.filter = cornell(3, ConvergenceTolerance=1e-3)
        cls.errors = ErrorCounter(cls.filter)
        cls.filter.Update()
        cls.out = cls.filter.GetOutput()
        cls.input = cls.source.GetOutput()

    def test_no_errors(self):
        self.assertEqual(self.errors.count, 0, self.errors.messages)

    def test_geometry_passed_through(self):
        self.assertEqual(self.out.GetNumberOfCells(), self.input.GetNumberOfCells())
        self.assertEqual(self.out.GetNumberOfPoints(), self.input.GetNumberOfPoints())
        self.assertIsNotNone(self.out.GetCellData().GetArray("Emission"))

    def test_arrays(self):
        n_cells, n_points = self.out.GetNumberOfCells(), self.out.GetNumberOfPoints()
        for data, name, count in ((self.out.GetCellData(), "Radiosity", n_cells),
                                  (self.out.GetCellData(), "Irradiance", n_cells),
                                  (self.out.GetPointData(), "Radiosity", n_points)):
            a = data.GetArray(name)
            self.assertIsNotNone(a, name)
            self.assertEqual(a.GetNumberOfComponents(), 3, name)
            self.assertEqual(a.GetNumberOfTuples(), count, name)
            lo, hi = a.GetRange(-1)
            self.assertTrue(finite(lo) and finite(hi), name)
            self.assertGreaterEqual(lo, 0.0, name)
            self.assertGreater(hi, 0.0, name)

    def test_radiosity_balance(self):
        # B = E + rho * H on every patch, channel by channel.
        cd = self.out.GetCellData()
        b, h = cd.GetArray("Radiosity"), cd.GetArray("Irradiance")
        e, r = cd.GetArray("Emission"), cd.GetArray("Reflectance")
        for i in range(self.out.GetNumberOfCells()):
            for c in range(3):
                expect = e.GetComponent(i, c) + r.GetComponent(i, c) * h.GetComponent(i, c)
                self.assertAlmostEqual(b.GetComponent(i, c), expect,
                                       delta=1e-9 * max(1.0, expect))

    def test_point_radiosity_is_area_weighted_average(self):
        from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter
        sizes = vtkCellSizeFilter()
        sizes.SetInputData(self.out)
        sizes.ComputeAreaOn()
        sizes.Update()
        area = sizes.GetOutput().GetCellData().GetArray("Area")
        cell_b = self.out.GetCellData().GetArray("Radiosity")
        point_b = self.out.GetPointData().GetArray("Radiosity")
        self.out.BuildLinks()
        from vtkmodules.vtkCommonCore import vtkIdList
        cells = vtkIdList()
        for p in range(0, self.out.GetNumberOfPoints(), 7):
            self.out.GetPointCells(p, cells)
            w = sum(area.GetValue(cells.GetId(k)) for k in range(cells.GetNumberOfIds()))
            for c in range(3):
                s = sum(area.GetValue(cells.GetId(k)) * cell_b.GetComponent(cells.GetId(k), c)
                        for k in range(cells.GetNumberOfIds()))
                self.assertAlmostEqual(point_b.GetComponent(p, c), s / w,
                                       delta=1e-6 * max(1.0, s / w))

    def test_field_data(self):
        fd = self.out.GetFieldData()
        for name in FIELDS:
            a = fd.GetArray(name)
            self.assertIsNotNone(a, name)
            self.assertEqual(a.GetNumberOfTuples(), 1, name)
        get = lambda name: fd.GetArray(name).GetTuple1(0)
        # The Exact estimator cuts blockers out of the emitter: the box casts no ray.
        self.assertEqual(get("RaysCast"), 0)
        self.assertGreater(get("PointEvaluations"), 0)
        # Floor elements in the blocks' umbra: proven dark, skipped without a point.
        self.assertGreater(get("ElementsDark"), 0)
        # ...and elements no blocker reaches: integrated whole, without a point.
        self.assertGreater(get("ElementsLit"), 0)
        self.assertGreater(get("ShaftsBuilt"), 0)
        self.assertLessEqual(get("ShaftsEmpty"), get("ShaftsBuilt"))
        self.assertGreater(get("MeanCandidates"), 0)
        self.assertGreater(get("Iterations"), 0)
        self.assertLessEqual(get("Residual"), 1e-3)
        self.assertEqual(get("Converged"), 1)
        self.assertEqual(get("SkippedCells"), 0)
        self.assertGreater(get("BackFacingPairs"), 0)  # the blocks' faces see each other's backs

    def test_max_subdivision_bounds_the_depth(self):
        # MaxSubdivision 1 stops every pair at its first level: fewer receiver points
        # than the automatic depth, more pairs short of their target, and both counted.
        get = lambda f, name: f.GetOutput().GetFieldData().GetArray(name).GetTuple1(0)
        _, shallow = cornell(3, ConvergenceTolerance=1e-3, MaxSubdivision=1)
        shallow.Update()
        self.assertEqual(shallow.GetMaxSubdivision(), 1)
        self.assertLess(get(shallow, "PointEvaluations"), get(self.filter, "PointEvaluations"))
        self.assertGreater(get(shallow, "PairsAtDepthLimit"), get(self.filter, "PairsAtDepthLimit"))
        for f in (shallow, self.filter):
            self.assertEqual(get(f, "PairsShortOfTarget"), get(f, "PairsAtDepthLimit"))
        shallow.SetMaxSubdivision(99)  # clamped to the engine's limit
        self.assertEqual(shallow.GetMaxSubdivision(), 12)

    def test_crowded_pairs_are_counted_and_short_of_target_announced(self):
        # A room of boxes: some pairs have more blockers than the one-by-one cut takes.
        # They are cut exactly (no ray cast) and counted in CrowdedPairs. Asked for more
        # than the depth limit gives, the solve says how many pairs stopped short of it.
        from srtesting import WarningCounter
        source = shaftradiosity.vtkCornellBoxSource()
        source.SetSceneToClutteredRoom()
        source.SetBoxes(40)
        source.SetSubdivisions(4)
        f = shaftradiosity.vtkShaftRadiosityFilter()
        f.SetInputConnection(source.GetOutputPort())
        f.SetMaxSubdivision(1)
        warnings = WarningCounter(f)
        f.Update()
        get = lambda name: f.GetOutput().GetFieldData().GetArray(name).GetTuple1(0)
        self.assertGreater(get("CrowdedPairs"), 0)
        self.assertEqual(get("RaysCast"), 0)
        self.assertGreater(get("PowerErrorEstimate"), f.GetTargetError())
        said = [m for m in warnings.messages if "PairsShortOfTarget" in m]
        self.assertEqual(len(said), 1, warnings.messages)
        self.assertIn("%d of " % int(get("PairsShortOfTarget")), said[0])
        self.assertIn("MaxSubdivision 1", said[0])
        share = get("ShortOfTargetErrorShare")
        self.assertGreater(share, 0)
        self.assertLessEqual(share, 1)
        self.assertIn("hold %.3g%% of" % (100 * share), said[0])

    def test_gathering_reports_its_stored_matrix(self):
        # The stored matrix keeps its non-zero entries only: its memory as field data,
        # at most what every entry with its error and column index would take; the
        # other solvers keep none and write none.
        _, f = cornell(2, Solver=1)
        f.Update()
        fd = f.GetOutput().GetFieldData()
        n = fd.GetArray("Patches").GetTuple1(0)
        mib = fd.GetArray("StoredMatrixMiB").GetTuple1(0)
        self.assertGreater(mib, 0)
        self.assertLessEqual(mib, (12 * n * n + 8 * (n + 1)) / 1048576.0)
        _, p = cornell(2, Solver=0)
        p.Update()
        self.assertIsNone(p.GetOutput().GetFieldData().GetArray("StoredMatrixMiB"))

    def test_hierarchical_solve_reports_its_links(self):
        # The hierarchical solver's links and shafts as field data, consistent with each
        # other; the pairwise solvers write none of them.
        _, f = cornell(2, Solver=3)
        f.Update()
        get = lambda name: f.GetOutput().GetFieldData().GetArray(name).GetTuple1(0)
        self.assertEqual(get("SolverUsed"), 3)
        self.assertGreater(get("HierarchyLinks"), 0)
        self.assertEqual(get("HierarchyLinks"), get("HierarchyLeafLinks") + get("HierarchyClusterLinks"))
        by_level = f.GetOutput().GetFieldData().GetArray("HierarchyLinksByLevel")
        self.assertEqual(sum(by_level.GetValue(i) for i in range(by_level.GetNumberOfTuples())),
                         get("HierarchyLinks"))
        self.assertGreater(get("HierarchyPasses"), 0)
        self.assertGreater(get("HierarchyLinkMiB"), 0)
        self.assertIsNone(self.filter.GetOutput().GetFieldData().GetArray("HierarchyLinks"))
        self.assertIsNone(self.filter.GetOutput().GetCellData().GetArray("Cluster"))
        # The hierarchy drawn: each patch's cluster at a level, more of them deeper.
        counts = []
        for level in (0, 2, 4):
            f.SetClusterLevel(level)
            f.Update()
            a = f.GetOutput().GetCellData().GetArray("Cluster")
            counts.append(len(set(a.GetValue(i) for i in range(a.GetNumberOfTuples()))))
        self.assertEqual(counts[0], 1)
        self.assertLessEqual(counts[1], 4)
        self.assertGreater(counts[2], counts[1])

    def test_stopped_by_max_iterations_is_marked_partial(self):
        # Three shots of progressive refinement: a warning, Converged 0, an estimate that
        # says the answer cannot be bounded, and still B = E + rho H on every patch.
        _, f = cornell(3, Solver=0, MaxIterations=3)
        errors = ErrorCounter(f)
        f.Update()
        out = f.GetOutput()
        fd = out.GetFieldData()
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(fd.GetArray("Converged").GetTuple1(0), 0)
        self.assertEqual(fd.GetArray("Iterations").GetTuple1(0), 3)
        self.assertGreater(fd.GetArray("Residual").GetTuple1(0), 1e-4)
        self.assertGreater(fd.GetArray("ErrorEstimate").GetTuple1(0), 0.1)
        cd = out.GetCellData()
        b, h = cd.GetArray("Radiosity"), cd.GetArray("Irradiance")
        e, r = cd.GetArray("Emission"), cd.GetArray("Reflectance")
        for i in range(out.GetNumberOfCells()):
            for c in range(3):
                expect = e.GetComponent(i, c) + r.GetComponent(i, c) * h.GetComponent(i, c)
                self.assertAlmostEqual(b.GetComponent(i, c), expect,
                                       delta=1e-9 * max(1.0, expect))

    def test_history(self):
        table = self.filter.GetOutputDataObject(1)
        self.assertIsInstance(table, vtkTable)
        self.assertGreater(table.GetNumberOfRows(), 0)
        cols = [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())]
        self.assertEqual(cols, ["Step", "Seconds", "Residual", "RaysCast"])
        residual = table.GetColumnByName("Residual")
        values = [residual.GetValue(i) for i in range(residual.GetNumberOfTuples())]
        # Conjugate gradients (the automatic choice here) need not lower the residual at
        # every step; progressive refinement must.
        _, progressive = cornell(3, Solver=0)
        progressive.Update()
        p = progressive.GetOutputDataObject(1).GetColumnByName("Residual")
        shots = [p.GetValue(i) for i in range(p.GetNumberOfTuples())]
        self.assertGreater(len(shots), 2)
        for a, b in zip(shots, shots[1:]):
            self.assertLessEqual(b, a * (1 + 1e-12) + 1e-15)
        self.assertLessEqual(values[-1], 1e-3)
        self.assertGreater(values[0], values[-1])
        rays = table.GetColumnByName("RaysCast")
        self.assertLessEqual(rays.GetValue(rays.GetNumberOfTuples() - 1),
                             self.out.GetFieldData().GetArray("RaysCast").GetValue(0))

    def test_visibility_modes_agree(self):
        # Shaft culling changes the cost, not the answer (same rays, fewer tests): with
        # the Sampled estimator, which casts rays in every mode.
        _, r = cornell(3, ConvergenceTolerance=1e-3, VisibilityEstimator=1)
        r.Update()
        ref = r.GetOutput().GetCellData().GetArray("Radiosity")
        for mode in (1, 2):
            _, f = cornell(3, ConvergenceTolerance=1e-3, VisibilityMode=mode, VisibilityEstimator=1)
            f.Update()
            b = f.GetOutput().GetCellData().GetArray("Radiosity")
            worst = max(abs(b.GetValue(i) - ref.GetValue(i)) / max(ref.GetValue(i), 1e-3)
                        for i in range(ref.GetNumberOfValues()))
            self.assertLess(worst, 1e-6, "mode %d" % mode)
        _, f = cornell(3, ConvergenceTolerance=1e-3, VisibilityMode=0)
        f.Update()
        self.assertEqual(f.GetOutput().GetFieldData().GetArray("RaysCast").GetValue(0), 0)

    def test_embree_mode(self):
        # Embree answers the same rays in float32 (./run installs libembree-dev, so the
        # plugin is built with it). A ray whose float32 answer flips can steer the adaptive
        # integration elsewhere, so the ray counts agree closely, not exactly.
        _, ref = cornell(3, ConvergenceTolerance=1e-3, VisibilityEstimator=1, VisibilityMode=2)
        ref.Update()
        _, f = cornell(3, ConvergenceTolerance=1e-3, VisibilityEstimator=1)
        f.SetVisibilityModeToEmbree()
        errors = ErrorCounter(f)
        f.Update()
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(f.GetVisibilityModeAsString(), "Embree")
        rays = lambda g: g.GetOutput().GetFieldData().GetArray("RaysCast").GetValue(0)
        self.assertGreater(rays(f), 0)
        self.assertLess(abs(rays(f) - rays(ref)), 1e-3 * rays(ref))
        a = ref.GetOutput().GetCellData().GetArray("Radiosity")
        b = f.GetOutput().GetCellData().GetArray("Radiosity")
        worst = max(abs(b.GetValue(i) - a.GetValue(i)) / max(a.GetValue(i), 1e-3)
                    for i in range(a.GetNumberOfValues()))
        self.assertLess(worst, 1e-4)

    def test_abort_gives_empty_outputs(self):
        _, f = cornell(3)
        def abort(caller, event):
            caller.SetAbortExecute(1)
        f.AddObserver(vtkCommand.ProgressEvent, abort)
        f.Update()
        self.assertEqual(f.GetOutput().GetNumberOfCells(), 0)
        self.assertEqual(f.GetOutputDataObject(1).GetNumberOfRows(), 0)

    def test_abort_inside_one_long_pair(self):
        # Two facing combs of 6000 vertices: their one pair (the contour integral over
        # the two boundaries) takes about 6 s. The progress events must keep coming while
        # it runs (on this, the calling thread), so that an abort set after 0.5 s stops
        # the filter within about a second.
        import time
        from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
        from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
        teeth, points, cells = 3000, vtkPoints(), vtkCellArray()
        emission, reflectance = vtkDoubleArray(), vtkDoubleArray()
        emission.SetName("Emission")
        reflectance.SetName("Reflectance")
        for side in (0, 1):
            base = points.GetNumberOfPoints()
            for k in range(2 * teeth + 1):
                points.InsertNextPoint(k / (2 * teeth), 1.0 if k % 2 else 0.8, side)
            points.InsertNextPoint(1, 0, side)
            points.InsertNextPoint(0, 0, side)
            ids = list(range(base, points.GetNumberOfPoints()))
            cells.InsertNextCell(len(ids), ids if side else ids[::-1])
            emission.InsertNextValue(1.0 if side == 0 else 0.0)
            reflectance.InsertNextValue(0.5)
        mesh = vtkPolyData()
        mesh.SetPoints(points)
        mesh.SetPolys(cells)
        mesh.GetCellData().AddArray(emission)
        mesh.GetCellData().AddArray(reflectance)
        f = shaftradiosity.vtkShaftRadiosityFilter()
        f.SetInputData(mesh)
        start = time.monotonic()
        events = []
        def abort(caller, event):
            events.append(time.monotonic() - start)
            if events[-1] > 0.5:
                caller.SetAbortExecute(1)
        f.AddObserver(vtkCommand.ProgressEvent, abort)
        f.Update()
        took = time.monotonic() - start
        print("stopped after %.2f s, %d progress events" % (took, len(events)))
        self.assertLess(took, 2.0)
        self.assertEqual(f.GetOutput().GetNumberOfCells(), 0)


if __name__ == "__main__":
    unittest.main()
