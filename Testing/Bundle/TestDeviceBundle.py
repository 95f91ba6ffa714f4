# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""scripts/device-bundle.sh makes a bundle that runs in a clean environment.

The bundle is made from the build tree, then run.sh runs under `env -i` (no
$DISPLAY, no /usr/local, no build tree on the library path) on Mesa's EGL,
once on the surfaceless platform and once on the device platform (the one
NVIDIA's driver offers). The dynamic loader's log (LD_DEBUG=libs) must show
every VTK and project library loaded from the bundle, nothing from /usr/local
or the build tree; the table must name the GL renderer and the EGL platform,
and its occupied-voxel counts must equal those of the build tree's Python
voxelizer (Debian's VTK) on the same mesh, modes and sizes.

    TestDeviceBundle.py SOURCE_DIR BUILD_DIR
"""

import glob
import os
import re
import subprocess
import sys
import tempfile
import unittest

SOURCE, BUILD = sys.argv[1], sys.argv[2]
SIZES = (24, 48)
MODES = ("solid", "surface", "conservative", "adaptive")
SUBDIVISIONS = 1


def run_bundle(bundle, platform, log_dir):
    env = {
        "SLICEMAP_EGL_PLATFORM": platform,
        "LD_DEBUG": "libs",
        "LD_DEBUG_OUTPUT": os.path.join(log_dir, platform),
    }
    command = [
        "env",
        "-i",
        *(f"{k}={v}" for k, v in env.items()),
        os.path.join(bundle, "run.sh"),
        "--sizes",
        *map(str, SIZES),
        "--modes",
        *MODES,
        "--repeat",
        "1",
        "--subdivisions",
        str(SUBDIVISIONS),
    ]
    done = subprocess.run(command, capture_output=True, text=True, timeout=300)
    logs = ""
    for path in glob.glob(os.path.join(log_dir, platform + ".*")):
        with open(path, errors="replace") as f:
            logs += f.read()
    return done, logs


def table_counts(stdout):
    """{(mode, n): occupied voxels} of the table's rows."""
    rows = re.findall(
        r"^\| (\w+) \| (\d+)\^3 \| [\d.]+ \([\d.]+-[\d.]+\) \| [^|]+ \| (\d+) \|$",
        stdout,
        re.MULTILINE,
    )
    return {(mode, int(n)): int(count) for mode, n, count in rows}


def python_counts():
    """The same voxelizations through the build tree's Python package."""
    from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter

    import slicemap
    from slicemap.scenes import read_mesh

    loop = vtkLoopSubdivisionFilter()
    loop.SetInputData(read_mesh(os.path.join(BUILD, "Data", "meshes", "bunny00.off")))
    loop.SetNumberOfSubdivisions(SUBDIVISIONS)
    loop.Update()
    voxelizer = slicemap.vtkSlicemapVoxelizer()
    voxelizer.SetInputData(loop.GetOutput())
    voxelizer.GenerateAdaptiveGridOff()
    voxelizer.SetFillRuleToParity()
    counts = {}
    for n in SIZES:
        for mode in MODES:
            voxelizer.SetDimensions(n, n, n)
            voxelizer.SetMode(
                {"surface": voxelizer.SURFACE, "conservative": voxelizer.CONSERVATIVE}.get(
                    mode, voxelizer.SOLID
                )
            )
            voxelizer.SetGridType(
                voxelizer.ADAPTIVE_GRID if mode == "adaptive" else voxelizer.UNIFORM_GRID
            )
            voxelizer.Update()
            counts[(mode, n)] = voxelizer.GetNumberOfOccupiedVoxels()
    return counts


class TestDeviceBundle(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(dir=os.path.join(BUILD, "Testing", "Temporary"))
        cls.bundle = os.path.join(cls.tmp.name, "bundle")
        done = subprocess.run(
            [
                os.path.join(SOURCE, "scripts", "device-bundle.sh"),
                "--no-build",
                "--build-dir",
                BUILD,
                "--output",
                cls.bundle,
            ],
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert done.returncode == 0, done.stdout + done.stderr
        cls.summary = done.stdout
        cls.expected = python_counts()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_size_and_contents(self):
        size = sum(
            os.path.getsize(os.path.join(d, f))
            for d, _, files in os.walk(self.bundle)
            for f in files
        )
        self.assertLessEqual(size, 50 * 2**20, self.summary)
        libraries = os.listdir(os.path.join(self.bundle, "lib"))
        self.assertIn("libvtkCommonCore-9.1.so.1", libraries)
        for system in (
            "libc.so.6",
            "libGL.so.1",
            "libEGL.so.1",
            "libGLX.so.0",
            "libGLdispatch.so.0",
            "libOpenGL.so.0",
            "libstdc++.so.6",
        ):
            self.assertNotIn(system, libraries)

    def check_run(self, platform):
        bundle = os.path.realpath(self.bundle)
        with tempfile.TemporaryDirectory() as log_dir:
            done, logs = run_bundle(self.bundle, platform, log_dir)
        self.assertEqual(done.returncode, 0, done.stderr[-3000:])
        self.assertIn(f"context: EGL {platform}", done.stdout)
        self.assertRegex(done.stdout, r"renderer: llvmpipe")
        loaded = set(re.findall(r"calling init: (\S+)", logs))
        bundled = set(os.listdir(os.path.join(bundle, "lib")))
        mine = [
            p for p in loaded if "libvtk" in os.path.basename(p) or os.path.basename(p) in bundled
        ]
        self.assertTrue(any(p.endswith("libvtkCommonCore-9.1.so.1") for p in mine), sorted(loaded))
        outside = [p for p in mine if not os.path.realpath(p).startswith(bundle + "/")]
        self.assertEqual(outside, [], "VTK or bundled libraries loaded from outside the bundle")
        build_lib = os.path.realpath(os.path.join(BUILD, "lib")) + "/"
        elsewhere = [
            p
            for p in loaded
            if p.startswith("/usr/local/") or os.path.realpath(p).startswith(build_lib)
        ]
        self.assertEqual(elsewhere, [], "libraries from /usr/local or the build tree")
        self.assertEqual(table_counts(done.stdout), self.expected, done.stdout)

    def test_surfaceless(self):
        self.check_run("surfaceless")

    def test_device(self):
        self.check_run("device")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1] + sys.argv[3:])  # after SOURCE and BUILD: tests to run
