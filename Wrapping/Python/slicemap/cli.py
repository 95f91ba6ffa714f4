"""Command line: ``python3 -m slicemap voxelize INPUT -o OUTPUT.vti [options]``.

With no INPUT the built-in default scene is voxelized (solid, unless --mode
says otherwise). ``--stats`` prints one JSON object on the last line of stdout.
"""
import argparse
import json
import os
import sys
import tempfile
import time

AXES = {"x": 0, "y": 1, "z": 2}
MAX_DIM = 1 << 20
DEFAULT_LONGEST = 256


class UsageError(ValueError):
    """A command-line value is unusable."""


def _positive_dim(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"dimension '{text}' is not an integer")
    if value <= 0:
        raise argparse.ArgumentTypeError(f"dimension {value} must be positive")
    if value > MAX_DIM:
        raise argparse.ArgumentTypeError(f"dimension {value} exceeds {MAX_DIM}")
    return value


def _finite(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"bound '{text}' is not a number")
    if value != value or value in (float("inf"), float("-inf")):
        raise argparse.ArgumentTypeError(f"bound '{text}' is not finite")
    return value


def build_parser():
    parser = argparse.ArgumentParser(
        prog="slicemap", description="GPU scene voxelization with slicemaps (VTK filters)."
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    vox = sub.add_parser("voxelize", help="voxelize a mesh into a .vti volume")
    vox.add_argument("input", nargs="?", metavar="INPUT",
                     help=".stl, .obj, .ply, .vtp or .off; omitted: the built-in default scene")
    vox.add_argument("-o", "--output", required=True, metavar="OUTPUT.vti",
                     help="volume to write (VTK XML image data)")
    vox.add_argument("--dims", nargs=3, type=_positive_dim, metavar=("NX", "NY", "NZ"),
                     default=None,
                     help="voxels along x, y, z (default: cubic voxels, 256 along the longest "
                          "side of the bounds)")
    vox.add_argument("--bounds", nargs=6, type=_finite, default=None,
                     metavar=("XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"),
                     help="grid bounds (default: the input's, grown by one voxel a side)")
    vox.add_argument("--mode", choices=["surface", "solid"], default=None,
                     help="surface (OR) or solid (XOR parity); default solid for the built-in "
                          "scene, surface otherwise")
    vox.add_argument("--axis", choices=sorted(AXES), default="z", help="slicing axis")
    vox.add_argument("--backend", choices=["gpu", "exact"], default="gpu",
                     help="gpu slicemap or the exact CGAL reference")
    vox.add_argument("--picture", metavar="PNG", default=None,
                     help="also render the volume to this PNG")
    vox.add_argument("--stats", action="store_true",
                     help="print a JSON object of counts and per-stage seconds last")
    vox.add_argument("--quiet", action="store_true", help="no progress bar")
    return parser


class Progress:
    """A progress bar on stderr driven by VTK ProgressEvents."""

    def __init__(self, label, enabled):
        self.label = label
        self.enabled = enabled and sys.stderr.isatty()
        self.last = -1

    def attach(self, algorithm):
        algorithm.AddObserver("ProgressEvent", self._update)

    def _update(self, caller, event):
        percent = int(100 * caller.GetProgress())
        if self.enabled and percent != self.last:
            self.last = percent
            bar = "#" * (percent // 4)
            sys.stderr.write(f"\r{self.label} [{bar:<25}] {percent:3d}%")
            if percent >= 100:
                sys.stderr.write("\n")
            sys.stderr.flush()


def default_dims(bounds, longest=DEFAULT_LONGEST):
    """Dims giving cubic voxels with `longest` of them along the longest side."""
    extents = [max(bounds[2 * a + 1] - bounds[2 * a], 0.0) for a in range(3)]
    top = max(extents)
    if not (top > 0.0 and top < float("inf")):  # the filter names what is wrong
        return [longest] * 3
    return [max(1, int(round(longest * e / top))) for e in extents]


def _check_overlap(bounds, mesh_bounds):
    """User bounds that miss the mesh give an empty volume: refuse them."""
    if bounds is None:
        return
    for axis, name in enumerate("xyz"):
        lo, hi = mesh_bounds[2 * axis], mesh_bounds[2 * axis + 1]
        if lo > bounds[2 * axis + 1] or hi < bounds[2 * axis]:
            raise UsageError(
                f"--bounds miss the mesh on {name}: the mesh spans [{lo:g}, {hi:g}], the bounds "
                f"[{bounds[2 * axis]:g}, {bounds[2 * axis + 1]:g}]; the volume would be empty")


def _check_bounds(bounds):
    if bounds is None:
        return
    for axis, name in enumerate("xyz"):
        if not bounds[2 * axis] < bounds[2 * axis + 1]:
            raise UsageError(
                f"--bounds: {name}min {bounds[2 * axis]} must be less than {name}max "
                f"{bounds[2 * axis + 1]}"
            )


class _Reserved:
    """An output file written through a temporary next to it and renamed at the
    end: a failed run never leaves a partial file nor clobbers an existing one.
    The temporary is made up front, so an unwritable place fails before any work."""

    def __init__(self, path, option):
        self.path = path
        directory = os.path.dirname(os.path.abspath(path))
        if os.path.isdir(path):
            raise UsageError(f"{option} {path}: is a folder")
        if not os.path.isdir(directory):
            raise UsageError(f"{option} {path}: the folder {directory} does not exist")
        suffix = os.path.splitext(path)[1]
        try:
            fd, self.temporary = tempfile.mkstemp(prefix=".slicemap-", suffix=suffix,
                                                  dir=directory)
            os.close(fd)
        except OSError as error:
            raise UsageError(f"{option} {path}: cannot write in {directory}: {error.strerror}")

    def commit(self):
        if os.path.getsize(self.temporary) == 0:
            raise UsageError(f"{self.path}: writing failed (nothing was written)")
        umask = os.umask(0)
        os.umask(umask)
        try:
            os.chmod(self.temporary, 0o666 & ~umask)  # mkstemp made it 0600
            os.replace(self.temporary, self.path)
        except OSError as error:
            raise UsageError(f"{self.path}: cannot replace it: {error.strerror}")

    def discard(self):
        if os.path.exists(self.temporary):
            os.unlink(self.temporary)


def _write_vti(image, path):
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    from .scenes import ErrorCollector

    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.SetDataModeToAppended()
    writer.SetCompressorTypeToZLib()
    errors = ErrorCollector(writer)
    if writer.Write() != 1 or errors.messages or writer.GetErrorCode():
        raise UsageError("writing the volume failed: "
                         + (errors.messages[0] if errors.messages else "write error"))


def voxelize(args):
    if not args.output.lower().endswith(".vti"):
        raise UsageError(f"{args.output}: the output must end in .vti")
    if args.picture and not args.picture.lower().endswith(".png"):
        raise UsageError(f"--picture {args.picture}: the picture must end in .png")
    _check_bounds(args.bounds)
    reserved = []
    try:
        reserved.append(_Reserved(args.output, "-o"))
        if args.picture:
            reserved.append(_Reserved(args.picture, "--picture"))
        return _voxelize(args, *reserved)
    finally:
        for output in reserved:
            output.discard()


def _voxelize(args, output, picture=None):
    import slicemap
    from .scenes import ErrorCollector, MeshError, default_scene, read_mesh

    t0 = time.perf_counter()
    if args.input is None:
        mesh = default_scene()
        mode = args.mode or "solid"
    else:
        try:
            mesh = read_mesh(args.input)
        except MeshError as error:
            raise UsageError(str(error))
        mode = args.mode or "surface"
    read_seconds = time.perf_counter() - t0
    _check_overlap(args.bounds, mesh.GetBounds())

    if args.backend == "gpu":
        filt = slicemap.vtkSlicemapVoxelizer()
    else:
        filt = slicemap.vtkSlicemapExactVoxelizer()
    filt.SetInputData(mesh)
    filt.SetDimensions(*(args.dims or default_dims(args.bounds or mesh.GetBounds())))
    if args.bounds:
        filt.SetModelBounds(*args.bounds)
    filt.SetMode(filt.SOLID if mode == "solid" else filt.SURFACE)
    filt.SetSlicingAxis(AXES[args.axis])
    Progress("voxelize", not args.quiet).attach(filt)
    errors = ErrorCollector(filt)
    filt.Update()
    if errors.messages or filt.GetOutput().GetPointData().GetScalars() is None:
        raise UsageError("voxelization failed: " + (errors.messages[0] if errors.messages else "no output"))
    image = filt.GetOutput()

    t1 = time.perf_counter()
    _write_vti(image, output.temporary)
    write_seconds = time.perf_counter() - t1
    if picture:
        from .picture import PictureError, render_volume

        try:
            render_volume(image, picture.temporary)
        except PictureError as error:
            raise UsageError(f"--picture {args.picture}: {error}")
        picture.commit()
    output.commit()

    if args.stats:
        seconds = {filt.GetStageName(i): filt.GetStageSeconds(i)
                   for i in range(filt.GetNumberOfStages())}
        seconds.setdefault("context", 0.0)
        seconds["read"] = read_seconds
        seconds["write"] = write_seconds
        bounds = [0.0] * 6
        filt.GetGridBounds(bounds)
        stats = {
            "input": args.input or "default-scene",
            "output": args.output,
            "backend": args.backend,
            "mode": mode,
            "axis": args.axis,
            "triangles": filt.GetNumberOfTriangles(),
            "dims": list(image.GetDimensions()),
            "bounds": bounds,
            "spacing": list(image.GetSpacing()),
            "origin": list(image.GetOrigin()),
            "occupied_voxels": filt.GetNumberOfOccupiedVoxels(),
            "seconds": seconds,
        }
        print(json.dumps(stats))
    return 0


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return voxelize(args)
    except UsageError as error:
        print(f"slicemap: error: {error}", file=sys.stderr)
        return 1
