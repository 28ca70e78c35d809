"""GUI test step 3 (after Filters > Accentuated Pencil Drawing and Apply were clicked):
what the user sees. The drawing is shown in its own grey (Map Scalars off, R = G = B on
screen), with no colour legend, in a 2D view (parallel projection), fitted. Writes
ACCENTPENCIL_GUI_MARKER only if all of that holds, else the reasons to it + '.failed'."""
import os

from paraview.simple import (GetActiveSource, GetActiveView, GetDisplayProperties, GetScalarBar,
                             GetColorTransferFunction, SaveScreenshot)

marker = os.environ["ACCENTPENCIL_GUI_MARKER"]
problems = []
drawing = GetActiveSource()
view = GetActiveView()
if drawing is None or drawing.GetXMLName() != "AccentPencilAccentedPencilDrawing":
    problems.append(f"active source is {drawing and drawing.GetXMLName()}, not the drawing")
else:
    display = GetDisplayProperties(drawing, view)
    photo = GetDisplayProperties(drawing.Input, view)
    if display.MapScalars != 0:
        problems.append("the drawing is colour-mapped (Map Scalars on)")
    if photo.MapScalars != 0:
        problems.append("the photograph is colour-mapped (Map Scalars on)")
    name = display.ColorArrayName[1]
    if name and GetScalarBar(GetColorTransferFunction(name), view).Visibility:
        problems.append(f"a colour legend is shown for {name}")
    if view.InteractionMode != "2D" or not view.CameraParallelProjection:
        problems.append(f"view in {view.InteractionMode}, parallel {view.CameraParallelProjection}")
    shot = os.path.join(os.path.dirname(marker), "paraview_gui_apply.png")
    SaveScreenshot(shot, view)  # at the view's own size: what the user sees
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    png = vtkPNGReader()
    png.SetFileName(shot)
    png.Update()
    w, h, _ = png.GetOutput().GetDimensions()
    rgb = vtk_to_numpy(png.GetOutput().GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
    centre = rgb[h // 3: 2 * h // 3, w // 3: 2 * w // 3].astype(int)
    if abs(centre[..., 0] - centre[..., 1]).max() > 1 or abs(centre[..., 1] - centre[..., 2]).max() > 1:
        problems.append("the drawing is not grey on screen")
    # Fitted: the drawing (grey, R = G = B) spans the view's width or height, edge to edge.
    grey = (abs(rgb[..., 0].astype(int) - rgb[..., 2]) <= 1)
    cols, rows = grey.mean(axis=0) > 0.5, grey.mean(axis=1) > 0.5
    if max(cols.mean(), rows.mean()) < 0.95:
        problems.append(f"the camera is not fitted: the drawing spans {cols.mean():.0%} x {rows.mean():.0%}")
    if centre.std() < 20:
        problems.append(f"the drawing on screen is flat (std {centre.std():.1f})")
with open(marker + (".failed" if problems else ""), "w") as f:
    f.write("; ".join(problems) if problems else
            "Apply in the GUI: grey drawing, no legend, 2D view, photo in its own colours\n")
