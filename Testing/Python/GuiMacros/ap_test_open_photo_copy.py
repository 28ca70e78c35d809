"""GUI test step: open a copy of a photograph in the test's temporary folder (the
"Photo to Pencil Drawing" macro writes beside the photo, never into the source tree)."""
import os
import shutil

from paraview.simple import GetActiveViewOrCreate, OpenDataFile, Render, SetActiveSource, Show

folder = os.path.join(os.path.dirname(os.environ["ACCENTPENCIL_GUI_MARKER"]), "gui_macros")
shutil.rmtree(folder, ignore_errors=True)
os.makedirs(folder)
copy = os.path.join(folder, "boats.jpg")
shutil.copy(os.path.join(os.environ["ACCENTPENCIL_SOURCE_DIR"], "Data", "Photographs", "boats.jpg"), copy)
with open(os.path.join(folder, "boats_pencil.png"), "w") as taken:
    taken.write("a file the user had: the macro must not overwrite it\n")
photo = OpenDataFile(copy)
Show(photo, GetActiveViewOrCreate("RenderView"))
SetActiveSource(photo)
Render()
