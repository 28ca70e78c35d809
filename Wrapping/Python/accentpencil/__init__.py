"""AccentPencil: accentuated pencil drawing and CPU line integral convolution for VTK.

    import vtk
    from accentpencil import vtkLineIntegralConvolution

Works in /usr/bin/python3 (with ParaView's vtkmodules), pvpython and pvbatch.
"""
from .AccentPencilFilters import *  # noqa: F401,F403

__version__ = "0.1.0"
