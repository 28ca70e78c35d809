"""Load the AccentPencil plugin in pvpython / pvbatch and run its filters by their
ParaView names. Run by ctest as: pvpython test_plugin_paraview.py (and pvbatch)."""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, XMLImageDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin = os.environ["ACCENTPENCIL_PLUGIN"]
source = os.environ["ACCENTPENCIL_SOURCE_DIR"]
LoadPlugin(plugin, ns=globals())

reader = XMLImageDataReader(FileName=[os.path.join(source, "Data", "Flow", "vortex_street.vti")])
lic = LineIntegralConvolution(Input=reader)  # noqa: F821 (defined by LoadPlugin)
lic.Vectors = ["POINTS", "Velocity"]
lic.KernelHalfLength = 15
lic.ContrastEnhancement = "Histogram Equalization"
lic.UpdatePipeline()

data = servermanager.Fetch(lic)
values = data.GetPointData().GetArray("LIC")
if values is None or data.GetNumberOfPoints() != 384 * 192:
    sys.exit("FAIL: no LIC array on the 384 x 192 output")
array = vtk_to_numpy(values)
if not (array.min() >= 0.0 and array.max() <= 1.0 and array.std() > 0.2):
    sys.exit(f"FAIL: LIC values out of range or flat: {array.min()} {array.max()} {array.std()}")
info = lic.GetDataInformation().GetPointDataInformation().GetArrayInformation("LIC")
print("LIC range", info.GetComponentRange(0))

# Saliency Map and Draw Map on a photograph, by their ParaView names.
from paraview.simple import PNGSeriesReader  # noqa: E402

photo = PNGSeriesReader(FileNames=[os.path.join(source, "Data", "Photographs", "chelsea.png")])
saliency = SaliencyMap(Input=photo)  # noqa: F821
saliency.ConspicuityMaps = 1
draw = DrawMap(Input=saliency)  # noqa: F821
draw.UpdatePipeline()
pd = draw.GetDataInformation().GetPointDataInformation()
for name in ("Saliency", "DrawMap", "ColorConspicuity"):
    info = pd.GetArrayInformation(name)
    if info is None:
        sys.exit(f"FAIL: no {name} array from Saliency Map / Draw Map")
    lo, hi = info.GetComponentRange(0)
    if not (lo >= -1e-6 and abs(hi - 1.0) < 1e-5):
        sys.exit(f"FAIL: {name} range {lo} {hi}")
print("PASS: plugin", plugin, "ran 'Line Integral Convolution', 'Saliency Map', 'Draw Map'")
