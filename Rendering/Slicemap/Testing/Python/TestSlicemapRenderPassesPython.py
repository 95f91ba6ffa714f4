# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The render passes from Python: the demo scenes (transmittance shadows of the
tree, the grass and hair (lines as ribbons), refraction of a glass bunny)
against image baselines (VTK's regression comparison), the refraction volume
against vtkMassProperties, and the passes' options."""

import os
import sys
import unittest

import vtk  # noqa: F401
from vtkmodules.vtkTestingRendering import vtkTesting

import slicemap
from slicemap import effects

HERE = os.path.dirname(os.path.abspath(__file__))
BASELINES = os.path.join(HERE, "..", "Data", "Baseline")
OUTPUT = os.environ.get("SLICEMAP_TEST_OUTPUT", ".")
DATA = os.environ.get(
    "SLICEMAP_TEST_DATA", os.path.join(HERE, "..", "..", "..", "..", "build", "Data")
)


def compare(window, name, threshold=0.05):
    """VTK's image regression test of `window` against Baseline/<name>.png."""
    testing = vtkTesting()
    for arg in ("-V", os.path.join(BASELINES, name + ".png"), "-T", OUTPUT):
        testing.AddArgument(arg)
    testing.SetRenderWindow(window)
    return testing.RegressionTest(threshold) == vtkTesting.PASSED


class TestSlicemapRenderPassesPython(unittest.TestCase):
    def test_tree(self):
        renderer, window = effects.tree_scene(
            size=(320, 240), leaves=1500, resolution=512, slices=128
        )
        window.Render()
        p = effects.transmittance_pass(renderer)
        self.assertIsInstance(p, slicemap.vtkSlicemapTransmittancePass)
        self.assertEqual(p.GetNumberOfShadowingLights(), 1)
        # opaque branches and ground, half-transparent leaves: two opacity groups
        self.assertEqual(p.GetNumberOfOpacityGroups(), 2)
        self.assertAlmostEqual(p.GetOpacityGroupOpacity(1), 35 / 64)  # 0.55 in 1/64 steps
        self.assertGreater(p.GetNumberOfCasterTriangles(), 1500 * 2)
        self.assertTrue(compare(window, "TestSlicemapTransmittanceTree"))
        window.Finalize()

    def test_hair(self):
        renderer, window = effects.hair_scene(
            size=(320, 240), strands=1500, resolution=512, slices=256, width=0.006
        )
        window.Render()
        p = effects.transmittance_pass(renderer)
        self.assertEqual(p.GetLineWidth(), 0.006)
        # each strand of 24 points: 23 segments, two ribbon triangles each
        self.assertGreater(p.GetNumberOfCasterTriangles(), 1500 * 23 * 2)
        self.assertTrue(compare(window, "TestSlicemapTransmittanceHair"))
        window.Finalize()

    def test_grass(self):
        renderer, window = effects.grass_scene(
            size=(320, 240), blades=1500, resolution=512, slices=128
        )
        window.Render()
        self.assertTrue(compare(window, "TestSlicemapTransmittanceGrass"))
        window.Finalize()

    def test_glass_bunny(self):
        from vtkmodules.vtkFiltersCore import vtkMassProperties

        renderer, window, glass = effects.glass_scene(
            os.path.join(DATA, "meshes", "bunny00.off"), size=(320, 240), slices=256
        )
        refraction = renderer.GetPass()
        self.assertIsInstance(refraction, slicemap.vtkSlicemapRefractionPass)
        refraction.ComputeVolumeOn()
        window.Render()
        mass = vtkMassProperties()
        mass.SetInputData(glass.GetMapper().GetInput())
        mass.Update()
        self.assertAlmostEqual(refraction.GetVolume() / mass.GetVolume(), 1.0, delta=0.005)
        self.assertTrue(compare(window, "TestSlicemapRefractionBunny"))
        window.Finalize()

    def test_options_are_clamped(self):
        p = slicemap.vtkSlicemapTransmittancePass()
        p.SetNumberOfSlices(20000)
        self.assertEqual(p.GetNumberOfSlices(), 16384)
        p.SetResolution(1)
        self.assertEqual(p.GetResolution(), 16)
        p.SetLineWidth(-1.0)
        self.assertEqual(p.GetLineWidth(), 0.0)
        self.assertFalse(p.GetAdaptiveSlices())  # per-texel fitting is opt-in
        p.SetBlockerOpacity(3.0)
        self.assertEqual(p.GetBlockerOpacity(), 1.0)
        p.SetAttenuationModeToExtinction()
        self.assertEqual(p.GetAttenuationMode(), p.EXTINCTION)
        self.assertEqual(p.GetNumberOfShadowingLights(), 0)  # nothing rendered yet
        r = slicemap.vtkSlicemapRefractionPass()
        r.SetIndexOfRefraction(0.5)
        self.assertEqual(r.GetIndexOfRefraction(), 1.0)
        r.SetNumberOfSlices(0)
        self.assertEqual(r.GetNumberOfSlices(), 1)
        self.assertEqual(r.GetVolume(), 0.0)


if __name__ == "__main__":
    result = unittest.main(exit=False).result
    sys.exit(0 if result.wasSuccessful() else 1)
