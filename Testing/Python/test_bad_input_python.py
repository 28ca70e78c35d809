#!/usr/bin/python3
"""Bad numbers and unusual photo types through the filters, from /usr/bin/python3."""
import math
import os
import unittest

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import accentpencil
from accentpencil import vtkAccentedPencilDrawing, vtkPhotographReader

SOURCE = os.environ.get("ACCENTPENCIL_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def filter_classes():
    """Every filter and reader the module exports."""
    return [getattr(accentpencil, name) for name in dir(accentpencil)
            if name.startswith("vtk") and isinstance(getattr(accentpencil, name), type)
            and issubclass(getattr(accentpencil, name), vtk.vtkAlgorithm)]


def record(obj, event):
    """The messages `obj` gives for `event` ("ErrorEvent", "WarningEvent"), not printed."""
    heard = []

    @vtk.calldata_type(vtk.VTK_STRING)
    def hear(caller, name, message):
        heard.append(message)

    obj.AddObserver(event, hear)
    return heard


class NaNIsRefusedEverywhere(unittest.TestCase):
    def test_every_floating_point_setter_keeps_its_value_on_nan(self):
        checked = 0
        for cls in filter_classes():
            for name in dir(cls):
                if not name.startswith("Set") or not hasattr(cls, "Get" + name[3:]):
                    continue
                try:
                    obj = cls()
                except TypeError:  # abstract
                    break
                getter = getattr(obj, "Get" + name[3:])
                try:
                    before = getter()
                except TypeError:
                    continue
                if isinstance(before, float):
                    args = (float("nan"),)
                elif isinstance(before, tuple) and len(before) == 3 and all(isinstance(v, float) for v in before):
                    args = (float("nan"), 0.0, 0.0)
                else:
                    continue
                errors = record(obj, "ErrorEvent")
                getattr(obj, name)(*args)
                after = getter()
                self.assertEqual(after, before, f"{cls.__name__}.{name}(NaN) changed the value to {after}")
                self.assertTrue(errors, f"{cls.__name__}.{name}(NaN) said nothing")
                checked += 1
        # The drawing alone has 15: a setter that lost its check (or a class that lost its
        # setters) shows here.
        self.assertGreaterEqual(checked, 40, checked)

    def test_infinite_values_clamp_to_the_range(self):
        drawing = vtkAccentedPencilDrawing()
        drawing.SetEdgeOffset(float("inf"))
        self.assertEqual(drawing.GetEdgeOffset(), 1.0)
        drawing.SetPaperStrength(float("-inf"))
        self.assertEqual(drawing.GetPaperStrength(), 0.0)


def photo_pixels():
    reader = vtkPhotographReader()
    reader.SetFileName(os.path.join(SOURCE, "Data", "Photographs", "chelsea.png"))
    reader.Update()
    image = reader.GetOutput()
    return image.GetDimensions(), vtk_to_numpy(image.GetPointData().GetScalars()).copy()


def draw(dims, pixels):
    image = vtk.vtkImageData()
    image.SetDimensions(dims)
    array = numpy_to_vtk(pixels, deep=1)
    array.SetName("Photo")
    image.GetPointData().SetScalars(array)
    drawing = vtkAccentedPencilDrawing()
    warnings = record(drawing, "WarningEvent")
    drawing.SetInputData(image)
    drawing.Update()
    pencil = drawing.GetOutput().GetPointData().GetArray("Pencil")
    return vtk_to_numpy(pencil).copy(), warnings


class PhotoTypes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dims, cls.pixels = photo_pixels()
        cls.reference, _ = draw(cls.dims, cls.pixels)

    def test_wide_integer_photos_in_0_255_draw_as_the_8_bit_photo(self):
        # numpy's default integer, VTK's int and unsigned int: the same drawing.
        for dtype in (np.int64, np.int32, np.uint32):
            pencil, warnings = draw(self.dims, self.pixels.astype(dtype))
            np.testing.assert_array_equal(pencil, self.reference, err_msg=str(dtype))

    def test_a_wide_integer_photo_in_0_65535_draws_as_16_bits(self):
        pencil, _ = draw(self.dims, self.pixels.astype(np.int32) * 257)
        self.assertLess(float(np.abs(pencil - self.reference).max()), 0.02)

    def test_a_dark_16_bit_photo_stays_dark(self):
        # 16 bits are 16 bits even when the values happen to stay below 256.
        dark, _ = draw(self.dims, (self.pixels.astype(np.uint16) // 4))
        self.assertGreater(float(np.mean(self.reference) - np.mean(dark)), 0.05)

    def test_a_float_photo_in_0_255_warns_once_and_a_float_photo_in_0_1_does_not(self):
        _, warnings = draw(self.dims, self.pixels.astype(np.float32))
        self.assertEqual(len(warnings), 1, warnings)
        self.assertIn("divide a 0..255 photograph by 255", warnings[0])
        pencil, warnings = draw(self.dims, self.pixels.astype(np.float32) / 255.0)
        self.assertEqual(warnings, [])
        np.testing.assert_array_equal(pencil, self.reference)


if __name__ == "__main__":
    unittest.main()
