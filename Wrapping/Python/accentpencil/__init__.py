"""AccentPencil: accentuated pencil drawing and CPU line integral convolution for VTK.

    import vtk
    from accentpencil import vtkLineIntegralConvolution

Works in /usr/bin/python3 (with ParaView's vtkmodules), pvpython and pvbatch.
"""
from .AccentPencilLIC import *  # noqa: F401,F403

try:  # absent from a LIC-only build (ACCENTPENCIL_BUILD_PENCIL=OFF)
    from .AccentPencilFilters import *  # noqa: F401,F403
except ImportError as error:
    if "AccentPencilFilters" not in str(error):
        raise

__version__ = "0.1.0"
