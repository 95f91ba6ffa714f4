# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""For the ParaView GUI (paraview --script=gui_shadows.py, the plugin on
PV_PLUGIN_PATH as build-paraview/bin/paraview sets it): the tree of
slicemap.effects (branches.vtp, foliage.vtp and ground.vtp in
$SLICEMAP_SCENE_DIR, written by scripts/paraview-screenshot.sh) in a
"Render View (Slicemap)" instead of the render view, with transmittance
shadows of the half-transparent leaves from the light kit's key light; the
view stays active, so its properties fill the panel.
scripts/paraview-screenshot.sh takes docs/paraview-shadows.png of it."""

import os

import paraview.simple as simple


def main():
    folder = os.environ["SLICEMAP_SCENE_DIR"]
    layout = simple.GetLayout()
    simple.Delete(simple.GetActiveView())
    view = simple.CreateView("SlicemapRenderView")
    simple.AssignViewToLayout(view=view, layout=layout, hint=0)
    for name, color, opacity in (
        ("ground", (0.85, 0.82, 0.72), 1.0),
        ("branches", (0.45, 0.3, 0.18), 1.0),
        ("foliage", (0.3, 0.6, 0.25), 0.55),
    ):
        reader = simple.XMLPolyDataReader(
            registrationName=name, FileName=[os.path.join(folder, name + ".vtp")]
        )
        shown = simple.Show(reader, view)
        shown.AmbientColor = shown.DiffuseColor = list(color)
        shown.Opacity = opacity
    view.OrientationAxesVisibility = 0
    view.ShadowMode = "Transmittance"
    view.TransmittanceResolution = 1024
    view.TransmittanceSlices = 256
    view.KeyLightElevation = 60
    view.CameraPosition = [4.6, -4.6, 2.6]
    view.CameraFocalPoint = [0.0, 0.0, 1.1]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    simple.SetActiveSource(None)  # the panel shows the view's properties
    simple.SetActiveView(view)
    simple.Render(view)


main()
