"""Run inside the ParaView GUI (paraview --script=this --exit, under Xvfb): the plugin
is auto-loaded from PV_PLUGIN_PATH, the filter runs and renders, and a screenshot is
saved; the seven pencil stages chain with their defaults into the whole drawing.
Writes ACCENTPENCIL_GUI_MARKER only if all of that worked."""
import os
import sys

from paraview.simple import (ColorBy, GetActiveView, Render, ResetCamera, SaveScreenshot,
                             Show, XMLImageDataReader)
import paraview.simple as simple

source = os.environ["ACCENTPENCIL_SOURCE_DIR"]
marker = os.environ["ACCENTPENCIL_GUI_MARKER"]
reader = XMLImageDataReader(FileName=[os.path.join(source, "Data", "Flow", "vortex_street.vti")])
lic = simple.LineIntegralConvolution(Input=reader)
lic.Vectors = ["POINTS", "Velocity"]
lic.ContrastEnhancement = "Histogram Equalization"
display = Show(lic)
ColorBy(display, ("POINTS", "LIC"))
view = GetActiveView()
view.ViewSize = [800, 450]
ResetCamera()
Render()
shot = os.path.join(os.path.dirname(marker), "paraview_gui_lic.png")
SaveScreenshot(shot, view)
info = lic.GetDataInformation().GetPointDataInformation().GetArrayInformation("LIC")
sys.path.insert(0, os.path.join(source, "Testing", "Python"))
from stage_chain import check_stage_chain  # noqa: E402

chain = check_stage_chain(source, vars(simple))
if info is not None and os.path.getsize(shot) > 10000:
    with open(marker, "w") as f:
        f.write(f"LIC range {info.GetComponentRange(0)}; screenshot {shot}; {chain}\n")
