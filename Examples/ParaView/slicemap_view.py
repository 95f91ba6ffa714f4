# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The "Render View (Slicemap)" from pvpython or pvbatch: a ground, an opaque
cylinder and a half-transparent box with transmittance shadows from the light
kit's key light, saved as a picture; --effect picks shadow volumes or
refraction (the box as glass) instead.

Usage: pvpython slicemap_view.py PLUGIN OUTPUT.png
           [--effect transmittance|volumes|refraction|none] [--size W H]
(pvbatch too, under mpiexec: each rank shades its own pieces, see
docs/paraview.md). The plugin is build-paraview/lib/paraview-plugins/Slicemap/Slicemap.so."""

import argparse

from paraview.simple import (
    Box,
    CreateView,
    Cylinder,
    LoadPlugin,
    Plane,
    Render,
    ResetCamera,
    SaveScreenshot,
    Show,
)

# (mode, refraction) of each --effect
EFFECTS = {
    "transmittance": ("Transmittance", 0),
    "volumes": ("Shadow Volumes", 0),
    "refraction": ("Transmittance", 1),
    "none": ("None", 0),
}


def shadow_scene(view, cylinder_color=(0.8, 0.35, 0.25), box_opacity=0.5):
    """Show the scene's three sources in `view` with a fixed camera; returns
    their displays (ground, cylinder, box). The three are whole on one rank of
    a parallel run (a Sphere source splits into pieces, and a rank's pieces
    shadow only its own: docs/paraview.md)."""
    ground = Plane(Origin=[-2, -2, 0], Point1=[2, -2, 0], Point2=[-2, 2, 0])
    cylinder = Cylinder(Center=[-0.6, 0, 0.8], Radius=0.4, Height=1.2, Resolution=48)
    box = Box(Center=[0.8, 0.3, 0.9], XLength=0.8, YLength=0.8, ZLength=0.8)
    displays = []
    for source, color, opacity in (
        (ground, (0.85, 0.82, 0.72), 1.0),
        (cylinder, cylinder_color, 1.0),
        (box, (0.3, 0.5, 0.85), box_opacity),
    ):
        display = Show(source, view)
        display.AmbientColor = display.DiffuseColor = list(color)
        display.Opacity = opacity
        displays.append(display)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.32, 0.34, 0.43]
    view.CameraPosition = [1.0, -5.0, 3.2]
    view.CameraFocalPoint = [0.0, 0.0, 0.4]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    # fitted along that direction, as pvpython's first Render() does to its
    # first view only: every view of the scene then looks the same
    ResetCamera(view)
    return displays


def slicemap_view(effect="transmittance"):
    """A new Slicemap render view with `effect` (a key of EFFECTS) on."""
    view = CreateView("SlicemapRenderView")
    view.ShadowMode, view.Refraction = EFFECTS[effect]
    view.TransmittanceResolution = 512
    view.TransmittanceSlices = 128
    return view


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("plugin")
    parser.add_argument("output")
    parser.add_argument("--effect", choices=sorted(EFFECTS), default="transmittance")
    parser.add_argument("--size", type=int, nargs=2, default=(480, 360))
    parser.add_argument(
        "--box-opacity",
        type=float,
        default=0.5,
        help="below 1 (default 0.5), a parallel run composites in order: ParaView "
        "redistributes the data, so every caster is split among the ranks",
    )
    args = parser.parse_args()
    LoadPlugin(args.plugin, ns=globals())
    view = slicemap_view(args.effect)
    view.ViewSize = list(args.size)
    shadow_scene(view, box_opacity=args.box_opacity)
    Render(view)
    SaveScreenshot(args.output, view, ImageResolution=list(args.size))


if __name__ == "__main__":
    main()
