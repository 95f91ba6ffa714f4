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

    def test_composite_inputs_and_keys(self):
        """Composite inputs (ParaView's representations feed their mapper a
        multiblock) cast their visible blocks; CASTER() and SHADOWING_LIGHT()
        narrow the casters and the lights to those marked."""
        from vtkmodules.vtkCommonCore import vtkInformation
        from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
        from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource
        from vtkmodules.vtkRenderingCore import (
            vtkActor,
            vtkCompositeDataDisplayAttributes,
            vtkLight,
            vtkPolyDataMapper,
            vtkRenderer,
        )
        from vtkmodules.vtkRenderingOpenGL2 import vtkCompositePolyDataMapper2

        def mesh(source, center):
            source.SetCenter(*center)
            source.Update()
            return source.GetOutput()

        def actor(mapper, data):
            mapper.SetInputDataObject(data)
            shown = vtkActor()
            shown.SetMapper(mapper)
            return shown

        shown, hidden = mesh(vtkSphereSource(), (0, 0, 0)), mesh(vtkSphereSource(), (2, 0, 0))
        blocks = vtkMultiBlockDataSet()
        blocks.SetBlock(0, shown)
        blocks.SetBlock(1, hidden)
        attributes = vtkCompositeDataDisplayAttributes()
        attributes.SetBlockVisibility(hidden, False)
        spheres = actor(vtkCompositePolyDataMapper2(), blocks)
        spheres.GetMapper().SetCompositeDataDisplayAttributes(attributes)
        cube = actor(vtkPolyDataMapper(), mesh(vtkCubeSource(), (0, 0, -2)))
        renderer = vtkRenderer()
        renderer.AddActor(spheres)
        renderer.AddActor(cube)
        lights = [vtkLight(), vtkLight()]
        for light, position in zip(lights, ((0, 0, 5), (5, 0, 0))):
            light.SetLightTypeToSceneLight()
            light.SetPosition(*position)
            renderer.AddLight(light)
        p = slicemap.vtkSlicemapTransmittancePass()
        p.SetResolution(64)
        p.SetNumberOfSlices(32)
        renderer.SetPass(p)
        window = effects.offscreen_window(64, 64)
        window.AddRenderer(renderer)
        window.Render()
        self.assertEqual(p.GetNumberOfCasterTriangles(), shown.GetNumberOfPolys() + 12)
        self.assertEqual(p.GetNumberOfShadowingLights(), 2)

        cube.SetPropertyKeys(vtkInformation())
        cube.GetPropertyKeys().Set(slicemap.vtkSlicemapTransmittancePass.CASTER(), 1)
        lights[1].SetInformation(vtkInformation())
        lights[1].GetInformation().Set(slicemap.vtkSlicemapTransmittancePass.SHADOWING_LIGHT(), 1)
        spheres.Modified()
        window.Render()
        self.assertEqual(p.GetNumberOfCasterTriangles(), 12)
        self.assertEqual(p.GetNumberOfShadowingLights(), 1)
        self.assertIs(p.GetShadowingLight(0), lights[1])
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
