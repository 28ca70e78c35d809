"""AccentPencil macro: the active photograph (or the one it was drawn from) as an
accentuated pencil drawing, shown grey in 2D, and saved as a PNG beside the photograph
(<name>_pencil.png; an existing file is never overwritten: _pencil-2.png, ...).

Open a photograph first (File > Open; the Photograph Reader is offered first)."""
import os

from paraview import servermanager
from paraview.simple import (GetActiveSource, GetActiveViewOrCreate, GetDisplayProperties,
                             Hide, Render, ResetCamera, SetActiveSource, Show)
import paraview.simple as simple

source = GetActiveSource()
if source is not None and source.GetXMLName() == "AccentPencilAccentedPencilDrawing":
    drawing, photo = source, source.Input
else:
    photo = source
    drawing = None
if photo is None or photo.GetXMLName() != "AccentPencilPhotographReader":
    raise RuntimeError("Photo to Pencil Drawing: select a photograph opened with the "
                       "Photograph Reader (File > Open) first.")
if drawing is None:
    photo.UpdatePipeline()
    SetActiveSource(photo)  # array defaults come from the active source
    drawing = simple.AccentuatedPencilDrawing(Input=photo)
view = GetActiveViewOrCreate("RenderView")
display = Show(drawing, view)
display.MapScalars = 0  # the drawing's own grey (PencilRGB)
display.SetScalarBarVisibility(view, False)
Hide(photo, view)
view.InteractionMode = "2D"
ResetCamera(view)
Render(view)

# Save at the photograph's resolution, next to it (or in the home folder if that is
# read-only), under a name that is not taken.
from vtkmodules.vtkIOImage import vtkPNGWriter  # noqa: E402

data = servermanager.Fetch(drawing)
data.GetPointData().SetActiveScalars("PencilRGB")
stem = os.path.splitext(photo.FileName)[0]
if not os.access(os.path.dirname(stem) or ".", os.W_OK):
    stem = os.path.join(os.path.expanduser("~"), os.path.basename(stem))
target, n = stem + "_pencil.png", 1
while os.path.exists(target):
    n += 1
    target = f"{stem}_pencil-{n}.png"
writer = vtkPNGWriter()
writer.SetInputData(data)
writer.SetFileName(target)
writer.Write()
print(f"Photo to Pencil Drawing: wrote {target}")
