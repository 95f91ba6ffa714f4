# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""For the ParaView GUI (paraview --script=gui_voxelize.py, the plugin on
PV_PLUGIN_PATH as build-paraview/bin/paraview sets it): open the mesh named
by $SLICEMAP_MESH, voxelize it solid and show the occupied voxels; the Voxelize
filter stays selected, so its properties fill the panel.
scripts/paraview-screenshot.sh takes docs/paraview-gui.png of it."""

import os

import paraview.simple as simple
from paraview.simple import (
    ColorBy,
    GetActiveViewOrCreate,
    Hide,
    OpenDataFile,
    Render,
    SetActiveSource,
    Show,
    Threshold,
)


def show_occupied(voxels, view):
    """Show the occupied voxels of `voxels` (a Voxelize output) in `view` as
    surfaces with edges, from the front right; returns the Threshold that
    selects them. TestParaViewRender compares this view with its baseline."""
    inside = Threshold(
        Input=voxels, Scalars=["POINTS", "Occupancy"], LowerThreshold=1, UpperThreshold=1
    )
    shown = Show(inside, view)
    ColorBy(shown, None)
    shown.Representation = "Surface With Edges"
    shown.DiffuseColor = [0.85, 0.55, 0.3]
    shown.EdgeColor = [0.45, 0.27, 0.12]
    view.CameraPosition = [1.2, 0.7, 2.2]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
    view.ResetCamera()
    return inside


def main():
    reader = OpenDataFile(os.environ["SLICEMAP_MESH"])
    # The GUI loaded the plugin before this script's import took the names.
    voxels = simple.Voxelize(Input=reader, Dimensions=[64, 64, 52], Mode="Solid")
    view = GetActiveViewOrCreate("RenderView")
    Hide(reader, view)
    Hide(voxels, view)
    show_occupied(voxels, view)
    SetActiveSource(voxels)
    Render(view)


if __name__ == "__main__":  # the GUI's --script; TestParaViewRender imports it
    main()
