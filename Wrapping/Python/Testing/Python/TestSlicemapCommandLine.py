# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The command line: the default scene, real meshes on both backends, bad input."""

import json
import os
import sys
import unittest

from slicemap_test_helpers import TemporaryDirectoryTestCase
from slicemap_test_helpers import run_slicemap as slicemap
from slicemap_testing import gpu_exact_arguments

DATA = os.environ.get("SLICEMAP_TEST_DATA", "")
BUNNY = os.path.join(DATA, "meshes", "bunny00.off")


def last_json(stdout):
    return json.loads(stdout.strip().splitlines()[-1])


def voxelize(mesh, out, dims, *options, env=None):
    """`slicemap voxelize MESH -o OUT --dims NX NY NZ OPTIONS`."""
    return slicemap("voxelize", mesh, "-o", out, "--dims", *map(str, dims), *options, env=env)


def mesh_volume(path):
    """The volume of the mesh at `path` (vtkMassProperties)."""
    from vtkmodules.vtkFiltersCore import vtkMassProperties

    from slicemap import vtkSlicemapOFFReader

    reader = vtkSlicemapOFFReader()
    reader.SetFileName(path)
    mass = vtkMassProperties()
    mass.SetInputConnection(reader.GetOutputPort())
    mass.Update()
    return mass.GetVolume()


class TestCommandLine(TemporaryDirectoryTestCase):
    def test_default_scene(self):
        out, png = self.path("demo.vti"), self.path("demo.png")
        code, stdout, stderr = slicemap("voxelize", "-o", out, "--picture", png, "--stats")
        self.assertEqual(code, 0, stderr)
        stats = last_json(stdout)
        for key in ("triangles", "dims", "bounds", "occupied_voxels", "seconds"):
            self.assertIn(key, stats)
        self.assertIn("context", stats["seconds"])
        self.assertIn("voxelize", stats["seconds"])
        self.assertGreater(stats["occupied_voxels"], 0)
        self.assertEqual(max(stats["dims"]), 256)
        # --backend auto (the default): exact on a software renderer, gpu on a hardware one
        software = any(
            name in stats["renderer"].lower() for name in ("llvmpipe", "softpipe", "swrast")
        )
        self.assertEqual(
            (stats["backend_requested"], stats["backend"]), ("auto", "exact" if software else "gpu")
        )
        self.assertIn("renderer_query", stats["seconds"])
        self.assertTrue(os.path.getsize(out) > 0 and os.path.getsize(png) > 0)
        self.assertEqual([f for f in os.listdir(self.dir) if f.startswith(".slicemap-")], [])

    def test_gpu_equals_exact_on_bunny(self):
        counts = {}
        for backend in ("gpu", "exact"):
            out = self.path(f"bunny-{backend}.vti")
            code, stdout, stderr = slicemap(*gpu_exact_arguments(BUNNY, out, backend))
            self.assertEqual(code, 0, stderr)
            stats = last_json(stdout)
            self.assertEqual(stats["dims"], [97, 64, 80])
            self.assertEqual(stats["triangles"], 75408)
            counts[backend] = stats["occupied_voxels"]
        self.assertEqual(counts["gpu"], counts["exact"])
        self.assertGreater(counts["gpu"], 0)

    def test_user_bounds_clip(self):
        out = self.path("clip.vti")
        bounds = ("0", "1", "-1", "1", "-1", "1")
        code, stdout, stderr = voxelize(BUNNY, out, (32, 32, 32), "--bounds", *bounds, "--stats")
        self.assertEqual(code, 0, stderr)
        self.assertEqual(last_json(stdout)["bounds"], [0, 1, -1, 1, -1, 1])

    def test_headless_without_display(self):
        env = os.environ.copy()
        env.pop("DISPLAY", None)
        code, stdout, stderr = voxelize(
            BUNNY, self.path("headless.vti"), (32, 32, 32), "--stats", "--backend", "gpu", env=env
        )
        self.assertEqual(code, 0, stderr)
        self.assertGreater(last_json(stdout)["occupied_voxels"], 0)

    def test_no_gl_context(self):
        env = os.environ.copy()
        env.pop("DISPLAY", None)
        env["__EGL_VENDOR_LIBRARY_FILENAMES"] = "/nonexistent/egl_vendor.json"  # glvnd: no EGL
        out = self.path("none.vti")
        code, stdout, stderr = slicemap("voxelize", BUNNY, "-o", out, "--backend", "gpu", env=env)
        self.assertNotEqual(code, 0)
        self.assertIn("no OpenGL context", stderr)
        self.assertFalse(os.path.exists(out))
        # auto (the default) takes the exact backend when no context can be made, quietly
        code, stdout, stderr = voxelize(BUNNY, out, (32, 32, 32), "--stats", env=env)
        self.assertEqual(code, 0, stderr)
        self.assertNotIn("WARN", stderr)
        stats = last_json(stdout)
        self.assertEqual(
            (stats["backend"], stats["backend_requested"], stats["renderer"]), ("exact", "auto", "")
        )

    def test_conservative_and_fused(self):
        counts = {}
        for mode, axes in (("surface", "z"), ("conservative", "z"), ("surface", "xyz")):
            out = self.path(f"bunny-{mode}-{axes}.vti")
            code, stdout, stderr = voxelize(
                BUNNY, out, (64, 64, 64), "--mode", mode, "--axes", axes, "--stats"
            )
            self.assertEqual(code, 0, stderr)
            stats = last_json(stdout)
            self.assertEqual(stats["axes"], axes)
            counts[(mode, axes)] = stats["occupied_voxels"]
        # one axis misses steep walls; three axes see more; conservative sees all
        self.assertLess(counts[("surface", "z")], counts[("surface", "xyz")])
        self.assertLess(counts[("surface", "xyz")], counts[("conservative", "z")])

    def test_open_mesh_warns(self):
        holes = os.path.join(DATA, "meshes", "holes.off")
        code, stdout, stderr = voxelize(
            holes, self.path("holes.vti"), (32, 32, 32), "--mode", "solid", "--stats"
        )
        self.assertEqual(code, 0, stderr)
        self.assertIn("304 open edges", stderr)
        self.assertEqual(last_json(stdout)["open_edges"], 304)

    def test_adaptive_grid(self):
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkIOXML import vtkXMLStructuredGridReader

        results = {}
        for backend in ("gpu", "exact"):
            out = self.path(f"adaptive-{backend}.vts")
            options = ("--mode", "solid", "--grid", "adaptive", "--backend", backend, "--stats")
            code, stdout, stderr = voxelize(BUNNY, out, (40, 48, 36), *options)
            self.assertEqual(code, 0, stderr)
            stats = last_json(stdout)
            self.assertEqual(stats["grid"], "adaptive")
            reader = vtkXMLStructuredGridReader()
            reader.SetFileName(out)
            reader.Update()
            grid = reader.GetOutput()
            self.assertEqual(grid.GetDimensions(), (40, 48, 36))
            self.assertEqual(grid.GetNumberOfPoints(), 40 * 48 * 36)
            near = vtk_to_numpy(grid.GetFieldData().GetArray("ColumnNear"))
            far = vtk_to_numpy(grid.GetFieldData().GetArray("ColumnFar"))
            self.assertEqual(len(near), 40 * 48)
            self.assertTrue((near <= far).all())
            # every voxel center lies inside its column's depth range
            z = vtk_to_numpy(grid.GetPoints().GetData())[:, 2].reshape(36, 48 * 40)
            self.assertTrue(((z >= near - 1e-6) & (z <= far + 1e-6)).all())
            occupancy = vtk_to_numpy(grid.GetPointData().GetArray("Occupancy"))
            results[backend] = (occupancy, stats["volume"])
        # GPU and exact backends agree (the GPU's ranges are floats: ties only)
        differ = int((results["gpu"][0] != results["exact"][0]).sum())
        self.assertLessEqual(differ, 2)
        self.assertAlmostEqual(
            results["gpu"][1], results["exact"][1], delta=1e-4 * results["exact"][1]
        )
        # refused: .vti output, conservative mode, fused axes
        for extra, message, status in (
            (["-o", self.path("a.vti")], "must end in .vts", 2),
            (["-o", self.path("a.vts"), "--mode", "conservative"], "supports surface and solid", 1),
            (["-o", self.path("a.vts"), "--axes", "xyz"], "supports surface and solid", 1),
        ):
            code, stdout, stderr = slicemap("voxelize", BUNNY, "--grid", "adaptive", *extra)
            self.assertEqual(code, status, stderr)
            self.assertIn(message, stderr)

    def test_padding(self):
        from slicemap import vtkSlicemapOFFReader

        reader = vtkSlicemapOFFReader()
        reader.SetFileName(BUNNY)
        reader.Update()
        tight = reader.GetOutput().GetBounds()
        code, stdout, stderr = voxelize(
            BUNNY, self.path("tight.vti"), (30, 31, 32), "--padding", "0", "--stats"
        )
        self.assertEqual(code, 0, stderr)
        bounds = last_json(stdout)["bounds"]
        for mine, theirs in zip(bounds, tight):
            self.assertAlmostEqual(mine, theirs, delta=1e-12)
        code, stdout, stderr = voxelize(
            BUNNY, self.path("padded.vti"), (30, 31, 32), "--padding", "2", "--stats"
        )
        self.assertEqual(code, 0, stderr)
        padded = last_json(stdout)["bounds"]
        self.assertAlmostEqual(padded[1] - padded[0], (tight[1] - tight[0]) * 30 / 26)
        code, stdout, stderr = slicemap(
            "voxelize", BUNNY, "-o", self.path("bad.vti"), "--padding", "-1"
        )
        self.assertEqual(code, 2)
        self.assertIn("--padding -1.0 must be >= 0", stderr)

    def test_volume_adaptive(self):
        true_volume = mesh_volume(BUNNY)
        code, stdout, stderr = slicemap(
            "volume", BUNNY, "--dims", "80", "80", "80", "--grid", "adaptive", "--stats"
        )
        self.assertEqual(code, 0, stderr)
        result = last_json(stdout)
        self.assertEqual(result["grid"], "adaptive")
        self.assertIn("seconds", result)
        self.assertLessEqual(result["lower"], true_volume)
        self.assertGreaterEqual(result["upper"], true_volume)
        self.assertLessEqual(abs(result["volume"] - true_volume), result["error_bound"])
        self.assertLess(abs(result["volume"] - true_volume), 0.01 * true_volume)
        # default: the uniform default's bits on 2NX x 2NY x NZ/4
        code, stdout, stderr = slicemap("volume", BUNNY, "--grid", "adaptive", "--stats")
        self.assertEqual(code, 0, stderr)
        result = last_json(stdout)
        nx, ny, nz = result["dims"]
        self.assertEqual(result["adaptive_dims"], [2 * nx, 2 * ny, nz // 4])
        self.assertLessEqual(abs(result["volume"] - true_volume), result["error_bound"])
        self.assertLess(abs(result["volume"] - true_volume), 1e-3 * true_volume)

    def test_volume(self):
        for name in ("bunny00", "armadillo"):
            path = os.path.join(DATA, "meshes", f"{name}.off")
            true_volume = mesh_volume(path)
            code, stdout, stderr = slicemap("volume", path, "--dims", "96", "96", "96", "--stats")
            self.assertEqual(code, 0, stderr)
            result = last_json(stdout)
            self.assertIn("seconds", result)
            # the bracket is guaranteed; the estimate is within 1% on these meshes
            self.assertLessEqual(result["lower"], true_volume)
            self.assertGreaterEqual(result["upper"], true_volume)
            self.assertLess(abs(result["volume"] - true_volume), 0.01 * true_volume)
            self.assertLessEqual(abs(result["volume"] - true_volume), result["error_bound"])
        code, stdout, stderr = slicemap("volume", os.path.join(self.dir, "none.off"))
        self.assertEqual(code, 1)
        self.assertIn("no such file", stderr)

    def test_bad_input(self):
        empty = self.path("empty.off")
        open(empty, "w").close()
        garbage = self.path("garbage.off")
        with open(garbage, "w") as f:
            f.write("this is not a mesh\n")
        truncated = self.path("truncated.off")
        with open(truncated, "w") as f:
            f.write("OFF\n4 2 0\n0 0 0\n1 0 0\n")
        existing = self.path("existing.vti")
        with open(existing, "w") as f:
            f.write("keep me")
        cases = [
            (["voxelize", self.path("missing.stl"), "-o", existing], "no such file"),
            (["voxelize", empty, "-o", existing], "empty"),
            (["voxelize", garbage, "-o", existing], "cannot read"),
            (["voxelize", truncated, "-o", existing], "cannot read"),
            (["voxelize", self.path("mesh.xyz"), "-o", existing], "unsupported format"),
            (["voxelize", BUNNY, "-o", existing, "--dims", "0", "4", "4"], "must be positive"),
            (
                ["voxelize", BUNNY, "-o", existing, "--bounds", "1", "0", "0", "1", "0", "1"],
                "less than",
            ),
            (
                ["voxelize", BUNNY, "-o", existing, "--bounds", "0", "nan", "0", "1", "0", "1"],
                "not finite",
            ),
            (["voxelize", BUNNY, "-o", existing, "--mode", "fluffy"], "invalid choice"),
            (["voxelize", BUNNY, "-o", self.path("no/such/dir/out.vti")], "does not exist"),
            (
                ["voxelize", BUNNY, "-o", self.path("out.png")],
                "must end in one of .vti, .vdb, .npy, .raw",
            ),
            (["voxelize", BUNNY, "-o", existing, "--dims", "2000000", "4", "4"], "exceeds"),
            (["voxelize", BUNNY, "-o", existing, "--dims", "20000", "20000", "20000"], "memory"),
        ]
        for args, message in cases:
            code, stdout, stderr = slicemap(*args)
            self.assertNotEqual(code, 0, f"{args} should fail")
            self.assertIn(message, stderr.lower() if message.islower() else stderr, f"{args}")
            self.assertNotIn("Traceback", stderr, f"{args}")
        with open(existing) as f:
            self.assertEqual(f.read(), "keep me")
        self.assertEqual([f for f in os.listdir(self.dir) if f.startswith(".slicemap-")], [])


class TestExitStatus(TemporaryDirectoryTestCase):
    """0 done, 1 the work failed, 2 a usage error: the same for every subcommand."""

    def test_each_subcommand(self):
        lion = os.path.join(DATA, "meshes", "lion.off")
        small = ["--dims", "24", "24", "24"]
        out = self.path("out.vti")
        cases = [
            # (arguments, status, a piece of stderr)
            (["voxelize", BUNNY, "-o", out, *small, "--quiet"], 0, ""),
            (["voxelize", self.path("none.off"), "-o", out], 1, "no such file"),
            (["voxelize", BUNNY, "-o", self.path("none/out.vti")], 1, "does not exist"),
            (
                ["voxelize", BUNNY, "-o", out, "--bounds", "5", "6", "5", "6", "5", "6"],
                1,
                "miss the mesh",
            ),
            (["voxelize", BUNNY, "-o", out, "--dims", "20000", "20000", "20000"], 1, "memory"),
            (["voxelize", BUNNY, "-o", out, "--bogus"], 2, "usage: slicemap voxelize"),
            (["voxelize", BUNNY, "-o", self.path("uni.vts")], 2, "--grid adaptive"),
            (["voxelize", BUNNY, "-o", self.path("x.txt")], 2, "must end in one of"),
            (["voxelize", BUNNY, "-o", out, "--padding", "-1"], 2, "--padding"),
            (["voxelize", BUNNY, "-o", out, "--picture", self.path("p.jpg")], 2, ".png"),
            (
                ["voxelize", BUNNY, "-o", out, "--bounds", "1", "0", "0", "1", "0", "1"],
                2,
                "less than",
            ),
            (["voxelize", BUNNY, "-o", out, "--dims", "0", "4", "4"], 2, "must be positive"),
            (["voxelize", BUNNY, "-o", out, "--mode", "fluffy"], 2, "invalid choice"),
            (["volume", BUNNY, *small], 0, ""),
            (["volume", self.path("none.off")], 1, "no such file"),
            (["volume", lion, *small], 0, "winding solid"),  # open: not guaranteed
            (["volume", lion, *small, "--fill", "nonzero"], 1, "open"),
            (["volume", lion, *small, "--fill", "nonzero", "--allow-open"], 0, "not guaranteed"),
            (["volume", lion, *small, "--grid", "adaptive"], 1, "--grid uniform"),
            (["volume", BUNNY, "--bogus"], 2, "usage: slicemap volume"),
            (["volume", BUNNY, "--dims", "a", "b", "c"], 2, "not an integer"),
            (["volume", BUNNY, "--grid", "deformed"], 2, "invalid choice"),
            ([], 2, ""),
            (["frobnicate"], 2, "invalid choice"),
        ]
        for args, status, message in cases:
            with self.subTest(args=args):
                code, stdout, stderr = slicemap(*args)
                self.assertEqual(code, status, stderr)
                self.assertIn(message, stderr)
                self.assertNotIn("Traceback", stderr)

    def test_volume_output(self):
        code, stdout, stderr = slicemap("volume", BUNNY, "--dims", "32", "32", "32")
        self.assertEqual(code, 0, stderr)
        lines = stdout.strip().splitlines()
        self.assertEqual(len(lines), 2, stdout)
        self.assertRegex(lines[0], r"^volume \S+ \+- \S+ \(in \[\S+, \S+\], guaranteed")
        result = json.loads(lines[1])
        self.assertEqual(
            sorted(result), ["error_bound", "guaranteed", "lower", "seconds", "upper", "volume"]
        )
        self.assertTrue(result["guaranteed"])
        self.assertLessEqual(result["lower"], result["upper"])
        code, stdout, stderr = slicemap("volume", BUNNY, "--dims", "32", "32", "32", "--stats")
        self.assertEqual(code, 0, stderr)
        lines = stdout.strip().splitlines()
        self.assertTrue(lines[0].startswith("volume "), stdout)  # the line stays with --stats
        self.assertIn("open_edges", json.loads(lines[-1]))

    def test_open_mesh_warned_once(self):
        lion = os.path.join(DATA, "meshes", "lion.off")
        code, stdout, stderr = slicemap(
            "volume",
            lion,
            "--dims",
            "32",
            "32",
            "32",
            "--grid",
            "adaptive",
            "--fill",
            "nonzero",
            "--allow-open",
        )
        self.assertEqual(code, 0, stderr)
        self.assertEqual(stderr.count("open edges"), 1, stderr)
        self.assertNotIn("\x1b[", stderr)  # no raw VTK log line with colours
        self.assertNotIn("Warning", stderr)
        result = last_json(stdout)
        self.assertFalse(result["guaranteed"])
        self.assertEqual(result["open_edges"], 205)  # named without --stats
        self.assertEqual(result["boundary_loops"], -1)  # nonzero: not counted
        self.assertIn("NOT guaranteed: open mesh, 205 open edges", stdout)

    def test_closed_stdout(self):
        """`slicemap volume ... | head -1`: no BrokenPipeError traceback."""
        import subprocess

        read, write = os.pipe()
        os.close(read)  # the reader is gone before anything is written
        try:
            run = subprocess.run(
                [sys.executable, "-m", "slicemap", "volume", BUNNY, "--dims", "16", "16", "16"],
                stdout=write,
                stderr=subprocess.PIPE,
                text=True,
                timeout=300,
            )
        finally:
            os.close(write)
        self.assertEqual(run.returncode, 1, run.stderr)
        self.assertNotIn("Traceback", run.stderr)
        self.assertNotIn("BrokenPipe", run.stderr)
        shell = subprocess.run(
            f"'{sys.executable}' -m slicemap volume '{BUNNY}' --dims 16 16 16 | head -1",
            shell=True,
            capture_output=True,
            text=True,
            timeout=300,
        )
        self.assertTrue(shell.stdout.startswith("volume "), shell.stdout)
        self.assertNotIn("Traceback", shell.stderr)

    def test_interrupt(self):
        """Ctrl-C mid-run: exit status 130, the voxelizer stopped (AbortExecute)
        before it finished, no output and no temporary left. The CLI's progress
        bar (on a terminal: a pty here) says when the voxelizer is under way and
        how far it got, so nothing depends on how fast the machine is."""
        import pty
        import re
        import select
        import signal
        import subprocess
        import time

        master, slave = pty.openpty()
        run = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "slicemap",
                "voxelize",
                BUNNY,
                "-o",
                self.path("interrupted.vti"),
                "--backend",
                "exact",
                "--mode",
                "conservative",
                "--dims",
                "1200",
                "1200",
                "1200",
            ],
            stdout=subprocess.DEVNULL,
            stderr=slave,
        )
        os.close(slave)
        seen, deadline = b"", time.monotonic() + 120
        try:
            while run.poll() is None and time.monotonic() < deadline:
                if select.select([master], [], [], 0.05)[0]:
                    seen += os.read(master, 4096)
                    done = [int(p) for p in re.findall(rb"(\d+)%", seen)]
                    if done and 10 < done[-1] < 80:  # in the voxelizer's own work
                        break
            self.assertIsNone(run.poll(), f"the job ended before it was interrupted: {seen!r}")
            run.send_signal(signal.SIGINT)
            run.wait(timeout=60)
            while select.select([master], [], [], 0.5)[0]:
                try:
                    seen += os.read(master, 4096)
                except OSError:  # the child's side is closed
                    break
        finally:
            os.close(master)
        text = seen.decode("utf-8", "replace")
        self.assertEqual(run.returncode, 130, text)
        self.assertIn("slicemap: interrupted", text)
        self.assertNotIn("Traceback", text)
        self.assertLess(
            max(int(p) for p in re.findall(r"(\d+)%", text)),
            100,
            f"the voxelizer was not stopped: {text!r}",
        )
        self.assertEqual(os.listdir(self.dir), [])


if __name__ == "__main__":
    unittest.main()
