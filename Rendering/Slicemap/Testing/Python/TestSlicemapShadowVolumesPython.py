# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkSlicemapShadowVolumePass from Python: the forest scene (slicemap.forest)
with culled, clamped volumes against plain ones (the same image to the
bit, fewer fragments; the balloons culled at least those whose shadow lies far off the ground and
at most those whose shadow's center lies off it, counted here from the sun's
direction), an open caster reported by name, a
positional light refused with a warning, slicemap.forest's example, and the
options' ranges."""

import math
import sys
import unittest

import numpy
import vtk  # noqa: F401
from vtkmodules.vtkCommonCore import vtkCommand

import slicemap
from slicemap import forest

from slicemap_testing import assert_doctests_pass


def balloons_off_ground(renderer, half, radius=0.3):
    """Bounds on the balloons (the casters that do not receive) to cull: those
    whose shadow on z = 0 (a disc of their radius stretched by the sun's
    slant) lies far off the ground square, and those whose shadow's center
    lies off it at all."""
    sun = renderer.GetLights().GetItemAsObject(0)
    d = [f - p for f, p in zip(sun.GetFocalPoint(), sun.GetPosition())]
    stretch = math.hypot(d[0], d[1]) / -d[2] + 1
    surely, maybe = 0, 0
    actors = renderer.GetActors()
    for i in range(actors.GetNumberOfItems()):
        actor = actors.GetItemAsObject(i)
        if actor.GetPropertyKeys().Has(slicemap.vtkSlicemapShadowVolumePass.RECEIVER()):
            continue
        x, y, z = actor.GetPosition()
        off = max(abs(x - z * d[0] / d[2]), abs(y - z * d[1] / d[2])) - half
        surely += off > 2 * radius * stretch + 0.5  # a column and a slice of margin
        maybe += off > 0
    return surely, maybe


class TestSlicemapShadowVolumesPython(unittest.TestCase):
    def test_culled_clamped_as_plain(self):
        renderer, window = forest.forest_scene(size=(240, 240), rows=5, balloons=16, seed=5)
        p = renderer.GetPass()
        self.assertIsInstance(p, slicemap.vtkSlicemapShadowVolumePass)
        window.Render()
        cc = forest.pixels(window)
        casters, culled = p.GetNumberOfCasters(), p.GetNumberOfCulledCasters()
        fragments = p.GetShadowVolumeSamples()
        self.assertEqual(casters, 25 + 16)
        surely, maybe = balloons_off_ground(renderer, 0.6 * 5 + 0.8)
        self.assertGreater(surely, 0)
        self.assertTrue(surely <= culled <= maybe, (surely, culled, maybe))
        p.CullingOff()
        p.ClampingOff()
        window.Render()
        plain = forest.pixels(window)
        self.assertEqual(p.GetNumberOfCulledCasters(), 0)
        self.assertLess(fragments, p.GetShadowVolumeSamples())
        # the same image to the bit (the clamped volumes keep the plain ones' triangles)
        self.assertEqual(numpy.count_nonzero((cc != plain).any(axis=1)), 0)
        p.SetShadowFactor(1.0)
        window.Render()
        self.assertGreater(
            numpy.count_nonzero((forest.pixels(window) != plain).any(axis=1)),
            0.05 * len(cc),
            "the forest has shadows",
        )
        window.Finalize()

    def test_open_caster_is_reported(self):
        renderer, window = forest.forest_scene(size=(120, 120), rows=2)
        sheet = vtk.vtkPlaneSource()
        sheet.SetCenter(0, 0, 2)
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputConnection(sheet.GetOutputPort())
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        renderer.AddActor(forest._keys(actor, True, False))
        errors = []
        p = renderer.GetPass()
        p.AddObserver(vtkCommand.ErrorEvent, lambda obj, event, *a: errors.append(obj))
        window.Render()
        self.assertEqual(p.GetNumberOfCasters(), 4)  # the four trees, not the sheet
        self.assertEqual(len(errors), 1)
        window.Finalize()

    def test_positional_light_is_refused(self):
        renderer, window = forest.forest_scene(size=(120, 120), rows=2)
        renderer.GetLights().GetItemAsObject(0).SetPositional(True)
        warnings = []
        p = renderer.GetPass()
        p.AddObserver(vtkCommand.WarningEvent, lambda obj, event, *a: warnings.append(event))
        window.Render()
        self.assertEqual(len(warnings), 1)
        self.assertEqual(p.GetNumberOfCasters(), 0)
        window.Finalize()

    def test_forest_example(self):
        assert_doctests_pass(self, forest, at_least=3)

    def test_options_are_clamped(self):
        p = slicemap.vtkSlicemapShadowVolumePass()
        self.assertTrue(p.GetCulling() and p.GetClamping())
        p.SetReceiverResolution(1)
        self.assertEqual(p.GetReceiverResolution(), 8)
        p.SetNumberOfSlices(5000)
        self.assertEqual(p.GetNumberOfSlices(), 1024)
        p.SetShadowFactor(-1)
        self.assertEqual(p.GetShadowFactor(), 0.0)
        self.assertEqual(p.GetNumberOfCasters(), 0)  # nothing rendered yet
        with self.assertRaises(ValueError):
            forest.forest_scene(shadows="soft")


if __name__ == "__main__":
    result = unittest.main(exit=False).result
    sys.exit(0 if result.wasSuccessful() else 1)
