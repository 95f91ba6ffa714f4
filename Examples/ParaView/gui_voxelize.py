"""For the ParaView GUI (paraview --script=gui_voxelize.py, the plugin on
PV_PLUGIN_PATH as build-paraview/bin/paraview sets it): open the mesh named
by $SLICEMAP_MESH, voxelize it solid and show the occupied voxels beside the
mesh; the Voxelize filter stays selected, so its properties fill the panel.
scripts/paraview-screenshot.sh takes docs/paraview-gui.png of it."""
import os

from paraview.simple import (ColorBy, GetActiveViewOrCreate, Hide, OpenDataFile, Render,
                             SetActiveSource, Show, Threshold)

reader = OpenDataFile(os.environ["SLICEMAP_MESH"])
voxels = Voxelize(Input=reader, Dimensions=[64, 64, 52], Mode="Solid")  # noqa: F821
inside = Threshold(Input=voxels, Scalars=["POINTS", "Occupancy"],
                   LowerThreshold=1, UpperThreshold=1)
view = GetActiveViewOrCreate("RenderView")
mesh = Show(reader, view)
mesh.Representation = "Wireframe"
mesh.Opacity = 0.3
Hide(voxels, view)
shown = Show(inside, view)
ColorBy(shown, None)
shown.Representation = "Surface With Edges"
shown.DiffuseColor = [0.85, 0.55, 0.3]
view.CameraPosition = [1.6, -2.2, 1.4]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
SetActiveSource(voxels)
Render(view)
