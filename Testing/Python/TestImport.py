"""The wrapped package imports, both classes construct and have the documented defaults."""
import unittest

import shaftradiosity
from vtkmodules.vtkCommonExecutionModel import vtkPolyDataAlgorithm


class TestImport(unittest.TestCase):
    def test_filter_defaults(self):
        f = shaftradiosity.vtkShaftRadiosityFilter()
        self.assertIsInstance(f, vtkPolyDataAlgorithm)
        self.assertEqual(f.GetNumberOfOutputPorts(), 2)
        self.assertEqual(f.GetVisibilityMode(), f.VISIBILITY_SHAFT)
        self.assertEqual(f.GetVisibilityModeAsString(), "Shaft")
        self.assertEqual(f.GetEmitterSamples(), 4)
        self.assertEqual(f.GetReceiverSamples(), 3)
        self.assertEqual(f.GetSolver(), f.SOLVER_AUTOMATIC)
        self.assertEqual(f.GetVisibilityEstimator(), f.ESTIMATOR_EXACT)
        self.assertAlmostEqual(f.GetTargetError(), 1e-3)
        self.assertAlmostEqual(f.GetConvergenceTolerance(), 1e-4)
        self.assertEqual(f.GetMaxIterations(), 0)
        self.assertEqual(f.GetFormFactorKernel(), f.KERNEL_POINT_TO_POLYGON)
        self.assertAlmostEqual(f.GetDefaultReflectance(), 0.5)
        self.assertEqual(f.GetNumberOfThreads(), 0)
        text = str(f)
        for name in ("VisibilityMode", "EmitterSamples", "ReceiverSamples", "Solver",
                     "ConvergenceTolerance", "MaxIterations", "FormFactorKernel",
                     "DefaultReflectance", "NumberOfThreads", "VisibilityEstimator",
                     "TargetError"):
            self.assertIn(name + ":", text)

    def test_setters(self):
        f = shaftradiosity.vtkShaftRadiosityFilter()
        f.SetVisibilityModeToHierarchy()
        self.assertEqual(f.GetVisibilityMode(), 2)
        f.SetVisibilityMode(99)  # clamped to the last mode, Embree
        self.assertEqual(f.GetVisibilityMode(), 4)
        self.assertEqual(f.GetVisibilityModeAsString(), "Embree")
        f.SetSolverToGathering()
        self.assertEqual(f.GetSolverAsString(), "Gathering")
        f.SetFormFactorKernelToDisk()
        self.assertEqual(f.GetFormFactorKernelAsString(), "Disk")
        for asked, got in ((0, 1), (1, 1), (2, 3), (3, 3), (5, 6), (7, 7), (20, 7)):
            f.SetReceiverSamples(asked)
            self.assertEqual(f.GetReceiverSamples(), got)
        f.SetDefaultReflectance(1.5)
        self.assertLess(f.GetDefaultReflectance(), 1.0)

    def test_source(self):
        s = shaftradiosity.vtkCornellBoxSource()
        self.assertEqual(s.GetNumberOfInputPorts(), 0)
        self.assertEqual(s.GetScene(), s.SCENE_CORNELL_BOX)
        self.assertEqual(s.GetSubdivisions(), 8)
        s.SetSubdivisions(2)
        s.Update()
        out = s.GetOutput()
        self.assertGreater(out.GetNumberOfPolys(), 0)
        for name in ("Emission", "Reflectance"):
            a = out.GetCellData().GetArray(name)
            self.assertIsNotNone(a, name)
            self.assertEqual(a.GetNumberOfComponents(), 3)
            self.assertEqual(a.GetNumberOfTuples(), out.GetNumberOfCells())
        self.assertGreater(out.GetCellData().GetArray("Emission").GetRange(-1)[1], 0)


if __name__ == "__main__":
    unittest.main()
