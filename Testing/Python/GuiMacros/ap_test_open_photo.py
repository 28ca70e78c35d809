"""GUI test step 1 (run from the Macros menu by gui_apply_events.xml): open a photograph
as File > Open does (the reader OpenDataFile picks) and show it."""
import os

from paraview.simple import GetActiveViewOrCreate, OpenDataFile, Render, SetActiveSource, Show

photo = OpenDataFile(os.path.join(os.environ["ACCENTPENCIL_SOURCE_DIR"], "Data", "Photographs",
                                  "boats.jpg"))
Show(photo, GetActiveViewOrCreate("RenderView"))
SetActiveSource(photo)
Render()
