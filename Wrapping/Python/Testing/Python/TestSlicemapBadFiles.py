# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The command line on the whole bad-input matrix: every supported format empty,
truncated and garbage; NaN coordinates; meshes of lines or vertices only; flat
meshes; bounds that miss the mesh or are inverted; unknown options; unwritable
outputs; a display that does not open.

Each failure must exit non-zero with a message naming the problem, print no
traceback, leave an existing output untouched and leave no temporary behind.
"""

import json
import os
import re
import struct
import subprocess
import sys
import tempfile
import unittest
from concurrent.futures import ThreadPoolExecutor

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource

from slicemap_test_helpers import BINARY_AND_ASCII, write_mesh

FORMATS = (".stl", ".obj", ".ply", ".vtp", ".off", ".vtk", ".vtu", ".vtm", ".glb", ".gltf")
KEEP = b"an existing output: a failed run must not touch it"
# Headers declaring more than the file holds (also seeds of scripts/fuzz.sh).
ABSURD_COUNTS = {
    "vertices.off": "OFF\n1000000000000 1 0\n0 0 0\n",
    "faces.off": "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
    "vertices.ply": "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\n"
    "property float y\nproperty float z\nend_header\n0 0 0\n",
    "faces.ply": "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
    "property float y\nproperty float z\n"
    "element face 4000000000\nproperty list uchar int vertex_indices\n"
    "end_header\n\x03\x00\x00\x00\x00",
}

# Files that once crashed a reader or the voxelizer (found by scripts/fuzz.sh,
# or made for the kind of fault it found), each with what its refusal must say.
BAD_FILES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data", "BadFiles")
REGRESSIONS = {
    "face-index-past-vertices.ply": "refers to vertex 25856 but the file declares 242",
    "point-id-past-points.vtp": "refer to point 900 but it has 4 points",
    "nul-in-ascii-vertex.ply": "'vertex' item 238",
    "face-index-past-vertices.obj": "refer to point 998 but it has 3 points",
    "face-without-index-list.ply": "has no 'vertex_indices' list",
    "non-ascii-digit-count.ply": "bad element 'element vertex 100000",
    "vertex-without-coordinates.ply": "'vertex' has no scalar property 'x'",
}


def run_cli(args, env=None):
    """`python3 -m slicemap ARGS` -> (exit code, stderr)."""
    done = subprocess.run(
        [sys.executable, "-m", "slicemap", *args],
        capture_output=True,
        encoding="utf-8",
        errors="backslashreplace",
        env=env or os.environ.copy(),
        timeout=120,
    )
    return done.returncode, done.stderr


class TestBadFiles(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        sphere = vtkSphereSource()
        sphere.SetThetaResolution(24)
        sphere.SetPhiResolution(12)
        sphere.Update()
        self.sphere = sphere.GetOutput()
        self.existing = self.path("existing.vti")

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def expect_failures(self, cases, env=None):
        """cases: (args, message or tuple of alternatives); args get '-o existing.vti'
        unless they name -o."""
        with open(self.existing, "wb") as f:
            f.write(KEEP)
        runs = []
        for args, message in cases:
            if "-o" not in args:
                args = list(args) + ["-o", self.existing]
            runs.append((["voxelize"] + list(args), message))
        with ThreadPoolExecutor(max_workers=2) as pool:
            results = list(pool.map(lambda run: run_cli(run[0], env), runs))
        for (args, message), (code, stderr) in zip(runs, results):
            with self.subTest(args=args[1:]):
                self.assertNotEqual(code, 0, f"should fail: {stderr}")
                self.assertNotIn("Traceback", stderr)
                alternatives = (message,) if isinstance(message, str) else message
                self.assertTrue(
                    any(m.lower() in stderr.lower() for m in alternatives),
                    f"{alternatives} not in: {stderr}",
                )
        with open(self.existing, "rb") as f:
            self.assertEqual(f.read(), KEEP, "a failed run changed an existing output")
        self.assertEqual(
            [f for f in os.listdir(self.dir) if f.startswith(".slicemap-")],
            [],
            "a failed run left a temporary file",
        )

    def broken_files(self, ext):
        """Good files of `ext` (binary and ASCII where it has both) and the
        (path, expected messages) of their truncations, an empty file and
        garbage. Names carry the extension, so that a batch's outputs differ."""
        goods, cases = [], []
        for binary in (True, False) if ext in BINARY_AND_ASCII else (False,):
            kind = ("binary" if binary else "ascii") + ext.replace(".", "-")
            good = self.path(f"good-{kind}{ext}")
            write_mesh(good, self.sphere, binary)
            goods.append(good)
            with open(good, "rb") as f:
                data = f.read()
            for percent in (3, 40, 85):
                cut = self.path(f"cut{percent}-{kind}{ext}")
                with open(cut, "wb") as f:
                    f.write(data[: len(data) * percent // 100])
                # a cut at a line boundary of an OBJ face block is a smaller,
                # valid OBJ (the format declares no counts): those may pass
                if ext != ".obj" or percent < 50:
                    cases.append(
                        (cut, "cannot read" if ext != ".obj" else ("cannot read", "no polygons"))
                    )
        empty = self.path(f"empty{ext.replace('.', '-')}{ext}")
        open(empty, "wb").close()
        cases.append((empty, "the file is empty"))
        text = self.path(f"garbage-text{ext.replace('.', '-')}{ext}")
        with open(text, "w") as f:
            f.write("this is not a mesh\n" * 4)
        noise = self.path(f"garbage-binary{ext.replace('.', '-')}{ext}")
        with open(noise, "wb") as f:
            f.write(bytes((i * 7919) % 256 for i in range(3000)))
        for garbage in (text, noise):
            cases.append((garbage, ("cannot read", "no polygons")))
        return goods, cases

    def expect_batch(self, goods, cases):
        """One batch run (`voxelize FILE... --output-dir`) over `goods`, which
        must each give a volume and a JSON line, and `cases`, each of which must
        be reported on stderr with its file named and skipped; exit status 1.
        A reader crashing or hanging on any file fails the whole run."""
        out = self.path("batch-out")
        os.makedirs(out, exist_ok=True)
        done = subprocess.run(
            [
                sys.executable,
                "-m",
                "slicemap",
                "voxelize",
                *goods,
                *[path for path, _ in cases],
                "--output-dir",
                out,
                "--dims",
                "12",
                "12",
                "12",
                "--backend",
                "exact",
                "--quiet",
            ],
            capture_output=True,
            encoding="utf-8",
            errors="backslashreplace",
            timeout=300,
        )
        self.assertEqual(done.returncode, 1 if cases else 0, done.stderr)
        self.assertNotIn("Traceback", done.stderr)
        lines = [line for line in done.stderr.splitlines() if line.startswith("slicemap: error: ")]
        for path, message in cases:
            with self.subTest(path=os.path.basename(path)):
                line = next(
                    (line for line in lines if line.startswith(f"slicemap: error: {path}:")), ""
                )
                alternatives = (message,) if isinstance(message, str) else message
                self.assertTrue(
                    any(m.lower() in line.lower() for m in alternatives),
                    f"{alternatives} not in the line of {path}:\n{done.stderr}",
                )
        self.assertEqual(len(done.stdout.splitlines()), len(goods), done.stdout)
        written = sorted(os.listdir(out))
        self.assertEqual(
            written,
            sorted(os.path.splitext(os.path.basename(good))[0] + ".vti" for good in goods),
            "outputs (and no temporaries)",
        )

    def test_each_format_empty_truncated_garbage(self):
        cases = []
        for ext in FORMATS[:5]:  # the surface formats, each file in a process of its own
            goods, broken = self.broken_files(ext)
            for good in goods:  # good files work: the truncations below are what breaks them
                code, stderr = run_cli(
                    ["voxelize", good, "-o", good + ".vti", "--dims", "12", "12", "12"]
                )
                self.assertEqual(code, 0, f"{good}: {stderr}")
            cases += [([path], message) for path, message in broken]
        self.expect_failures(cases)

    def test_dataset_formats_empty_truncated_garbage(self):
        """The dataset formats (.vtk, .vtu, .vtm, .glb, .gltf) in one batch."""
        goods, cases = [], []
        for ext in FORMATS[5:]:
            more_goods, more_cases = self.broken_files(ext)
            goods += more_goods
            cases += more_cases
        self.expect_batch(goods, cases)

    def write_absurd_counts(self, vtm):
        """Pieces declaring absurd counts (VTK 9.1's XML readers abort on
        them: std::bad_alloc; its legacy reader fails), next to sphere.*."""
        for name, source, count in (
            ("vtp-points-absurd.vtp", "sphere.vtp", "NumberOfPoints"),
            ("points-absurd.vtu", "sphere.vtu", "NumberOfPoints"),
            ("cells-absurd.vtu", "sphere.vtu", "NumberOfCells"),
        ):
            with open(self.path(source)) as f:
                text = f.read()
            with open(self.path(name), "w") as f:
                f.write(re.sub(count + r'="\d+"', count + '="100000000000"', text))
        with open(self.path("absurd-piece.vtm"), "w") as f:
            f.write(vtm.replace("sphere/sphere_1.vtu", "points-absurd.vtu"))
        with open(self.path("polygons-absurd.vtk"), "w") as f:
            f.write(
                "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
                "0 0 0 1 0 0 0 1 0\nPOLYGONS 4000000000 12000000000\n3 0 1 2\n"
            )

    def write_broken_references(self):
        """The files of test_dataset_formats_broken_references, in self.dir."""
        from vtkmodules.vtkCommonDataModel import vtkImageData
        from vtkmodules.vtkIOLegacy import vtkDataSetWriter

        for ext in (".vtm", ".gltf", ".vtu", ".vtk", ".vtp"):
            write_mesh(self.path(f"sphere{ext}"), self.sphere)
        with open(self.path("sphere.vtm")) as f:
            vtm = f.read()
        with open(self.path("sphere.gltf")) as f:
            gltf = json.load(f)
        with open(self.path("sphere.bin"), "rb") as f:
            buffer = f.read()
        piece = os.path.join(self.dir, "sphere", "sphere_1.vtu")
        with open(piece, "rb") as f:
            data = f.read()
        with open(self.path("cut-piece.vtu"), "wb") as f:
            f.write(data[: len(data) // 2])
        with open(self.path("short.bin"), "wb") as f:
            f.write(buffer[: len(buffer) // 2])
        texture = {
            "images": [{"uri": "missing.png"}],
            "textures": [{"source": 0}],
            "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        }
        variants = {
            "missing-piece.vtm": vtm.replace("sphere/sphere_1.vtu", "nowhere/piece.vtu"),
            "cut-piece.vtm": vtm.replace("sphere/sphere_1.vtu", "cut-piece.vtu"),
            "missing-buffer.gltf": dict(gltf, buffers=[dict(gltf["buffers"][0], uri="none.bin")]),
            "short-buffer.gltf": dict(gltf, buffers=[dict(gltf["buffers"][0], uri="short.bin")]),
            "short-data-uri.gltf": dict(
                gltf, buffers=[dict(gltf["buffers"][0], uri="data:;base64,AAAA")]
            ),
            "view-past-buffer.gltf": dict(
                gltf,
                bufferViews=[dict(gltf["bufferViews"][0], byteOffset=len(buffer))]
                + gltf["bufferViews"][1:],
            ),
            "missing-image.gltf": dict(
                gltf,
                **texture,
                meshes=[{"primitives": [dict(gltf["meshes"][0]["primitives"][0], material=0)]}],
            ),
            "lines.gltf": dict(
                gltf, meshes=[{"primitives": [dict(gltf["meshes"][0]["primitives"][0], mode=1)]}]
            ),
        }
        for name, content in variants.items():
            with open(self.path(name), "w") as f:
                f.write(content if isinstance(content, str) else json.dumps(content))
        for name, source in (
            ("grid-as.vtk", "sphere.vtu"),
            ("legacy-as.vtu", "sphere.vtk"),
            ("polydata-as.vtu", "sphere.vtp"),
            ("unstructured-as.vtm", "sphere.vtu"),
            ("json-as.glb", "sphere.gltf"),
        ):
            with open(self.path(source), "rb") as f, open(self.path(name), "wb") as g:
                g.write(f.read())
        self.write_absurd_counts(vtm)
        points = vtkPolyData()
        points.SetPoints(self.sphere.GetPoints())
        write_mesh(self.path("points-only.vtk"), points)
        write_mesh(self.path("no-cells.vtu"), points)
        image = vtkImageData()
        image.SetDimensions(4, 3, 5)
        writer = vtkDataSetWriter()
        writer.SetFileName(self.path("image.vtk"))
        writer.SetInputData(image)
        writer.Write()

    def test_dataset_formats_broken_references(self):
        """Pieces and buffers that are missing or short, files of another
        type, absurd counts, and datasets without polygons, in one batch; a
        legacy image is voxelized by its outer surface."""
        self.write_broken_references()
        self.expect_batch(
            [self.path("image.vtk")],
            [
                (self.path(name), message)
                for name, message in (
                    ("missing-piece.vtm", "error opening file"),
                    ("cut-piece.vtm", "cannot read"),
                    ("missing-buffer.gltf", "none.bin is missing"),
                    ("short-buffer.gltf", "truncated"),
                    ("short-data-uri.gltf", "truncated"),
                    ("view-past-buffer.gltf", "past its buffer"),
                    ("missing-image.gltf", "cannot read"),
                    ("lines.gltf", "no polygons"),
                    ("grid-as.vtk", "unrecognized file type"),
                    ("legacy-as.vtu", "cannot read"),
                    ("polydata-as.vtu", "cannot read"),
                    ("unstructured-as.vtm", "cannot read"),
                    ("json-as.glb", "not a binary glTF"),
                    ("points-only.vtk", "no polygons"),
                    ("no-cells.vtu", "no polygons"),
                    ("vtp-points-absurd.vtp", "can possibly hold"),
                    ("points-absurd.vtu", "can possibly hold"),
                    ("cells-absurd.vtu", "can possibly hold"),
                    ("absurd-piece.vtm", "its piece points-absurd.vtu"),
                    ("polygons-absurd.vtk", "cannot read"),
                )
            ],
        )

    def test_absurd_counts(self):
        """Headers declaring more than the file can hold fail fast, without allocating."""
        cases = []
        for name, text in ABSURD_COUNTS.items():
            with open(self.path(name), "w", encoding="latin-1") as f:
                f.write(text)
            cases.append(([self.path(name)], ("truncated", "can possibly hold")))
        stl = self.path("count.stl")
        with open(stl, "wb") as f:
            f.write(b"\0" * 80 + (3000000000).to_bytes(4, "little") + b"\0" * 50)
        cases.append(([stl], "declares 3000000000 triangles"))
        self.expect_failures(cases)

    def test_fuzz_regressions(self):
        self.assertEqual(sorted(os.listdir(BAD_FILES)), sorted(REGRESSIONS))
        cases = [
            ([os.path.join(BAD_FILES, name)], message) for name, message in REGRESSIONS.items()
        ]
        # the exact backend refuses point ids past the points too
        cases.append(
            (
                [os.path.join(BAD_FILES, "face-index-past-vertices.obj"), "--backend", "exact"],
                REGRESSIONS["face-index-past-vertices.obj"],
            )
        )
        self.expect_failures(cases)

    def test_face_indices_past_the_vertices(self):
        """VTK's PLY reader takes any face index (and crashes on some): refused,
        binary (every face a triangle, or of varying sizes) and ASCII."""
        header = (
            "ply\nformat {}\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face {}\nproperty list uchar {} vertex_indices\n"
            "end_header\n"
        )
        points = struct.pack("<12f", 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1)
        triangles = struct.pack("<B3iB3iB3iB3i", 3, 0, 1, 2, 3, 0, 1, 3, 3, 0, 2, 3, 3, 1, 2, 4)
        mixed = struct.pack("<B3iB4iB3i", 3, 0, 1, 2, 4, 0, 1, 3, 2, 3, 1, 2, -1)
        files = {
            "uniform.ply": header.format("binary_little_endian 1.0", 4, "int").encode()
            + points
            + triangles,
            "mixed.ply": header.format("binary_little_endian 1.0", 3, "int").encode()
            + points
            + mixed,
            "ascii.ply": (
                header.format("ascii 1.0", 2, "int") + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                "3 0 1 2\n3 0 1 7\n"
            ).encode(),
            "float.ply": header.format("binary_little_endian 1.0", 1, "float").encode()
            + points
            + struct.pack("<B3f", 3, 0, 1, float("nan")),
        }
        cases = []
        for name, data in files.items():
            with open(self.path(name), "wb") as f:
                f.write(data)
            cases.append(([self.path(name)], "refers to vertex"))
        # what VTK's ASCII reader reads otherwise than Python would: a blank line
        # is an item, only spaces and tabs part words (a vertical tab crashed it)
        ascii = header.format("ascii 1.0", 1, "int") + "0 0 0\n{}\n0 1 0\n0 0 1\n3 0 1 2\n"
        for name, line in (("blank.ply", ""), ("vtab.ply", "1\v0 0")):
            with open(self.path(name), "w") as f:
                f.write(ascii.format(line))
            cases.append(([self.path(name)], "'vertex' item 1"))
        # indices VTK's reader cannot find (it crashed on both)
        scalar = ascii.replace("property list uchar int", "property int").format("1 0 0")
        for name, text, message in (
            ("scalar.ply", scalar, "'vertex_indices' must be a list"),
            ("twice.ply", ascii.replace("element face", "element vertex"), "twice"),
            ("no-z.ply", ascii.replace("property float z\n", ""), "no scalar property 'z'"),
        ):
            with open(self.path(name), "w") as f:
                f.write(text.format("1 0 0") if "{}" in text else text)
            cases.append(([self.path(name)], message))
        self.expect_failures(cases)

    def test_non_finite_coordinates(self):
        cases = []
        for ext in (".off", ".obj", ".stl", ".ply"):
            for bad in ("nan", "inf"):
                path = self.path(f"{bad}{ext}")
                write_mesh(path, self.sphere, binary=False)
                with open(path) as f:
                    lines = f.read().splitlines()
                # replace the first coordinate of the first vertex line
                marker = {".off": None, ".obj": "v ", ".stl": "vertex", ".ply": None}[ext]
                if marker is None:
                    start = 2 if ext == ".off" else lines.index("end_header") + 1
                    words = lines[start].split()
                    words[0] = bad
                    lines[start] = " ".join(words)
                else:
                    index = next(
                        i for i, line in enumerate(lines) if line.strip().startswith(marker)
                    )
                    words = lines[index].split()
                    words[-3] = bad
                    lines[index] = " ".join(words)
                with open(path, "w") as f:
                    f.write("\n".join(lines) + "\n")
                cases.append(([path], "NaN or infinite"))
        self.expect_failures(cases)

    def test_lines_or_vertices_only(self):
        points = vtkPoints()
        for p in ((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 1)):
            points.InsertNextPoint(*p)
        cases = []
        for kind in ("lines", "verts"):
            cells = vtkCellArray()
            if kind == "lines":
                cells.InsertNextCell(4, [0, 1, 2, 3])
            else:
                for i in range(4):
                    cells.InsertNextCell(1, [i])
            mesh = vtkPolyData()
            mesh.SetPoints(points)
            (mesh.SetLines if kind == "lines" else mesh.SetVerts)(cells)
            for ext in (".vtp", ".obj"):
                path = self.path(f"{kind}{ext}")
                write_mesh(path, mesh)
                cases.append(([path], "no polygons"))
        off = self.path("points.off")
        with open(off, "w") as f:
            f.write("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
        cases.append(([off], "no polygons"))
        self.expect_failures(cases)

    def test_flat_mesh_default_bounds(self):
        flat = self.path("flat.off")
        with open(flat, "w") as f:
            f.write("OFF\n4 2 0\n0 0 0\n2 0 0\n0 1 0\n2 1 0\n3 0 1 2\n3 1 3 2\n")
        for backend in ("gpu", "exact"):
            out, png = self.path(f"flat-{backend}.vti"), self.path(f"flat-{backend}.png")
            code, stderr = run_cli(
                [
                    "voxelize",
                    flat,
                    "-o",
                    out,
                    "--picture",
                    png,
                    "--backend",
                    backend,
                    "--dims",
                    "20",
                    "10",
                    "1",
                    "--quiet",
                ]
            )
            self.assertEqual(code, 0, stderr)
            self.assertNotIn("ERR", stderr)
            self.assertTrue(os.path.getsize(out) > 0 and os.path.getsize(png) > 0)
        # a single point has no extent at all: refused, naming the fix
        point = self.path("point.off")
        with open(point, "w") as f:
            f.write("OFF\n3 1 0\n1 1 1\n1 1 1\n1 1 1\n3 0 1 2\n")
        self.expect_failures([([point], "zero size")])

    def test_bounds_options_and_outputs(self):
        mesh = self.path("sphere.off")
        write_mesh(mesh, self.sphere)
        readonly = self.path("readonly.vti")
        with open(readonly, "wb") as f:
            f.write(KEEP)
        os.mkdir(self.path("folder.vti"))
        os.mkfifo(self.path("fifo.stl"))  # reading it would hang
        cases = [
            ([mesh, "--bounds", "5", "6", "-1", "1", "-1", "1"], "miss the mesh on x"),
            ([mesh, "--bounds", "-1", "1", "-1", "1", "0.6", "2"], "miss the mesh on z"),
            ([mesh, "--bounds", "-1", "1", "1", "-1", "-1", "1"], "ymin 1.0 must be less than"),
            ([mesh, "--bounds", "-1", "1", "-1", "1", "0", "0"], "zmin 0.0 must be less than"),
            ([mesh, "--bounds", "-1", "1", "-1", "1", "-1"], "expected 6 arguments"),
            ([mesh, "--dims", "8", "8"], "expected 3 arguments"),
            ([mesh, "--dims", "-8", "8", "8"], "must be positive"),
            ([mesh, "--dims", "8", "8.5", "8"], "not an integer"),
            ([mesh, "--dims", "100000", "100000", "100000"], "memory"),
            ([mesh, "--fluffy"], "unrecognized arguments: --fluffy"),
            ([mesh, "--axis", "w"], "invalid choice"),
            ([mesh, "--backend", "cpu"], "invalid choice"),
            ([mesh, "extra.off"], "2 inputs need --output-dir"),
            ([mesh, "-o", "/proc/slicemap-test.vti"], "cannot write in /proc"),
            ([mesh, "-o", self.path("folder.vti")], "is a folder"),
            ([mesh, "-o", self.path("none/out.vti")], "does not exist"),
            ([mesh, "--picture", self.path("none/out.png")], "does not exist"),
            ([mesh, "--picture", "/proc/slicemap-test.png"], "cannot write in /proc"),
            ([mesh, "--picture", self.path("picture.jpg")], "must end in .png"),
            ([mesh, "-o", self.path("out.vtk")], "must end in one of .vti"),
            ([self.path("folder.vti") + "/../folder.off"], "no such file"),
            ([self.dir + "/fifo.stl"], "not a regular file"),
        ]
        self.expect_failures(cases)
        code, stderr = run_cli(["voxelize"])
        self.assertEqual(code, 2)
        self.assertIn("-o/--output", stderr)
        code, stderr = run_cli(["frobnicate"])
        self.assertNotEqual(code, 0)
        self.assertIn("invalid choice", stderr)

    def test_no_context_and_bogus_display(self):
        mesh = self.path("sphere.off")
        write_mesh(mesh, self.sphere)
        # $DISPLAY names no server: the headless EGL context is used, for the picture too
        env = os.environ.copy()
        env["DISPLAY"] = ":7391"
        out, png = self.path("bogus.vti"), self.path("bogus.png")
        code, stderr = run_cli(
            ["voxelize", mesh, "-o", out, "--picture", png, "--dims", "16", "16", "16"], env
        )
        self.assertEqual(code, 0, stderr)
        self.assertTrue(os.path.getsize(png) > 0)
        # neither a display nor EGL: the gpu backend (auto takes exact) and the picture
        # fail with a clear error, the existing output untouched
        env.pop("DISPLAY")
        env["__EGL_VENDOR_LIBRARY_FILENAMES"] = "/nonexistent/egl_vendor.json"
        self.expect_failures([([mesh, "--backend", "gpu"], "no OpenGL context")], env)
        self.expect_failures(
            [([mesh, "--backend", "exact", "--picture", self.path("p.png")], "no OpenGL context")],
            env,
        )


if __name__ == "__main__":
    unittest.main()
