# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch under mpiexec (1 or 2 ranks): the "Render View (Slicemap)" with
transmittance shadows, IceT compositing the ranks' images, against
Testing/Data/Baseline/TestParaViewSlicemapViewParallel.png. The scene is
opaque, so ParaView composites without redistributing the data, and its
sources (a plane, a cylinder, a box) are whole on one rank: each rank shades
its own pieces with its own casters, which gives the serial picture here
(docs/paraview.md says what splits).

Usage: mpiexec -n N pvbatch TestParaViewSlicemapViewParallel.py PLUGIN OUTPUT_DIR"""

import os
import sys

from paraview import simple
from vtkmodules.vtkTestingRendering import vtkTesting

HERE = os.path.dirname(os.path.abspath(__file__))
BASELINE = os.path.join(HERE, "..", "Data", "Baseline", "TestParaViewSlicemapViewParallel.png")
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "Examples", "ParaView"))
from slicemap_view import shadow_scene, slicemap_view  # noqa: E402

from TestParaViewRender import colors_match  # noqa: E402  (the script's folder)


def main(plugin, output):
    simple.LoadPlugin(plugin, ns=globals())
    view = slicemap_view("transmittance")
    view.ViewSize = [320, 240]
    shadow_scene(view, box_opacity=1.0)
    simple.Render(view)
    picture = os.path.join(output, "TestParaViewSlicemapViewParallel.png")
    simple.SaveScreenshot(picture, view, ImageResolution=[320, 240])
    testing = vtkTesting()
    for arg in ("-V", BASELINE, "-T", output):
        testing.AddArgument(arg)
    if testing.RegressionTest(picture, 0.05) != vtkTesting.PASSED or not colors_match(
        picture, BASELINE
    ):
        print(f"{picture} differs from {BASELINE}", file=sys.stderr, flush=True)
        raise SystemExit(1)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
