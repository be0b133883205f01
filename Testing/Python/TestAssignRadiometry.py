"""vtkAssignRadiometryFilter: the table's rows reach the cells they name (by key array
or by cell-id range, with a '*' row for the rest), the file and text forms agree, and
every bad table or mismatch gives one error event and an empty output."""
import os
import unittest

import shaftradiosity
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkStringArray

from srtesting import ErrorCounter, polydata, temporary_folder


def mesh(groups=(0, 0, 1, 2)):
    """Four triangles with a float cell array GroupIds, as vtkOBJReader writes it."""
    pts = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
    pd = polydata(pts, polys=[[0, 1, 2], [0, 2, 3], [0, 1, 3], [1, 2, 3]])
    ids = vtkFloatArray()
    ids.SetName("GroupIds")
    for g in groups:
        ids.InsertNextValue(g)
    pd.GetCellData().AddArray(ids)
    return pd


def assign(pd, table="", key="GroupIds", file_name=""):
    f = shaftradiosity.vtkAssignRadiometryFilter()
    f.SetInputData(pd)
    f.SetKeyArrayName(key)
    f.SetTable(table)
    f.SetTableFileName(file_name)
    errors = ErrorCounter(f)
    f.Update()
    return f.GetOutput(), errors


TABLE = """# a comment line
key, name, emission, reflectance
0, floor, 0, 0.5 0.4 0.3   # trailing comment
1, lamp, 10 9 8, 0.2
2, wall, 0 0 0, 0.7
"""


class TestAssignRadiometry(unittest.TestCase):
    def check_rows(self, out, expected):
        e = out.GetCellData().GetArray("Emission")
        r = out.GetCellData().GetArray("Reflectance")
        self.assertEqual(e.GetNumberOfComponents(), 3)
        for i, (em, re) in enumerate(expected):
            self.assertEqual(e.GetTuple3(i), em, "emission of cell %d" % i)
            self.assertEqual(r.GetTuple3(i), re, "reflectance of cell %d" % i)

    def test_by_group_id(self):
        out, errors = assign(mesh(), TABLE)
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(out.GetNumberOfCells(), 4)
        self.check_rows(out, [((0, 0, 0), (0.5, 0.4, 0.3))] * 2 +
                        [((10, 9, 8), (0.2, 0.2, 0.2)), ((0, 0, 0), (0.7, 0.7, 0.7))])
        self.assertIsNotNone(out.GetCellData().GetArray("GroupIds"), "input arrays kept")

    def test_by_cell_range_and_rest(self):
        out, errors = assign(mesh(), "0-1, two, 1, 0.1\n*, rest, 0, 0.6\n", key="")
        self.assertEqual(errors.count, 0, errors.messages)
        self.check_rows(out, [((1, 1, 1), (0.1, 0.1, 0.1))] * 2 + [((0, 0, 0), (0.6, 0.6, 0.6))] * 2)

    def test_file_is_used_instead_of_text(self):
        with temporary_folder("assign") as folder:
            path = os.path.join(folder, "table.csv")
            with open(path, "w") as f:
                f.write(TABLE)
            out, errors = assign(mesh(), "not, a, table", file_name=path)
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(out.GetCellData().GetArray("Emission").GetTuple3(2), (10, 9, 8))

    def test_result_lights(self):
        f = shaftradiosity.vtkAssignRadiometryFilter()
        f.SetInputData(mesh())
        f.SetKeyArrayName("GroupIds")
        f.SetTable(TABLE)
        lit = shaftradiosity.vtkShaftRadiosityFilter()
        lit.SetInputConnection(f.GetOutputPort())
        errors = ErrorCounter(lit)
        lit.Update()
        self.assertEqual(errors.count, 0, errors.messages)
        self.assertEqual(lit.GetOutput().GetNumberOfCells(), 4)

    def test_bad_input(self):
        bad = {
            "unknown group": (TABLE + "7, ghost, 0, 0.5\n", "GroupIds", "no cell has this key"),
            "cell without a row": ("0, floor, 0, 0.5\n1, lamp, 1, 0.5\n", "GroupIds", "no row"),
            "three fields": ("0, floor, 0\n", "GroupIds", "expected 4 fields"),
            "five fields": ("0, floor, 0, 0.5, 1\n", "GroupIds", "expected 4 fields"),
            "bad key": ("zero, floor, 0, 0.5\n", "GroupIds", "key 'zero'"),
            "reversed range": ("3-1, x, 0, 0.5\n", "", "key '3-1'"),
            "two emission values": ("*, all, 1 2, 0.5\n", "GroupIds", "emission '1 2'"),
            "not a number": ("*, all, 1, half\n", "GroupIds", "reflectance 'half'"),
            "nan": ("*, all, nan, 0.5\n", "GroupIds", "emission 'nan'"),
            "negative emission": ("*, all, -1, 0.5\n", "GroupIds", "must not be negative"),
            "reflectance 1": ("*, all, 1, 1\n", "GroupIds", "[0, 1)"),
            "overlap": ("0-2, a, 1, 0.5\n2, b, 0, 0.5\n", "", "overlaps line 1"),
            "two stars": ("*, a, 1, 0.5\n*, b, 1, 0.5\n", "", "second '*'"),
            "empty": ("# nothing\n\n", "GroupIds", "no rows"),
            "no key array": (TABLE, "MaterialIds", "no numeric cell array 'MaterialIds'"),
        }
        for name, (table, key, message) in bad.items():
            with self.subTest(case=name):
                out, errors = assign(mesh(), table, key=key)
                self.assertEqual(errors.count, 1, errors.messages)
                self.assertIn(message, errors.messages[0])
                self.assertEqual(out.GetNumberOfCells(), 0)
                self.assertEqual(out.GetNumberOfPoints(), 0)

    def test_bad_keys_and_files(self):
        out, errors = assign(mesh(groups=(0, 0.5, 1, 2)), TABLE)
        self.assertEqual(errors.count, 1)
        self.assertIn("no whole number", errors.messages[0])
        self.assertEqual(out.GetNumberOfCells(), 0)
        out, errors = assign(mesh(), file_name="/nonexistent/table.csv")
        self.assertEqual(errors.count, 1)
        self.assertIn("Cannot read", errors.messages[0])
        pd = mesh()
        names = vtkStringArray()
        names.SetName("Names")
        for _ in range(4):
            names.InsertNextValue("x")
        pd.GetCellData().AddArray(names)
        out, errors = assign(pd, TABLE, key="Names")  # a string array is no numeric key
        self.assertEqual(errors.count, 1)
        self.assertEqual(out.GetNumberOfCells(), 0)


if __name__ == "__main__":
    unittest.main()
