#!/usr/bin/python3
"""vtkLineIntegralConvolution from /usr/bin/python3: import, numpy in and out, properties."""
import os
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
        self.assertIn(vtkLineIntegralConvolution.GetTracerName(), ("AVX-512", "AVX2", "SSE4.1", "portable"))
        self.assertIn("Tracer (this CPU)", str(lic))

    def test_the_tracer_is_calibrated_or_forced_by_the_environment(self):
        import subprocess
        import sys
        choice = vtkLineIntegralConvolution.GetTracerChoice()
        self.assertTrue(choice.startswith(("calibrated", "the only")), choice)
        probe = "from accentpencil import vtkLineIntegralConvolution as L; print(L.GetTracerName(), '|', L.GetTracerChoice())"
        env = dict(os.environ, ACCENTPENCIL_LIC_TRACER="portable")
        out = subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True, text=True).stdout
        self.assertTrue(out.startswith("portable | forced by ACCENTPENCIL_LIC_TRACER=portable"), out)

    def test_nan_or_zero_spacing_is_an_error(self):
        for spacing in (float("nan"), 0.0):
            image = image_with_vectors(np.ones((16, 16, 2)))
            image.SetSpacing(spacing, 1.0, 1.0)
            lic = vtkLineIntegralConvolution()
            lic.SetInputData(image)
            lic.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, "Velocity")
            messages = []

            @vtk.calldata_type(vtk.VTK_STRING)
            def record(caller, event, message):
                messages.append(message)

            lic.AddObserver("ErrorEvent", record)
            self.assertEqual(lic.GetExecutive().Update(), 0, f"spacing {spacing} was accepted")
            self.assertTrue(any("spacing" in m for m in messages), messages)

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


def surface_of(image):
    """The image as a planar triangulated vtkPolyData (its points, in the same order)."""
    geometry = vtk.vtkImageDataGeometryFilter()
    geometry.SetInputData(image)
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputConnection(geometry.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


def surface_lic_of(surface, **settings):
    lic = vtkLineIntegralConvolution()
    lic.SetInputData(surface)
    lic.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, "Velocity")
    for name, value in settings.items():
        getattr(lic, "Set" + name)(value)
    lic.Update()
    out = lic.GetOutputDataObject(0)
    return lic, out, vtk_to_numpy(out.GetPointData().GetArray("LIC"))


class LineIntegralConvolutionOnPlanarSurfaces(unittest.TestCase):
    """A planar surface (ParaView's Slice) is resampled onto an image in its plane."""

    def setUp(self):
        y, x = np.mgrid[0:60, 0:80].astype(np.float64)
        swirl = np.zeros((60, 80, 3))
        swirl[..., 0], swirl[..., 1] = -(y - 30), (x - 40)
        self.image = image_with_vectors(swirl)

    def test_a_surface_made_of_an_images_pixels_gets_that_images_lic(self):
        _, expected = lic_of(self.image, ContrastEnhancement=2)
        lic, out, values = surface_lic_of(surface_of(self.image), ContrastEnhancement=2,
                                          SliceResolution=(80, 60))
        self.assertTrue(out.IsA("vtkPolyData"))
        self.assertEqual(values.shape[0], 80 * 60)
        self.assertLess(np.abs(values - expected.ravel()).max(), 1e-3)
        # Left to itself, the grid follows the surface's point spacing: about the image's.
        _, auto, _ = surface_lic_of(surface_of(self.image))
        w, h = vtk_to_numpy(auto.GetFieldData().GetArray("LICSliceResolution"))[0]
        self.assertLess(abs(w - 80) / 80, 0.05, w)
        self.assertLess(abs(h - 60) / 60, 0.05, h)

    def test_a_tilted_slice_has_streaks_along_its_field(self):
        # A uniform field along x on a plane, tilted out of every world axis.
        field = np.zeros((60, 80, 3))
        field[..., 0] = 1.0
        surface = surface_of(image_with_vectors(field))
        surface.GetPointData().SetActiveVectors("Velocity")  # what the transform turns
        rotate = vtk.vtkTransform()
        rotate.RotateWXYZ(50, 1, 2, 0.5)
        moved = vtk.vtkTransformPolyDataFilter()
        moved.SetTransform(rotate)
        moved.SetInputData(surface)
        moved.Update()
        _, out, values = surface_lic_of(moved.GetOutput(), ContrastEnhancement=2, KernelHalfLength=8)
        self.assertGreater(values.std(), 0.2, "the LIC on the slice is flat")
        grid = values.reshape(60, 80)[5:-5, 10:-10]  # the points keep the image's order
        along = np.abs(np.diff(grid, axis=1)).mean()
        across = np.abs(np.diff(grid, axis=0)).mean()
        self.assertLess(along, 0.5 * across, f"streaks do not follow the field: {along} vs {across}")

    def test_a_curved_surface_is_refused_with_advice(self):
        sphere = vtk.vtkSphereSource()
        sphere.Update()
        vectors = numpy_to_vtk(np.ones((sphere.GetOutput().GetNumberOfPoints(), 3)), deep=1)
        vectors.SetName("Velocity")
        sphere.GetOutput().GetPointData().AddArray(vectors)
        lic = vtkLineIntegralConvolution()
        lic.SetInputData(sphere.GetOutput())
        lic.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, "Velocity")
        messages = []

        @vtk.calldata_type(vtk.VTK_STRING)
        def record(caller, event, message):
            messages.append(message)

        lic.AddObserver("ErrorEvent", record)
        self.assertEqual(lic.GetExecutive().Update(), 0, "a curved surface must be refused")
        self.assertTrue(any("not a planar" in m and "Surface LIC" in m for m in messages), messages)


if __name__ == "__main__":
    unittest.main()
