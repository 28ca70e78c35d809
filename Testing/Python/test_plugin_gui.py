"""Run inside the ParaView GUI (paraview --script=this --exit, under Xvfb): the plugin
is auto-loaded from PV_PLUGIN_PATH, the filter runs and renders, and a screenshot is
saved; a photograph opened as a user opens it (OpenDataFile: the plugin's reader) draws
as a grey picture (R = G = B in the screenshot); the seven pencil stages chain with
their defaults into the whole drawing. Writes ACCENTPENCIL_GUI_MARKER only if all of
that worked. The screenshots are the README's (Documentation/Images, copied by hand)."""
import os
import sys

from paraview.simple import (ColorBy, GetActiveView, Hide, OpenDataFile, Render, ResetCamera,
                             SaveScreenshot, SetActiveSource, Show, XMLImageDataReader)
import paraview.simple as simple

source = os.environ["ACCENTPENCIL_SOURCE_DIR"]
marker = os.environ["ACCENTPENCIL_GUI_MARKER"]
reader = XMLImageDataReader(FileName=[os.path.join(source, "Data", "Flow", "vortex_street.vti")])
out_dir = os.path.dirname(marker)


def screenshot_rgb(path):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    png = vtkPNGReader()
    png.SetFileName(path)
    png.Update()
    w, h, _ = png.GetOutput().GetDimensions()
    return vtk_to_numpy(png.GetOutput().GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]


photo = OpenDataFile(os.path.join(source, "Data", "Photographs", "boats.jpg"))
if photo.GetXMLName() != "AccentPencilPhotographReader":
    sys.exit(f"FAIL: the GUI opened the photo with {photo.GetXMLName()}")
photo.UpdatePipeline()
SetActiveSource(photo)
drawing = simple.AccentuatedPencilDrawing(Input=photo)
Show(drawing)
Hide(photo)
view = GetActiveView()
view.ViewSize = [800, 540]
view.OrientationAxesVisibility = 0
ResetCamera()
Render()
drawing_shot = os.path.join(out_dir, "paraview_gui_drawing.png")
SaveScreenshot(drawing_shot, view)
rgb = screenshot_rgb(drawing_shot).astype(int)
centre = rgb[rgb.shape[0] // 3: 2 * rgb.shape[0] // 3, rgb.shape[1] // 3: 2 * rgb.shape[1] // 3]
if abs(centre[:, :, 0] - centre[:, :, 1]).max() > 1 or abs(centre[:, :, 1] - centre[:, :, 2]).max() > 1:
    sys.exit("FAIL: the drawing is not grey on screen (R, G, B differ)")
if centre.std() < 20:
    sys.exit(f"FAIL: the drawing on screen is flat (std {centre.std():.1f})")
Hide(drawing)
view.OrientationAxesVisibility = 1

lic = simple.LICLineIntegralConvolution(Input=reader)
lic.Vectors = ["POINTS", "Velocity"]
display = Show(lic)
ColorBy(display, ("POINTS", "LIC"))
view = GetActiveView()
view.ViewSize = [800, 450]
ResetCamera()
Render()
shot = os.path.join(out_dir, "paraview_gui_lic.png")
SaveScreenshot(shot, view)
info = lic.GetDataInformation().GetPointDataInformation().GetArrayInformation("LIC")
sys.path.insert(0, os.path.join(source, "Testing", "Python"))
from stage_chain import check_stage_chain  # noqa: E402

chain = check_stage_chain(source, vars(simple))
if info is not None and os.path.getsize(shot) > 10000:
    with open(marker, "w") as f:
        f.write(f"LIC range {info.GetComponentRange(0)}; screenshots {drawing_shot} {shot}; "
                f"drawing grey on screen; {chain}\n")
