# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: the plugin's "Render View (Slicemap)" (SlicemapRenderView) on
Examples/ParaView/slicemap_view.py's scene, against image baselines:
transmittance shadows, shadow volumes and refraction each match their
baseline, while the same scene without shadows, or with the cylinder in
another colour, fails the shadows' baseline (the threshold would catch a
missing or miscoloured shadow); shadows only darken, and darken a region
under the casters. A state file with the view, saved here, loads back in
another run with its properties and picture. A selection in the view picks
what ParaView's render view picks. Bad input (a point cloud, a volume
display, an empty dataset, an open refractive surface) gives warnings and a
plain render. A line casts as a ribbon with ShadowLineWidth.

Usage: pvpython TestParaViewSlicemapView.py PLUGIN OUTPUT_DIR [load-state]
(load-state: load the state file the plain run saved, in a fresh session)"""

import contextlib
import os
import sys

import numpy
from paraview import simple
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkTestingRendering import vtkTesting

from TestParaViewRender import colors_match, pixels  # the script's folder

HERE = os.path.dirname(os.path.abspath(__file__))
BASELINES = os.path.join(HERE, "..", "Data", "Baseline")
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "Examples", "ParaView"))
from slicemap_view import shadow_scene, slicemap_view  # noqa: E402

SIZE = [320, 240]
THRESHOLD = 0.05


def screenshot(view, output, name):
    picture = os.path.join(output, name + ".png")
    simple.Render(view)
    simple.SaveScreenshot(picture, view, ImageResolution=SIZE)
    return picture


def matches(picture, baseline, output):
    """VTK's image regression test of the picture against Baseline/<baseline>.png,
    and its colours pixel by pixel (which VTK 9.2's comparison does not weigh)."""
    testing = vtkTesting()
    path = os.path.join(BASELINES, baseline + ".png")
    for arg in ("-V", path, "-T", output):
        testing.AddArgument(arg)
    passed = testing.RegressionTest(picture, THRESHOLD) == vtkTesting.PASSED
    return passed and colors_match(picture, path)


@contextlib.contextmanager
def captured_messages():
    """VTK's warnings and errors while in the block, as a vtkStringOutputWindow."""
    messages = vtkStringOutputWindow()
    previous = vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(messages)
    try:
        yield messages
    finally:
        vtkOutputWindow.SetInstance(previous)


def check(condition, message):
    if not condition:
        raise SystemExit(message)


def clear():
    """Delete the views and sources: every scene in one session, as in the GUI."""
    for view in simple.GetViews():
        simple.Delete(view)
    for source in list(simple.GetSources().values()):
        simple.Delete(source)


def scene(effect, **colors):
    clear()
    view = slicemap_view(effect)
    view.ViewSize = SIZE
    return view, shadow_scene(view, **colors)


def test_effects(output):
    """Each effect against its baseline; shadows off and a wrong colour fail."""
    pictures = {}
    for effect, baseline in (
        ("transmittance", "TestParaViewSlicemapViewShadows"),
        ("volumes", "TestParaViewSlicemapViewVolumes"),
        ("refraction", "TestParaViewSlicemapViewRefraction"),
    ):
        view, _ = scene(effect)
        pictures[effect] = screenshot(view, output, baseline)
        view.UpdatePropertyInformation()
        lights = view.GetProperty("NumberOfShadowingLights").GetElement(0)
        casters = view.GetProperty("NumberOfShadowCasters").GetElement(0)
        glass = view.GetProperty("NumberOfRefractiveActors").GetElement(0)
        groups = view.GetProperty("NumberOfOpacityGroups").GetElement(0)
        # volumes: the ground is open and the box translucent, so the cylinder alone
        # casts; transmittance: the opaque displays and the half-transparent box
        expected = {
            "transmittance": (1, 2, 3, 0),
            "volumes": (1, 0, 1, 0),
            "refraction": (1, 2, 3, 1),
        }
        found = (lights, groups, casters, glass)
        check(found == expected[effect], f"{effect}: {found}")
        check(matches(pictures[effect], baseline, output), f"{effect} differs from {baseline}")
    view, _ = scene("none")
    plain = screenshot(view, output, "slicemap-view-none")
    check(not matches(plain, "TestParaViewSlicemapViewShadows", output), "no shadows passed")
    view, _ = scene("transmittance", cylinder_color=(0.35, 0.8, 0.25))
    green = screenshot(view, output, "slicemap-view-green")
    check(not matches(green, "TestParaViewSlicemapViewShadows", output), "a green cylinder passed")
    lit, shadowed = pixels(plain), pixels(pictures["transmittance"])
    darker = (lit - shadowed).sum(-1)
    # shadows only take light away (a few edge pixels of the translucent box blend apart)
    check((darker < -6).sum() < 20, f"shadows brightened {(darker < -6).sum()} pixels")
    shadow = darker > 60
    rows = numpy.nonzero(shadow)[0]
    check(shadow.sum() > 800, f"only {shadow.sum()} pixels in shadow")  # 1182 here
    # the shadows fall on the ground below the casters: the lower half (the
    # reader's rows start at the bottom)
    check(rows.mean() < SIZE[1] / 2, f"the shadow's mean row {rows.mean():.0f} is too high")
    return pictures


def test_lines(output):
    """A line (a strand of hair) casts as a ribbon of ShadowLineWidth, and
    nothing (with a warning) without one."""
    with captured_messages() as messages:
        view, _ = scene("transmittance")
        strand = simple.Line(Point1=[-1.6, -1.2, 1.4], Point2=[1.6, -1.2, 1.4], Resolution=32)
        simple.Show(strand, view)
        bare = pixels(screenshot(view, output, "slicemap-view-line-bare"))
        view.UpdatePropertyInformation()
        casters = view.GetProperty("NumberOfShadowCasters").GetElement(0)
    check(casters == 3, f"{casters} casters with a line and no line width")
    check("draws lines only" in messages.GetOutput(), "no warning of the line")
    view.ShadowLineWidth = 0.15
    ribbon = pixels(screenshot(view, output, "slicemap-view-line-ribbon"))
    view.UpdatePropertyInformation()
    casters = view.GetProperty("NumberOfShadowCasters").GetElement(0)
    check(casters == 4, f"{casters} casters with a line width")
    darker = ((bare - ribbon).sum(-1) > 60).sum()
    check(darker > 100, f"the ribbon's shadow darkened {darker} pixels")


def save_state(output):
    """A .pvsm of the view with options changed, for load_state() in another run."""
    view, _ = scene("transmittance")
    view.TransmittanceSlices = 96
    view.ShadowLight = "All Lights"
    state = os.path.join(output, "slicemap-view.pvsm")
    simple.SaveState(state)
    return state


def load_state(output):
    """The .pvsm loads back with the view, its properties and its picture."""
    clear()
    simple.LoadState(os.path.join(output, "slicemap-view.pvsm"))
    views = [v for v in simple.GetViews() if v.GetXMLName() == "SlicemapRenderView"]
    check(len(views) == 1, f"the state has {len(views)} Slicemap views")
    loaded = views[0]
    check(loaded.TransmittanceSlices == 96, f"slices {loaded.TransmittanceSlices}")
    check(loaded.ShadowLight == "All Lights", f"light {loaded.ShadowLight}")
    loaded.ShadowLight = "Light Kit Key Light"
    loaded.TransmittanceSlices = 128
    loaded.ViewSize = SIZE
    picture = screenshot(loaded, output, "slicemap-view-state")
    check(matches(picture, "TestParaViewSlicemapViewShadows", output), "the loaded state differs")


def selected_cells(view):
    """{source name: cells} a rectangle selection over the whole view picks."""
    simple.Render(view)
    simple.SelectSurfaceCells(Rectangle=[0, 0, SIZE[0] - 1, SIZE[1] - 1], View=view)
    picked = {}
    for (name, _), source in simple.GetSources().items():
        selection = source.GetSelectionInput(source.Port)
        if selection:
            extract = simple.ExtractSelection(Input=source, Selection=selection)
            extract.UpdatePipeline()
            picked[name] = extract.GetDataInformation().GetNumberOfCells()
            simple.Delete(extract)
    return picked


def test_selection():
    """Selecting cells in the view (a hardware selector's render) picks what
    ParaView's own render view picks."""
    view, _ = scene("transmittance")
    ours = selected_cells(view)
    clear()
    plain = simple.CreateView("RenderView")
    plain.ViewSize = SIZE
    shadow_scene(plain)
    theirs = selected_cells(plain)
    check(ours == theirs and sum(ours.values()) > 0, f"selected {ours}, the render view {theirs}")


def test_bad_input(output):
    """Points, a volume, an empty dataset and an open refractive surface:
    warnings naming them, and a render."""
    with captured_messages() as messages:
        view, (ground, _, _) = scene("refraction")
        view.RefractiveRepresentations = [ground]
        cloud = simple.Show(simple.PointSource(NumberOfPoints=200, Radius=0.5), view)
        cloud.SetRepresentationType("Points")
        wavelet = simple.Wavelet(WholeExtent=[0, 10, 0, 10, 0, 10])
        simple.Show(wavelet, view).SetRepresentationType("Volume")
        empty = simple.Clip(Input=simple.Sphere(), ClipType="Plane", Invert=0)
        empty.ClipType.Origin = [0, 0, 100]
        empty.ClipType.Normal = [0, 0, 1]
        simple.Show(empty, view)
        picture = screenshot(view, output, "slicemap-view-bad-input")
    text = messages.GetOutput()
    for words in ("is not closed: it does not refract", "is no surface display", "has no data"):
        check(words in text, f"no warning '{words}' in: {text}")
    check(pixels(picture).std() > 5, "the bad input's render is blank")


def run(plugin, output, part):
    simple.LoadPlugin(plugin, ns=globals())
    if part == "load-state":
        load_state(output)
        return
    test_effects(output)
    test_lines(output)
    save_state(output)
    test_selection()
    test_bad_input(output)


def main(plugin, output, part="all"):
    try:
        run(plugin, output, part)
    except SystemExit as failure:  # said first: pvpython 5.11 crashes after a SystemExit
        print(failure, file=sys.stderr, flush=True)
        raise


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
