"""AccentPencil macro: the bundled vortex street (a 2D flow past a cylinder), its line
integral convolution, and the speed coloured blue (slow) to orange (fast), shaded by the
LIC streaks, as Examples/Python/flow_lic.py does in numpy."""
import os

from paraview import servermanager
from paraview.simple import (GetActiveViewOrCreate, Hide, PythonCalculator, Render, ResetCamera,
                             Show, XMLImageDataReader)
import paraview.simple as simple


def bundled_flow():
    """The vortex street installed beside the plugin (or in the source tree)."""
    tracker = servermanager.vtkPVPluginTracker.GetInstance()
    for i in range(tracker.GetNumberOfPlugins()):
        if tracker.GetPluginName(i) == "AccentPencil":
            folder = os.path.dirname(tracker.GetPluginFileName(i))
            for _ in range(6):
                folder = os.path.dirname(folder)
                for rel in ("share/accentpencil/Data/Flow", "Data/Flow"):
                    path = os.path.join(folder, rel, "vortex_street.vti")
                    if os.path.exists(path):
                        return path
    raise RuntimeError("Flow LIC: the bundled vortex_street.vti was not found beside the plugin")


flow = XMLImageDataReader(FileName=[bundled_flow()])
lic = simple.LICLineIntegralConvolution(Input=flow)
lic.Vectors = ["POINTS", "Velocity"]
lic.KernelHalfLength = 20
shaded = PythonCalculator(Input=lic)
shaded.ArrayName = "ShadedSpeed"
shaded.Expression = (
    "(lambda s, l: numpy.clip(255 * (numpy.outer(1 - s, [0.23, 0.30, 0.75]) + "
    "numpy.outer(s, [0.90, 0.45, 0.15])) * (0.3 + 0.7 * l)[:, None] + 0.5, 0, 255).astype(numpy.uint8))"
    "(mag(inputs[0].PointData['Velocity']) / max(mag(inputs[0].PointData['Velocity'])), "
    "inputs[0].PointData['LIC'])")
view = GetActiveViewOrCreate("RenderView")
for other in simple.GetSources().values():
    Hide(other, view)  # the flow alone, drawn flat
display = Show(shaded, view)
simple.ColorBy(display, ("POINTS", "ShadedSpeed"))
display.MapScalars = 0
display.SetScalarBarVisibility(view, False)
view.InteractionMode = "2D"
ResetCamera(view)
Render(view)
