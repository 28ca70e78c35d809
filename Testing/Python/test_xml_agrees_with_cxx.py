#!/usr/bin/python3
"""The plugin's XML and the C++ classes agree: every property's default is the class's
own default (which comes from the core's parameter structs), and every range domain is
the range the class's setter clamps to. Run from /usr/bin/python3 on the build tree."""
import os
import unittest
import xml.etree.ElementTree as ET

import accentpencil

SOURCE = os.environ.get("ACCENTPENCIL_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
XMLS = [os.path.join(SOURCE, "Plugin", name) for name in ("LineIntegralConvolution.xml", "AccentPencilFilters.xml")]

# Where the GUI's default differs from the class's on purpose, and why.
DELIBERATE = {
    ("AccentPencilLineIntegralConvolution", "ContrastEnhancement"):
        "on Apply the GUI shows a histogram-equalized LIC one can see; scripts get the raw "
        "convolution by default",
}


def numeric_properties():
    """(proxy, class, property element, setter, getter) for every Int/Double property."""
    proxies = [p for xml in XMLS for p in ET.parse(xml).getroot().iter("SourceProxy")]
    for proxy in proxies:
        cls = getattr(accentpencil, proxy.get("class"), None)
        if cls is None:
            continue
        for prop in proxy:
            if prop.tag not in ("IntVectorProperty", "DoubleVectorProperty") or not prop.get("command"):
                continue
            if prop.get("number_of_elements", "1") != "1" or prop.find("ArrayListDomain") is not None:
                continue
            setter = prop.get("command")
            getter = "Get" + setter[3:]
            if hasattr(cls, getter):
                yield proxy.get("name"), cls, prop, setter, getter


class XmlAgreesWithCxx(unittest.TestCase):
    def test_defaults(self):
        checked, wrong = 0, []
        for proxy, cls, prop, setter, getter in numeric_properties():
            if prop.get("default_values") is None or (proxy, prop.get("name")) in DELIBERATE:
                continue
            want = float(prop.get("default_values").split()[0])
            got = float(getattr(cls(), getter)())
            if abs(got - want) > 1e-9 * max(1.0, abs(want)):
                wrong.append(f"{proxy}.{prop.get('name')}: XML default {want}, C++ {got}")
            checked += 1
        self.assertEqual(wrong, [], "\n" + "\n".join(wrong))
        self.assertGreater(checked, 60)

    def test_ranges(self):
        checked, wrong = 0, []
        for proxy, cls, prop, setter, getter in numeric_properties():
            domain = prop.find("IntRangeDomain")
            if domain is None:
                domain = prop.find("DoubleRangeDomain")
            if domain is None:
                continue
            obj = cls()
            integer = prop.tag == "IntVectorProperty"
            for bound, probe in (("min", -1e300), ("max", 1e300)):
                if domain.get(bound) is None:
                    continue
                value = int(-2 ** 31 if probe < 0 else 2 ** 31 - 1) if integer else probe
                getattr(obj, setter)(value)
                got = float(getattr(obj, getter)())
                want = float(domain.get(bound))
                if abs(got - want) > 1e-9 * max(1.0, abs(want)):
                    wrong.append(f"{proxy}.{prop.get('name')}: XML {bound} {want}, the C++ "
                                 f"setter clamps to {got}")
                checked += 1
        self.assertEqual(wrong, [], "\n" + "\n".join(wrong))
        self.assertGreater(checked, 40)


if __name__ == "__main__":
    unittest.main()
