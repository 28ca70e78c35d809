#!/usr/bin/python3
"""Write Data/Flow/vortex_street.vti: an analytic Karman-like vortex street.

Two staggered rows of Lamb-Oseen vortices of opposite sign in a uniform stream, on a
384 x 192 image (spacing 1/64, so the domain is 6 x 3). Point data: "Velocity" (3
components, z = 0) and "Speed". Regenerate with:  /usr/bin/python3 make_vortex_street.py
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

W, H, h = 384, 192, 1.0 / 64
y, x = np.mgrid[0:H, 0:W].astype(np.float64) * h
u = np.full_like(x, 1.0)
v = np.zeros_like(x)
core = 0.18
for k in range(-1, 8):
    for row, sign in ((1.0, 1.0), (2.0, -1.0)):
        cx, cy = 0.4 + 0.8 * k + (0.4 if sign < 0 else 0.0), row
        dx, dy = x - cx, y - cy
        r2 = dx * dx + dy * dy + 1e-12
        # Lamb-Oseen: v_theta = G / (2 pi r) (1 - exp(-r^2 / core^2))
        g = sign * 3.0 * (1.0 - np.exp(-r2 / core**2)) / (2 * np.pi * r2)
        u += -g * dy
        v += g * dx
vel = np.stack([u, v, np.zeros_like(u)], axis=-1).reshape(-1, 3).astype(np.float32)
image = vtkImageData()
image.SetDimensions(W, H, 1)
image.SetSpacing(h, h, 1.0)
va = numpy_to_vtk(vel, deep=1)
va.SetName("Velocity")
image.GetPointData().SetVectors(va)
sa = numpy_to_vtk(np.linalg.norm(vel, axis=1).astype(np.float32), deep=1)
sa.SetName("Speed")
image.GetPointData().AddArray(sa)
writer = vtkXMLImageDataWriter()
writer.SetFileName(os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), "vortex_street.vti"))
writer.SetInputData(image)
writer.SetCompressorTypeToZLib()
# Inline binary: appended data trips the XML reader of this VTK with expat >= 2.6
writer.SetDataModeToBinary()

writer.Write()
