"""The command line on the whole bad-input matrix: every supported format empty,
truncated and garbage; NaN coordinates; meshes of lines or vertices only; flat
meshes; bounds that miss the mesh or are inverted; unknown options; unwritable
outputs; a display that does not open.

Each failure must exit non-zero with a message naming the problem, print no
traceback, leave an existing output untouched and leave no temporary behind.
"""
import os
import struct
import subprocess
import sys
import tempfile
import unittest
from concurrent.futures import ThreadPoolExecutor

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

FORMATS = (".stl", ".obj", ".ply", ".vtp", ".off")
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
    done = subprocess.run([sys.executable, "-m", "slicemap", *args], capture_output=True,
                          text=True, env=env or os.environ.copy(), timeout=120)
    return done.returncode, done.stderr


def write_off(path, polydata):
    points = polydata.GetPoints()
    polys = polydata.GetPolys()
    with open(path, "w") as f:
        f.write(f"OFF\n{points.GetNumberOfPoints()} {polys.GetNumberOfCells()} 0\n")
        for i in range(points.GetNumberOfPoints()):
            f.write("%r %r %r\n" % points.GetPoint(i))
        ids = polys.GetConnectivityArray()
        offsets = polys.GetOffsetsArray()
        for c in range(polys.GetNumberOfCells()):
            a, b = int(offsets.GetValue(c)), int(offsets.GetValue(c + 1))
            f.write(" ".join(str(n) for n in [b - a] + [int(ids.GetValue(k)) for k in range(a, b)]))
            f.write("\n")


def write_mesh(path, polydata, binary=True):
    ext = os.path.splitext(path)[1]
    if ext == ".off":
        write_off(path, polydata)
        return
    writer = {".stl": vtkSTLWriter, ".obj": vtkOBJWriter, ".ply": vtkPLYWriter,
              ".vtp": vtkXMLPolyDataWriter}[ext]()
    writer.SetFileName(path)
    writer.SetInputData(polydata)
    if ext in (".stl", ".ply"):
        (writer.SetFileTypeToBinary if binary else writer.SetFileTypeToASCII)()
    if ext == ".vtp":
        (writer.SetDataModeToAppended if binary else writer.SetDataModeToAscii)()
    writer.Write()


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
                self.assertTrue(any(m.lower() in stderr.lower() for m in alternatives),
                                f"{alternatives} not in: {stderr}")
        with open(self.existing, "rb") as f:
            self.assertEqual(f.read(), KEEP, "a failed run changed an existing output")
        self.assertEqual([f for f in os.listdir(self.dir) if f.startswith(".slicemap-")], [],
                         "a failed run left a temporary file")

    def test_each_format_empty_truncated_garbage(self):
        cases = []
        for ext in FORMATS:
            for binary in ((True, False) if ext in (".stl", ".ply", ".vtp") else (False,)):
                kind = "binary" if binary else "ascii"
                good = self.path(f"good-{kind}{ext}")
                write_mesh(good, self.sphere, binary)
                with open(good, "rb") as f:
                    data = f.read()
                # good files work: the truncations below are what breaks them
                code, stderr = run_cli(["voxelize", good, "-o", self.path(f"good-{kind}.vti"),
                                        "--dims", "12", "12", "12"])
                self.assertEqual(code, 0, f"{good}: {stderr}")
                for percent in (3, 40, 85):
                    cut = self.path(f"cut{percent}-{kind}{ext}")
                    with open(cut, "wb") as f:
                        f.write(data[:len(data) * percent // 100])
                    # a cut at a line boundary of an OBJ face block is a smaller,
                    # valid OBJ (the format declares no counts): those may pass
                    if ext != ".obj" or percent < 50:
                        cases.append(([cut], "cannot read" if ext != ".obj" else ("cannot read", "no polygons")))
            empty = self.path(f"empty{ext}")
            open(empty, "wb").close()
            cases.append(([empty], "the file is empty"))
            text = self.path(f"garbage-text{ext}")
            with open(text, "w") as f:
                f.write("this is not a mesh\n" * 4)
            noise = self.path(f"garbage-binary{ext}")
            with open(noise, "wb") as f:
                f.write(bytes((i * 7919) % 256 for i in range(3000)))
            for garbage in (text, noise):
                cases.append(([garbage], ("cannot read", "no polygons")))
        self.expect_failures(cases)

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
        cases = [([os.path.join(BAD_FILES, name)], message)
                 for name, message in REGRESSIONS.items()]
        # the exact backend refuses point ids past the points too
        cases.append(([os.path.join(BAD_FILES, "face-index-past-vertices.obj"), "--backend",
                       "exact"], REGRESSIONS["face-index-past-vertices.obj"]))
        self.expect_failures(cases)

    def test_face_indices_past_the_vertices(self):
        """VTK's PLY reader takes any face index (and crashes on some): refused,
        binary (every face a triangle, or of varying sizes) and ASCII."""
        header = ("ply\nformat {}\nelement vertex 4\nproperty float x\nproperty float y\n"
                  "property float z\nelement face {}\nproperty list uchar {} vertex_indices\n"
                  "end_header\n")
        points = struct.pack("<12f", 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1)
        triangles = struct.pack("<B3iB3iB3iB3i", 3, 0, 1, 2, 3, 0, 1, 3, 3, 0, 2, 3, 3, 1, 2, 4)
        mixed = struct.pack("<B3iB4iB3i", 3, 0, 1, 2, 4, 0, 1, 3, 2, 3, 1, 2, -1)
        files = {
            "uniform.ply": header.format("binary_little_endian 1.0", 4, "int").encode()
            + points + triangles,
            "mixed.ply": header.format("binary_little_endian 1.0", 3, "int").encode()
            + points + mixed,
            "ascii.ply": (header.format("ascii 1.0", 2, "int") + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                          "3 0 1 2\n3 0 1 7\n").encode(),
            "float.ply": header.format("binary_little_endian 1.0", 1, "float").encode()
            + points + struct.pack("<B3f", 3, 0, 1, float("nan")),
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
                ("no-z.ply", ascii.replace("property float z\n", ""), "no scalar property 'z'")):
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
                    index = next(i for i, line in enumerate(lines) if line.strip().startswith(marker))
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
            code, stderr = run_cli(["voxelize", flat, "-o", out, "--picture", png,
                                    "--backend", backend, "--dims", "20", "10", "1", "--quiet"])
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
            ([mesh, "extra.off"], "unrecognized arguments"),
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
        code, stderr = run_cli(["voxelize", mesh, "-o", out, "--picture", png, "--dims", "16",
                                "16", "16"], env)
        self.assertEqual(code, 0, stderr)
        self.assertTrue(os.path.getsize(png) > 0)
        # neither a display nor EGL: the gpu backend (auto takes exact) and the picture
        # fail with a clear error, the existing output untouched
        env.pop("DISPLAY")
        env["__EGL_VENDOR_LIBRARY_FILENAMES"] = "/nonexistent/egl_vendor.json"
        self.expect_failures([([mesh, "--backend", "gpu"], "no OpenGL context")], env)
        self.expect_failures([([mesh, "--backend", "exact", "--picture", self.path("p.png")],
                               "no OpenGL context")], env)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
