#!/usr/bin/python3
"""LIC picture of a 2D flow: the README's flow-visualization example and, until the
pencil pipeline lands, the main job.

    /usr/bin/python3 Examples/Python/flow_lic.py [INPUT.vti] [-o OUTPUT.png]
        [--vectors NAME] [--length L] [--fast]

Reads a 2D vtkImageData with a vector point array (default: Data/Flow/vortex_street.vti),
convolves white noise along it, equalizes the histogram, shades a colouring of the
speed with the streaks (numpy) and writes a PNG.
"""
import argparse
import os
import sys

import vtk  # noqa: F401  (ParaView's VTK; loads the modules used below)
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

from accentpencil import vtkLineIntegralConvolution

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_INPUT = os.path.join(HERE, "..", "..", "Data", "Flow", "vortex_street.vti")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("input", nargs="?", default=DEFAULT_INPUT)
    parser.add_argument("-o", "--output", default="flow_lic.png")
    parser.add_argument("--vectors", default="Velocity", help="vector point array")
    parser.add_argument("--length", type=int, default=20, help="samples each way")
    parser.add_argument("--fast", action="store_true", help="FastLIC streamline reuse")
    args = parser.parse_args(argv)

    reader = vtkXMLImageDataReader()
    reader.SetFileName(args.input)
    reader.Update()
    if reader.GetOutput().GetPointData().GetArray(args.vectors) is None:
        sys.exit(f"{args.input}: no point array '{args.vectors}'")

    lic = vtkLineIntegralConvolution()
    lic.SetInputConnection(reader.GetOutputPort())
    lic.SetInputArrayToProcess(0, 0, 0, 0, args.vectors)  # 0 = point data
    lic.SetKernelHalfLength(args.length)
    lic.SetContrastEnhancement(vtkLineIntegralConvolution.HISTOGRAM_EQUALIZATION)
    if args.fast:
        lic.SetAlgorithm(vtkLineIntegralConvolution.STREAMLINE_REUSE)

    lic.Update()
    out = lic.GetOutput()
    nx, ny, _ = out.GetDimensions()
    streaks = vtk_to_numpy(out.GetPointData().GetArray("LIC")).reshape(ny, nx)
    speed = np.linalg.norm(vtk_to_numpy(out.GetPointData().GetArray(args.vectors)), axis=1)
    speed = (speed / max(speed.max(), 1e-30)).reshape(ny, nx)
    # Grey streaks shading a blue-to-orange colouring of the speed.
    slow, fast = np.array([0.23, 0.30, 0.75]), np.array([0.90, 0.45, 0.15])
    rgb = (slow + speed[..., None] * (fast - slow)) * (0.3 + 0.7 * streaks[..., None])
    picture = vtkImageData()
    picture.SetDimensions(nx, ny, 1)
    pixels = numpy_to_vtk(np.clip(rgb * 255 + 0.5, 0, 255).astype(np.uint8).reshape(-1, 3), deep=1)
    picture.GetPointData().SetScalars(pixels)
    writer = vtkPNGWriter()
    writer.SetInputData(picture)
    writer.SetFileName(args.output)
    writer.Write()
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
