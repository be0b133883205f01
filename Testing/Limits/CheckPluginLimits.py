"""The option limits agree everywhere: the engine's OptionLimits.h (printed by
ShaftRadiosityOptionLimits), the ParaView XML domains of the Shaft Radiosity proxy and the
clamps of the wrapped vtkShaftRadiosityFilter setters. So do the option enums: each XML
EnumerationDomain lists the engine enum's values, each under the enumerator's name in
words ("AllObjects" is "All Objects"), and the VTK setter clamps to the same values.

usage: CheckPluginLimits.py <ShaftRadiosityOptionLimits> <ShaftRadiosityFilter.xml>"""
import json
import re
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ET

LIMITS_EXE, XML_FILE = sys.argv[1], sys.argv[2]


def engine_limits():
    out = subprocess.run([LIMITS_EXE], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def xml_properties():
    root = ET.parse(XML_FILE).getroot()
    proxy = root.find(".//SourceProxy[@name='ShaftRadiosity']")
    assert proxy is not None, "no ShaftRadiosity proxy in " + XML_FILE
    return {p.get("name"): p for p in proxy if p.get("name")}


def in_words(name):
    """The XML's text for an enumerator: a space before each capital that ends a word."""
    return re.sub(r"(?<=[a-z])(?=[A-Z])", " ", name)


class PluginLimits(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.limits = engine_limits()
        cls.enumerations = cls.limits.pop("Enumerations")
        cls.props = xml_properties()

    def range_of(self, name):
        prop = self.props[name]
        domain = prop.find("IntRangeDomain")
        if domain is None:
            domain = prop.find("DoubleRangeDomain")
        self.assertIsNotNone(domain, name + " has no range domain")
        return domain.get("min"), domain.get("max")

    def test_ranges_match_engine(self):
        for name, lim in self.limits.items():
            if "allowed" in lim:
                continue
            with self.subTest(name=name):
                lo, hi = self.range_of(name)
                self.assertIsNotNone(lo, name + ": XML domain without min")
                self.assertEqual(float(lo), lim["min"], name + " min")
                if "max" in lim:
                    self.assertIsNotNone(hi, name + ": XML domain without max")
                    self.assertEqual(float(hi), lim["max"], name + " max")
                else:
                    self.assertIsNone(hi, name + ": XML max, the engine has none")

    def test_receiver_samples_enumeration(self):
        prop = self.props["ReceiverSamples"]
        values = sorted(int(e.get("value")) for e in prop.iter("Entry"))
        self.assertEqual(values, self.limits["ReceiverSamples"]["allowed"])

    def test_enumerations_match_engine(self):
        self.assertEqual(sorted(self.enumerations),
                         sorted(["VisibilityMode", "Solver", "VisibilityEstimator", "FormFactorKernel", "Mode"]))
        for name, entries in self.enumerations.items():
            with self.subTest(name=name):
                domain = self.props[name].find("EnumerationDomain")
                self.assertIsNotNone(domain, name + " has no EnumerationDomain")
                xml = [(int(e.get("value")), e.get("text")) for e in domain.iter("Entry")]
                engine = [(value, in_words(enumerator)) for value, enumerator in entries]
                self.assertEqual(sorted(xml), engine,
                                 name + ": XML entries (value, text) against the engine's enum")
                default = int(self.props[name].get("default_values"))
                self.assertIn(default, [value for value, _ in entries], name + " default")

    def test_vtk_setters_clamp_to_engine_enumerations(self):
        import shaftradiosity
        f = shaftradiosity.vtkShaftRadiosityFilter()
        for name, entries in self.enumerations.items():
            with self.subTest(name=name):
                values = [value for value, _ in entries]
                self.assertEqual(getattr(f, "Get%sMinValue" % name)(), min(values))
                self.assertEqual(getattr(f, "Get%sMaxValue" % name)(), max(values))

    def test_default_values_lie_inside(self):
        for name, lim in self.limits.items():
            with self.subTest(name=name):
                default = float(self.props[name].get("default_values"))
                if "allowed" in lim:
                    self.assertIn(int(default), lim["allowed"])
                    continue
                self.assertGreaterEqual(default, lim["min"])
                if "max" in lim:
                    self.assertLessEqual(default, lim["max"])

    def test_vtk_setters_clamp_to_engine_limits(self):
        import shaftradiosity
        f = shaftradiosity.vtkShaftRadiosityFilter()
        for name, lim in self.limits.items():
            with self.subTest(name=name):
                lo = getattr(f, "Get%sMinValue" % name)()
                self.assertEqual(lo, min(lim["allowed"]) if "allowed" in lim else lim["min"])
                if "allowed" in lim:
                    self.assertEqual(getattr(f, "Get%sMaxValue" % name)(), max(lim["allowed"]))
                elif "max" in lim:
                    self.assertEqual(getattr(f, "Get%sMaxValue" % name)(), lim["max"])
        # Out-of-range values are clamped to the limits, not refused later.
        f.SetEmitterSamples(10**6)
        self.assertEqual(f.GetEmitterSamples(), self.limits["EmitterSamples"]["max"])
        f.SetConvergenceTolerance(0.0)
        self.assertEqual(f.GetConvergenceTolerance(), self.limits["ConvergenceTolerance"]["min"])
        f.SetTargetError(1.0)
        self.assertEqual(f.GetTargetError(), self.limits["TargetError"]["max"])
        for n in range(-2, 10):
            f.SetReceiverSamples(n)
            self.assertIn(f.GetReceiverSamples(), self.limits["ReceiverSamples"]["allowed"])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
