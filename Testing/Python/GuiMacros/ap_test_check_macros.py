"""GUI test step (after the plugin's two macros ran from the Macros menu): "Photo to
Pencil Drawing" wrote a grey PNG of the photo's size beside it, under a new name (the
user's boats_pencil.png untouched); "Flow LIC of the Vortex Street" made the LIC and the
shaded speed colouring. Writes ACCENTPENCIL_GUI_MARKER, or the reasons to it + '.failed'."""
import os

from paraview.simple import GetSources
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkJPEGReader, vtkPNGReader

marker = os.environ["ACCENTPENCIL_GUI_MARKER"]
folder = os.path.join(os.path.dirname(marker), "gui_macros")
problems = []
with open(os.path.join(folder, "boats_pencil.png")) as taken:
    if "must not overwrite" not in taken.read():
        problems.append("the macro overwrote the user's boats_pencil.png")
written = os.path.join(folder, "boats_pencil-2.png")
if not os.path.exists(written):
    problems.append(f"no drawing written as {written}: {sorted(os.listdir(folder))}")
else:
    png, jpeg = vtkPNGReader(), vtkJPEGReader()
    png.SetFileName(written)
    jpeg.SetFileName(os.path.join(folder, "boats.jpg"))
    png.Update()
    jpeg.Update()
    if png.GetOutput().GetDimensions() != jpeg.GetOutput().GetDimensions():
        problems.append(f"the drawing is {png.GetOutput().GetDimensions()}, the photo "
                        f"{jpeg.GetOutput().GetDimensions()}")
    rgb = vtk_to_numpy(png.GetOutput().GetPointData().GetScalars()).astype(int)
    if rgb.ndim != 2 or rgb.shape[1] < 3 or (rgb[:, 0] != rgb[:, 1]).any() or (rgb[:, 1] != rgb[:, 2]).any():
        problems.append("the saved drawing is not grey")
    elif rgb[:, 0].std() < 20:
        problems.append("the saved drawing is flat")
names = {proxy.GetXMLName() for proxy in GetSources().values()}
for wanted in ("AccentPencilLineIntegralConvolution", "PythonCalculator"):
    if wanted not in names:
        problems.append(f"the flow macro made no {wanted} ({sorted(names)})")
shaded = [p for p in GetSources().values() if p.GetXMLName() == "PythonCalculator"]
if shaded and shaded[0].GetDataInformation().GetPointDataInformation().GetArrayInformation("ShadedSpeed") is None:
    problems.append("the flow macro made no ShadedSpeed colouring")
with open(marker + (".failed" if problems else ""), "w") as f:
    f.write("; ".join(problems) if problems else
            "Macros menu: Photo to Pencil Drawing wrote boats_pencil-2.png (grey, the photo's "
            "size, boats_pencil.png kept); Flow LIC of the Vortex Street made LIC + ShadedSpeed\n")
