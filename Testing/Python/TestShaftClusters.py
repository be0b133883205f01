"""vtkShaftGeometryFilter's ClusterLevel: the shaft of a hierarchical link, between the
boxes of the clusters that hold two cells at a depth of the tree. Its extent box is the
bounds of every cell of the two clusters, as the radiosity filter's Cluster array names
them at the same depth; two cells in one cluster are an error."""
import unittest

import shaftradiosity
from vtkmodules.util.numpy_support import vtk_to_numpy

from srtesting import ErrorCounter


def cornell():
    source = shaftradiosity.vtkCornellBoxSource()
    source.SetSubdivisions(3)
    source.Update()
    return source.GetOutput()


def clusters(pd, level):
    f = shaftradiosity.vtkShaftRadiosityFilter()
    f.SetInputData(pd)
    f.SetClusterLevel(level)
    f.SetReceiverSamples(1)
    f.SetTargetError(0.1)
    f.Update()
    a = f.GetOutput().GetCellData().GetArray("Cluster")
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())]


def bounds_of(pd, cells):
    lo, hi = [1e300] * 3, [-1e300] * 3
    for c in cells:
        b = pd.GetCell(c).GetBounds()
        for k in range(3):
            lo[k], hi[k] = min(lo[k], b[2 * k]), max(hi[k], b[2 * k + 1])
    return lo, hi


class ShaftClusters(unittest.TestCase):
    def test_link_shaft_spans_both_clusters(self):
        pd = cornell()
        level = 3
        cluster = clusters(pd, level)
        emitter = 0
        receiver = next(c for c in range(len(cluster)) if cluster[c] != cluster[emitter])
        f = shaftradiosity.vtkShaftGeometryFilter()
        f.SetInputData(pd)
        f.SetEmitterId(emitter)
        f.SetReceiverId(receiver)
        f.SetClusterLevel(level)
        errors = ErrorCounter(f)
        f.Update()
        self.assertEqual(errors.count, 0, errors.messages)
        members = [c for c in range(len(cluster)) if cluster[c] in (cluster[emitter], cluster[receiver])]
        self.assertGreater(len(members), 2)
        lo, hi = bounds_of(pd, members)
        extent = vtk_to_numpy(f.GetOutput(0).GetFieldData().GetArray("ExtentBox")).reshape(6)
        tolerance = float(vtk_to_numpy(f.GetOutput(0).GetFieldData().GetArray("ShaftTolerance"))[0])
        span = max(h - l for l, h in zip(lo, hi))
        for k in range(3):  # the extent box as (min, max) per axis
            self.assertAlmostEqual(extent[2 * k], lo[k], delta=tolerance + 1e-9 * span)
            self.assertAlmostEqual(extent[2 * k + 1], hi[k], delta=tolerance + 1e-9 * span)
        # The pair's own shaft is smaller: without ClusterLevel the items are the cells.
        f.SetClusterLevel(-1)
        f.Update()
        alone = vtk_to_numpy(f.GetOutput(0).GetFieldData().GetArray("ExtentBox")).reshape(6)
        self.assertGreater(sum(extent[1::2] - extent[::2]), sum(alone[1::2] - alone[::2]))

    def test_one_cluster_is_an_error(self):
        f = shaftradiosity.vtkShaftGeometryFilter()
        f.SetInputData(cornell())
        f.SetEmitterId(0)
        f.SetReceiverId(5)
        f.SetClusterLevel(0)
        errors = ErrorCounter(f)
        f.Update()
        self.assertEqual(f.GetOutput(0).GetNumberOfCells(), 0)
        self.assertTrue(any("deeper level" in m for m in errors.messages), errors.messages)


if __name__ == "__main__":
    unittest.main()
