#!/usr/bin/python3
"""vtkSaliencyMap and vtkDrawMap from /usr/bin/python3, numpy in and out."""
import unittest

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

from accentpencil import vtkDrawMap, vtkSaliencyMap


def image_from_rgb(rgb):
    """(H, W, 3) uint8 numpy -> vtkImageData with RGB point scalars (row 0 at the bottom)."""
    h, w, _ = rgb.shape
    image = vtk.vtkImageData()
    image.SetDimensions(w, h, 1)
    image.GetPointData().SetScalars(numpy_to_vtk(rgb.reshape(-1, 3), deep=1))
    return image


class SaliencyFromPython(unittest.TestCase):
    def test_odd_coloured_square_pops_out(self):
        rgb = np.full((240, 320, 3), 40, np.uint8)
        for k, (x, y) in enumerate([(40, 40), (160, 40), (280, 40), (40, 180), (160, 180), (280, 180), (100, 110)]):
            rgb[y - 12:y + 12, x - 12:x + 12] = (220, 30, 30) if k == 6 else (30, 200, 30)
        saliency = vtkSaliencyMap()
        saliency.SetInputData(image_from_rgb(rgb))
        draw = vtkDrawMap()
        draw.SetInputConnection(saliency.GetOutputPort())
        draw.Update()
        out = draw.GetOutput()
        s = vtk_to_numpy(out.GetPointData().GetArray("Saliency")).reshape(240, 320)
        j, i = np.unravel_index(np.argmax(s), s.shape)
        self.assertLess(np.hypot(i - 100, j - 110), 30, (i, j))
        dm = vtk_to_numpy(out.GetPointData().GetArray("DrawMap"))
        self.assertAlmostEqual(float(dm.min()), 0.0, places=5)
        self.assertAlmostEqual(float(dm.max()), 1.0, places=5)

    def test_defaults_are_the_papers(self):
        s, d = vtkSaliencyMap(), vtkDrawMap()
        self.assertEqual((s.GetPyramidLevels(), s.GetCenterMin(), s.GetCenterMax()), (9, 2, 4))
        self.assertEqual((s.GetDeltaMin(), s.GetDeltaMax(), s.GetOutputScale()), (3, 4, 4))
        self.assertAlmostEqual(d.GetSigmaFraction(), 1 / 12)
        self.assertAlmostEqual(d.GetExponent(), 0.5)
        self.assertEqual(d.GetFocusMode(), vtkDrawMap.NO_FOCUS)


if __name__ == "__main__":
    unittest.main()
