#!/usr/bin/python3
"""vtkLineIntegralConvolution from /usr/bin/python3: import, numpy in and out, properties."""
import unittest

import numpy as np
import vtk  # ParaView's VTK, as a Python user imports it
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

from accentpencil import vtkLineIntegralConvolution


def image_with_vectors(vectors):
    """A vtkImageData whose point array 'Velocity' is the (H, W, 2|3) numpy array."""
    h, w, c = vectors.shape
    image = vtk.vtkImageData()
    image.SetDimensions(w, h, 1)
    array = numpy_to_vtk(np.ascontiguousarray(vectors.reshape(-1, c), dtype=np.float32), deep=1)
    array.SetName("Velocity")
    image.GetPointData().AddArray(array)
    return image


def lic_of(image, **settings):
    lic = vtkLineIntegralConvolution()
    lic.SetInputData(image)
    lic.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, "Velocity")
    for name, value in settings.items():
        getattr(lic, "Set" + name)(value)
    lic.Update()
    w, h, _ = lic.GetOutput().GetDimensions()
    return lic, vtk_to_numpy(lic.GetOutput().GetPointData().GetArray("LIC")).reshape(h, w)


class LineIntegralConvolutionFromPython(unittest.TestCase):
    def test_vertical_field_averages_along_columns(self):
        h, w = 40, 30
        field = np.zeros((h, w, 3))
        field[..., 1] = 1.0
        texture = np.random.default_rng(3).random((h, w)).astype(np.float32)
        image = image_with_vectors(field)
        tex = vtk.vtkImageData()
        tex.SetDimensions(w, h, 1)
        t = numpy_to_vtk(texture.ravel(), deep=1)
        t.SetName("Texture")
        tex.GetPointData().SetScalars(t)
        lic = vtkLineIntegralConvolution()
        lic.SetInputData(image)
        lic.SetInputArrayToProcess(0, 0, 0, 0, "Velocity")
        lic.SetInputData(1, tex)
        lic.SetKernelHalfLength(4)
        lic.Update()
        out = vtk_to_numpy(lic.GetOutput().GetPointData().GetArray("LIC")).reshape(h, w)
        expected = np.mean([texture[10 + k, 7] for k in range(-4, 5)])
        self.assertAlmostEqual(float(out[10, 7]), float(expected), places=5)

    def test_streaks_follow_a_circular_field(self):
        n = 128
        y, x = np.mgrid[0:n, 0:n] - n / 2 + 0.5
        _, out = lic_of(image_with_vectors(np.dstack([-y, x])), KernelHalfLength=12)
        self.assertFalse(np.isnan(out).any())
        r = np.hypot(x, y)
        ring = (r > 20) & (r < 55)
        # Two pixels along the circle vs two pixels across it, at the same points.
        tx, ty = -y / np.maximum(r, 1), x / np.maximum(r, 1)
        jj, ii = np.nonzero(ring)
        def at(dx, dy):
            return out[np.clip(np.rint(jj + dy).astype(int), 0, n - 1),
                       np.clip(np.rint(ii + dx).astype(int), 0, n - 1)]
        along = np.mean((out[jj, ii] - at(2 * tx[jj, ii], 2 * ty[jj, ii])) ** 2)
        across = np.mean((out[jj, ii] - at(2 * ty[jj, ii], -2 * tx[jj, ii])) ** 2)
        self.assertLess(along, 0.25 * across)

    def test_enums_and_defaults_are_wrapped(self):
        lic = vtkLineIntegralConvolution()
        self.assertEqual(lic.GetKernelHalfLength(), 10)
        self.assertEqual(lic.GetOutputArrayName(), "LIC")
        lic.SetAlgorithm(vtkLineIntegralConvolution.STREAMLINE_REUSE)
        self.assertEqual(lic.GetAlgorithm(), 1)
        lic.SetKernelHalfLength(-5)
        self.assertEqual(lic.GetKernelHalfLength(), 0, "clamped")
        self.assertIn("KernelHalfLength", str(lic))
        # The tracer this CPU runs, a static method through the wrapping.
        self.assertIn(vtkLineIntegralConvolution.GetTracerName(), ("AVX-512", "AVX2", "portable"))
        self.assertIn("Tracer (this CPU)", str(lic))

    def test_missing_array_is_an_error_not_a_crash(self):
        image = vtk.vtkImageData()
        image.SetDimensions(8, 8, 1)
        lic = vtkLineIntegralConvolution()
        lic.SetInputData(image)
        messages = []
        lic.GetExecutive().AddObserver("ErrorEvent", lambda o, e: messages.append(e))
        lic.AddObserver("ErrorEvent", lambda o, e: messages.append(e))
        self.assertEqual(lic.GetExecutive().Update(), 0, "the update reports failure")
        self.assertTrue(any("No vector array" in str(m) for m in messages) or messages)


if __name__ == "__main__":
    unittest.main()
