"""The form-factor export through the plugin's proxy in pvpython: FormFactorFileName and
FormFactorFormat exist with their defaults (empty, Automatic), and setting them on
Shaft Radiosity writes a Matrix Market file (forced on a .txt name) that scipy reads."""
import os
import textwrap
import unittest

import scipy.io

from srtesting import run_plugin_script, temporary_folder

SCRIPT = textwrap.dedent(r"""
    import sys
    import paraview.simple as simple
    simple.LoadPlugin(sys.argv[1], remote=False, ns=globals())
    out_file = sys.argv[2]
    box = globals()["CornellBox"](Subdivisions=2)
    lit = globals()["ShaftRadiosity"](Input=box)
    for name, value in (("FormFactorFileName", ""), ("FormFactorFormat", "Automatic")):
        got = lit.GetProperty(name).GetData()
        if got != value:
            print("FAIL default %s = %r, expected %r" % (name, got, value)); sys.exit(1)
    lit.FormFactorFileName = out_file
    lit.FormFactorFormat = "MatrixMarket"  # whatever the file's name
    lit.UpdatePipeline()
    patches = lit.FieldData["Patches"].GetRange(0)[0]
    print("patches", patches)
    print("OK")
""")


class TestFormFactorExportParaView(unittest.TestCase):
    def test_proxy(self):
        with temporary_folder("formfactor_pv") as folder:
            out_file = os.path.join(folder, "box.txt")
            run_plugin_script(self, folder, SCRIPT, out_file)
            with open(out_file) as f:
                self.assertEqual(f.readline().strip(), "%%MatrixMarket matrix coordinate real general")
            F = scipy.io.mmread(out_file)
            self.assertEqual(F.shape[0], F.shape[1])
            self.assertGreater(F.nnz, 0)


if __name__ == "__main__":
    unittest.main()
