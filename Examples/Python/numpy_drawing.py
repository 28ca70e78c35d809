#!/usr/bin/python3
"""From a numpy array to a numpy drawing with vtkAccentedPencilDrawing.

    /usr/bin/python3 Examples/Python/numpy_drawing.py [PHOTO] [-o DRAWING.png]

Any (H, W, 3) uint8 array will do: here it comes from a PNG read by VTK, but it could
come from imageio, PIL or a camera. Rows are flipped because numpy images start at the
top and VTK images at the bottom.
"""
import argparse
import os

import numpy as np
import vtk  # noqa: F401  (ParaView's VTK)
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

from accentpencil import vtkAccentedPencilDrawing

HERE = os.path.dirname(os.path.abspath(__file__))


def draw(rgb, uniform=False, seed=1):
    """(H, W, 3) uint8 -> (H, W) float32 drawing in [0, 1] (1 = paper)."""
    h, w, _ = rgb.shape
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    pixels = numpy_to_vtk(np.ascontiguousarray(rgb[::-1]).reshape(-1, 3), deep=1)
    pixels.SetName("Photograph")
    image.GetPointData().SetScalars(pixels)
    drawing = vtkAccentedPencilDrawing()
    drawing.SetInputData(image)
    drawing.SetUniform(uniform)
    drawing.SetSeed(seed)
    drawing.Update()
    pencil = vtk_to_numpy(drawing.GetOutput().GetPointData().GetArray("Pencil"))
    return pencil.reshape(h, w)[::-1]


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    w, h, _ = reader.GetOutput().GetDimensions()
    data = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).reshape(h, w, -1)
    return np.ascontiguousarray(data[::-1, :, :3])


def write_png(path, grey):
    h, w = grey.shape
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    image.GetPointData().SetScalars(
        numpy_to_vtk((np.clip(grey[::-1], 0, 1) * 255 + 0.5).astype(np.uint8).ravel(), deep=1))
    writer = vtkPNGWriter()
    writer.SetInputData(image)
    writer.SetFileName(path)
    writer.Write()


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("photo", nargs="?",
                        default=os.path.join(HERE, "..", "..", "Data", "Photographs", "coffee.png"))
    parser.add_argument("-o", "--output", default="drawing.png")
    args = parser.parse_args()
    rgb = read_png(args.photo)
    pencil = draw(rgb)
    write_png(args.output, pencil)
    print(f"{rgb.shape} {rgb.dtype} -> {pencil.shape} {pencil.dtype}, ink {1 - pencil.mean():.3f}: "
          f"wrote {args.output}")
