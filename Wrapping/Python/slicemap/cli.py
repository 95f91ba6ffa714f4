# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Command line: ``python3 -m slicemap voxelize INPUT -o OUTPUT [options]``,
``python3 -m slicemap voxelize INPUT... --output-dir DIR [--format EXT] [options]``,
``python3 -m slicemap voxelize INPUT... --labels -o OUTPUT [options]`` (a label
volume, a label a file) and
``python3 -m slicemap volume INPUT [--dims NX NY NZ] [--grid uniform|adaptive] [--stats]``.

INPUT is a mesh (see slicemap.scenes.read_mesh); OUTPUT is .vti, .vdb, .npy,
.raw, .nii, .nii.gz, .mha or .mhd (see slicemap.formats); .vts for --grid
adaptive. With --output-dir every INPUT is voxelized in the one process (one
voxelizer, one GL context) into DIR/NAME.EXT (DIR and its parents created
where missing), NAME the input's name without its extension; each prints its
--stats line; a file that fails is reported (stderr, naming it) and skipped,
and the exit status is then 1.

The defaults are the voxelizer's own (vtkSlicemapVoxelizerBase): without
--mode the mode is chosen from the mesh (a nonzero solid for a closed mesh and
the built-in default scene, voxelized when there is no INPUT; a winding solid
for an open mesh that encloses a volume: holes, cracks, soups; a conservative
surface for a sheet), a solid fills by the nonzero rule unless --fill says
otherwise, and without --dims the grid has 256 voxels along the longest side of the bounds,
cubic voxels. The mode and fill rule used are printed (stderr) and in --stats.
``--stats`` prints one JSON object on the last line of stdout.

Exit status, the same for every subcommand: 0 done; 1 the work failed (the
input cannot be read or voxelized, an output cannot be written, no GL
context, an open mesh given to ``volume --fill parity|nonzero`` without
--allow-open); 2 a usage error, found from the arguments alone before any
file is read (an unknown option or value, an output extension the mode
cannot write, a bad --padding, --bounds or --picture, label options that
do not go together or a bad --overlap); 130 interrupted
(Ctrl-C, SIGINT): the voxelizer stops at its
next tile or pass (AbortExecute) and no output file is left (outputs are
written through temporaries renamed only once complete).
"""

import argparse
import json
import os
import re
import signal
import sys
import time

from .pipeline import (
    ATTRIBUTE_REDUCTIONS,
    AXES,
    BACKENDS,
    FILLS,
    GRIDS,
    MODES,
    backend_of,
    check_bounds,
    choose_backend,
    configure_voxelizer,
    create_voxelizer,
    distance_band,
    gl_renderer,
    label_options,
    set_attributes,
    set_distance,
    set_fraction,
    set_labels,
    update,
)
from .progress import Progress
from .volume import adaptive_volume, estimate_volume

WINDING_HELP = (
    "winding: generalized winding number > 1/2 (Jacobson et al. 2013): solids "
    "of meshes with holes, cracks and soups; nonzero on closed meshes"
)
MESH_FORMATS = ".stl, .obj, .ply, .vtp, .off, .vtk, .vtu, .vtm, .glb or .gltf"
VOLUME_FORMATS = ("vti", "vdb", "npy", "raw", "nii", "nii.gz", "mha", "mhd")

MAX_DIM = 1 << 20
# The intersecting-pairs check (CGAL, about 20 us a triangle) runs on solids
# of at most this many triangles.
OVERLAP_CHECK_TRIANGLES = 250_000


class UsageError(ValueError):
    """A command-line value is unusable (exit status 2)."""


class Failure(RuntimeError):
    """The work the command line asked for failed (exit status 1)."""


class Interrupted(KeyboardInterrupt):
    """Ctrl-C (SIGINT) stopped the work (exit status 130)."""


class _AbortOnInterrupt:
    """While an algorithm updates, SIGINT sets its AbortExecute (Python runs
    the handler at the algorithm's next ProgressEvent observer, between tiles)
    instead of raising inside VTK's observer, which would exit at once and
    leave the reserved temporaries behind; Interrupted is raised on leaving."""

    def __init__(self, algorithm):
        self.algorithm = algorithm
        self.interrupted = False
        self.previous = None
        self.tag = None

    def _handle(self, signum, frame):
        self.interrupted = True
        self.algorithm.AbortExecuteOn()

    def __enter__(self):
        self.previous = signal.signal(signal.SIGINT, self._handle)
        # Python code at each ProgressEvent, where the handler gets its turn
        self.tag = self.algorithm.AddObserver("ProgressEvent", lambda caller, event: None)
        return self

    def __exit__(self, kind, value, traceback):
        self.algorithm.RemoveObserver(self.tag)
        signal.signal(signal.SIGINT, self.previous)
        if self.interrupted:
            raise Interrupted()


def _positive_dim(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"dimension '{text}' is not an integer") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"dimension {value} must be positive")
    if value > MAX_DIM:
        raise argparse.ArgumentTypeError(f"dimension {value} exceeds {MAX_DIM}")
    return value


def _finite(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"bound '{text}' is not a number") from None
    if value != value or value in (float("inf"), float("-inf")):
        raise argparse.ArgumentTypeError(f"bound '{text}' is not finite")
    return value


def build_parser():
    parser = argparse.ArgumentParser(
        prog="slicemap", description="GPU scene voxelization with slicemaps (VTK filters)."
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    _add_voxelize_parser(sub)
    _add_volume_parser(sub)
    return parser


def _add_voxelize_parser(sub):
    vox = sub.add_parser(
        "voxelize",
        help="voxelize meshes into volume files (.vti, .vdb, "
        ".npy, .raw, .nii, .nii.gz, .mha, .mhd; .vts for "
        "--grid adaptive)",
    )
    _add_voxelize_files(vox)
    _add_voxelize_grid(vox)
    _add_voxelize_method(vox)
    _add_voxelize_labels(vox)
    _add_voxelize_attributes(vox)
    _add_voxelize_fraction(vox)
    _add_voxelize_distance(vox)
    _add_voxelize_report(vox)
    # a batch prints the --stats line of every file; part_files: the INPUTs of one label
    # volume; label_options: pipeline.label_options of the label flags (_check_labels)
    vox.set_defaults(json_line=False, part_files=None, label_options=(None, None, None, []))


def _add_voxelize_files(vox):
    """The inputs, the outputs and their format."""
    vox.add_argument(
        "inputs",
        nargs="*",
        metavar="INPUT",
        help=MESH_FORMATS + " (any VTK dataset by its outer surface); omitted: "
        "the built-in default scene; several: with --output-dir, or --labels "
        "into one label volume",
    )
    vox.add_argument(
        "-o",
        "--output",
        metavar="OUTPUT",
        help="volume to write, by extension: .vti (VTK XML image data), .vdb "
        "(OpenVDB grid), .npy (numpy, shape nx ny nz), .raw (bytes, x "
        "fastest, with an OUTPUT.json sidecar), .nii/.nii.gz (NIfTI, world "
        "= mesh coordinates as RAS) or .mha/.mhd (MetaImage); for --grid "
        "adaptive a structured grid (.vts)",
    )
    vox.add_argument(
        "--output-dir",
        metavar="DIR",
        default=None,
        help="batch: write each INPUT to DIR/NAME.EXT (NAME: the input's name "
        "without its extension), in one process; one --stats line a file; "
        "DIR and its parents are created where missing",
    )
    vox.add_argument(
        "--format",
        choices=VOLUME_FORMATS + ("vts",),
        default=None,
        help="with --output-dir: the extension EXT of the outputs (default vti; "
        "vts for --grid adaptive)",
    )
    vox.add_argument(
        "--vdb-grid",
        choices=["bool", "fog"],
        default="bool",
        help="for .vdb: a BoolGrid (default) or a fog FloatGrid",
    )


def _add_voxelize_grid(vox):
    """The grid: its dimensions and bounds."""
    _add_dims(
        vox,
        "voxels along x, y, z (default: cubic voxels, 256 along the longest side of the bounds)",
    )
    vox.add_argument(
        "--bounds",
        nargs=6,
        type=_finite,
        default=None,
        metavar=("XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"),
        help="grid bounds (default: the input's, grown by --padding voxels a side)",
    )
    vox.add_argument(
        "--padding",
        type=float,
        default=1.0,
        metavar="VOXELS",
        help="voxels added on each side of the input's bounds (default 1; 0: "
        "tight bounds, where a surface crossing exactly on the upper bound "
        "is not set)",
    )


def _add_voxelize_method(vox):
    """How the voxels are set: the mode, fill rule, axes, grid type and backend."""
    vox.add_argument(
        "--mode",
        choices=list(MODES),
        default=None,
        help="surface (OR), solid (centres inside, see --fill), conservative "
        "(every voxel a triangle touches) or auto (the default): a solid for "
        "a closed mesh and the built-in scene, a winding solid for an open "
        "mesh that encloses a volume, conservative for a sheet (an open "
        "surface whose holes take at least 60%% of its area)",
    )
    vox.add_argument(
        "--fill",
        choices=list(FILLS),
        default=None,
        help="solid fill rule: nonzero (default for a closed mesh; winding number "
        "not 0: the union of overlapping closed parts), parity (the paper's "
        "XOR: an odd number of crossings; overlaps come out empty) or "
        + WINDING_HELP
        + " (the default for an open mesh)",
    )
    vox.add_argument("--axis", choices=sorted(AXES), default="z", help="slicing axis")
    vox.add_argument(
        "--axes",
        choices=["x", "y", "z", "xyz"],
        default=None,
        help="xyz: voxelize along x, y and z and combine (OR for surface and "
        "conservative, 2-of-3 vote for solid); a single letter is --axis",
    )
    vox.add_argument(
        "--grid",
        choices=sorted(GRIDS),
        default="uniform",
        help="uniform, or adaptive: each column's slices spread between its own "
        "near and far surface depth (surface and solid mode; writes .vts)",
    )
    _add_backend(vox)


def _add_voxelize_labels(vox):
    """A label volume: where the labels come from and who wins a shared voxel."""
    vox.add_argument(
        "--labels",
        action="store_true",
        help="write a label volume (Labels: 0 background, 1, 2, ... a part, "
        "with its label table): a label a file for several INPUTs (named by "
        "the file's name without its extension), a label a block for one "
        ".vtm or glTF INPUT (named by the block's name)",
    )
    vox.add_argument(
        "--label-array",
        metavar="NAME",
        default=None,
        help="a label volume whose labels are the integer cell array NAME of "
        "the mesh (0: not voxelized)",
    )
    vox.add_argument(
        "--label-by",
        choices=["component"],
        default=None,
        help="component: a label volume, a label for each connected component "
        "(in the order of their first triangle)",
    )
    vox.add_argument(
        "--overlap",
        default=None,
        metavar="first|last|smallest|priority=L1,L2,...",
        help="the label of a voxel several parts take: last (default: the later "
        "part), first, smallest (the part of least voxels: thin parts survive) "
        "or priority=L1,L2,... (highest first; labels not listed rank below, "
        "by last)",
    )


def _array_names(text):
    names = [name for name in text.split(",") if name]
    if not names:
        raise argparse.ArgumentTypeError(f"{text!r} names no array")
    return names


def _add_voxelize_attributes(vox):
    """The mesh's point or cell arrays carried into the shell voxels (.vti)."""
    vox.add_argument(
        "--attributes",
        metavar="NAME[,NAME]",
        type=_array_names,
        default=None,
        help="point or cell arrays of the mesh (colours, scalars, vectors) carried into the "
        "voxels its surface touches (the conservative shell, in any --mode), as arrays of "
        "the same names in the .vti output",
    )
    vox.add_argument(
        "--attribute-reduction",
        choices=list(ATTRIBUTE_REDUCTIONS),
        default=None,
        help="how the values of the triangles touching a voxel combine: mean (default), "
        "max, min (per component) or area (mean weighted by each one's area in the voxel)",
    )
    vox.add_argument(
        "--attribute-fill",
        type=float,
        default=None,
        metavar="VALUE",
        help="the attributes' value off the shell (default 0)",
    )


def _add_voxelize_fraction(vox):
    """The exact volume fractions of a solid's voxels."""
    vox.add_argument(
        "--fraction",
        action="store_true",
        help="also compute the exact fraction of each voxel's box inside the solid (float32 "
        "VolumeFraction, solid mode on closed meshes, --grid uniform): .vti keeps it beside "
        "Occupancy, .npy, .raw, .nii, .nii.gz, .mha and .mhd hold the fractions instead of "
        "the 0/1 voxels, .vdb a fog grid of them; with labels (.vti only, each part closed) "
        "the fraction inside the voxel's own label's part, and where Labels is 0 inside the "
        "whole input, with each part's exact volume in the table (LabelFractionVolumes)",
    )


def _check_fraction(args):
    """The outputs and options --fraction cannot take (the filter checks the mesh)."""
    if not args.fraction:
        return
    if args.grid == "adaptive":
        raise UsageError("--fraction needs --grid uniform: adaptive voxels are not boxes")
    if args.mode in ("surface", "conservative"):
        raise UsageError(f"--fraction needs --mode solid or auto, not {args.mode}")
    labels = _label_source(args) is not None
    if (args.distance or labels) and not args.output.lower().endswith(".vti"):
        other = "--distance" if args.distance else "the labels"
        raise UsageError(
            f"-o {args.output}: --fraction and {other} are two arrays, and this format "
            "holds one: write .vti, or ask for one of them"
        )


def _fraction_stats(args, filt, mesh):
    """The --stats keys of the volumes: from the fractions (--fraction), from
    the voxel count, and the mesh's own (vtkMassProperties, of one mesh: a
    label volume's parts have theirs in the label table); null where not
    computed."""
    if not args.fraction:
        return {"fraction_volume": None, "mesh_volume": None}
    if not mesh.IsA("vtkPolyData"):
        return {"fraction_volume": filt.GetFractionVolume(), "mesh_volume": None}
    from vtkmodules.vtkFiltersCore import vtkMassProperties, vtkTriangleFilter

    triangles = vtkTriangleFilter()
    triangles.SetInputData(mesh)
    mass = vtkMassProperties()
    mass.SetInputConnection(triangles.GetOutputPort())
    mass.Update()
    return {"fraction_volume": filt.GetFractionVolume(), "mesh_volume": mass.GetVolume()}


def _band(text):
    try:
        return distance_band(text if text.strip().lower() == "all" else float(text), "--band")
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from error


def _add_voxelize_distance(vox):
    """The signed distance of the voxel centres (a solid's sign)."""
    vox.add_argument(
        "--distance",
        action="store_true",
        help="the signed distance from each voxel centre to the surface (world units, negative "
        "inside the solid), exact within --band voxels, clamped beyond; written as the "
        "SignedDistance array (.vti, beside Occupancy), as the volume itself (.npy, .raw, "
        ".nii, .nii.gz, .mha, .mhd: float32) or as a narrow-band OpenVDB level set (.vdb)",
    )
    vox.add_argument(
        "--band",
        type=_band,
        default=None,
        metavar="K|all",
        help="the exact band's half-width in voxels of the largest spacing (default 3), or "
        "all: the whole grid",
    )


def _add_voxelize_report(vox):
    """What is shown besides the output: a picture, statistics, progress."""
    vox.add_argument(
        "--picture",
        metavar="PNG",
        default=None,
        help="also render the volume to this PNG (labels: each in its own colour)",
    )
    vox.add_argument(
        "--stats",
        action="store_true",
        help="print a JSON object of counts and per-stage seconds last "
        "(voxel_volume: the solid voxels' volume; fraction_volume and mesh_volume, "
        "with --fraction: the volume from the fractions and vtkMassProperties' (null "
        "for labels, whose table gives each part's fraction_volume); "
        "open_edges: -1 where they are not counted, i.e. --mode surface "
        "and conservative; boundary_loops, cap_area_fraction and "
        "winding_samples: -1 where the winding rule did not run; labels "
        "(id, name, voxels, volume) and contested_voxels: null without a "
        "label volume)",
    )
    vox.add_argument("--quiet", action="store_true", help="no progress bar")


def _add_dims(parser, help_text):
    """The --dims option (voxels along x, y, z), `help_text` its help."""
    parser.add_argument(
        "--dims",
        nargs=3,
        type=_positive_dim,
        metavar=("NX", "NY", "NZ"),
        default=None,
        help=help_text,
    )


def _add_backend(parser):
    """The --backend option, the same for every subcommand."""
    parser.add_argument(
        "--backend",
        choices=list(BACKENDS),
        default="auto",
        help="gpu slicemap, the exact CGAL reference, or auto (default): gpu on "
        "a hardware OpenGL renderer, exact on a software one (llvmpipe)",
    )


def _add_volume_parser(sub):
    vol = sub.add_parser(
        "volume",
        help="estimate a mesh's volume, with a bracket guaranteed for closed meshes "
        "(an open one: its winding solid's, not guaranteed)",
    )
    vol.add_argument("input", metavar="INPUT", help=MESH_FORMATS)
    _add_dims(vol, "voxels along x, y, z (default: 256 along the longest side, cubic voxels)")
    vol.add_argument(
        "--grid",
        choices=sorted(GRIDS),
        default="uniform",
        help="uniform: count solid voxels; adaptive: each column's slices spread "
        "between its near and far depth, by default on 2NX x 2NY x NZ/4 (the "
        "same bits, spent on columns); the bracket comes from the uniform "
        "grid",
    )
    _add_backend(vol)
    vol.add_argument(
        "--allow-open",
        action="store_true",
        help="with --fill parity or nonzero, estimate the volume of an open "
        "mesh anyway (refused otherwise): those rules have no solid for it, "
        'so no bracket is guaranteed ("guaranteed": false); the default fill '
        "(winding) takes open meshes without it",
    )
    vol.add_argument(
        "--fill",
        choices=list(FILLS),
        default=None,
        help="solid fill rule: winding (the default; "
        + WINDING_HELP.split(": ", 1)[1]
        + ", at no extra cost), nonzero (the union of overlapping closed parts "
        "counted once) or parity (overlaps dropped); parity and nonzero "
        "refuse an open mesh without --allow-open",
    )
    vol.add_argument(
        "--stats",
        action="store_true",
        help="make the JSON line (always volume, error_bound, lower, upper, "
        "guaranteed, seconds; open_edges and boundary_loops too for an open "
        "mesh) carry every detail: dims, bounds, fill, open_edges, "
        "boundary_loops, uniform_volume, voxel_volume, per-run seconds",
    )


# The filters' property names in their messages, as the options that set them.
_OPTIONS = {
    "Dimensions": "--dims",
    "ModelBounds": "--bounds",
    "BoundsPadding": "--padding",
    "FuseAxes": "--axes xyz",
}


def _voxelization_failed(message):
    """The Failure for a voxelizer's error message (the filters validate
    every setting; this only names the options the user typed)."""
    return Failure(
        "voxelization failed: "
        + re.sub(r"\b({})\b".format("|".join(_OPTIONS)), lambda m: _OPTIONS[m.group(1)], message)
    )


def _run_voxelizer(filt):
    """Update `filt`; Failure with the filter's message when it fails. Its
    warnings are collected, not printed (callers report them once)."""
    from .pipeline import WarningCollector

    warnings = WarningCollector(filt, echo=False)
    try:
        with _AbortOnInterrupt(filt):
            update(filt, error=_voxelization_failed, scalars=True)
    finally:
        warnings.remove()
    return warnings.messages


def _voxelizer(args, mesh, filt=None):
    """A voxelizer of --backend for `mesh` with --dims (default: the
    voxelizer's), --mode (default auto), --fill and --bounds: `filt` set anew
    if given (a batch reuses one, and the GL context it keeps)."""
    mode = args.mode or "auto"
    if filt is None:
        filt = create_voxelizer(args.backend, args.dims, mode, args.fill, args.bounds)
    else:
        configure_voxelizer(filt, args.dims, mode, args.fill, args.bounds)
    if args.dims is None:
        filt.SetDimensionsToDefault()
    filt.SetInputData(mesh)
    return filt


def _holes(result):
    """An estimate_volume result's open edges in words ("" for a closed mesh)."""
    if result["guaranteed"]:
        return ""
    loops = result["boundary_loops"]
    around = f" in {loops} boundary loops" if loops >= 0 else ""
    return f"{result['open_edges']} open edges{around}"


def volume(args):
    from .scenes import read_mesh

    t0 = time.perf_counter()
    mesh = read_mesh(args.input)
    try:
        result = estimate_volume(
            mesh,
            args.dims,
            args.backend,
            args.grid,
            fill=args.fill,
            allow_open=args.allow_open,
            run=_run_voxelizer,
            error=Failure,
        )
    except Failure as error:
        raise Failure(f"{args.input}: {error}") from error
    holes = _holes(result)
    if holes:
        what = (
            "the estimate is its winding solid's (generalized winding number > 1/2)"
            if result["fill"] == "winding"
            else f"its volume under --fill {result['fill']} is undefined"
        )
        print(
            f"slicemap: warning: {args.input} is an open mesh ({holes}): {what}; the "
            "estimate and its bracket are not guaranteed",
            file=sys.stderr,
        )
    result.update(
        input=args.input,
        grid=args.grid,
        backend=choose_backend(args.backend),
        seconds=time.perf_counter() - t0,
    )
    bracket = (
        "guaranteed bracket" if result["guaranteed"] else f"NOT guaranteed: open mesh, {holes}"
    )
    print(
        f"volume {result['volume']:.6g} +- {result['error_bound']:.3g} "
        f"(in [{result['lower']:.6g}, {result['upper']:.6g}], {bracket})"
    )
    keys = ("volume", "error_bound", "lower", "upper", "guaranteed", "seconds")
    if not result["guaranteed"]:  # the open edges named
        keys += ("open_edges", "boundary_loops")
    print(json.dumps(result if args.stats else {key: result[key] for key in keys}))
    return 0


def _check_overlap(bounds, mesh_bounds):
    """User bounds that miss the mesh give an empty volume: refuse them."""
    if bounds is None:
        return
    for axis, name in enumerate("xyz"):
        lo, hi = mesh_bounds[2 * axis], mesh_bounds[2 * axis + 1]
        if lo > bounds[2 * axis + 1] or hi < bounds[2 * axis]:
            raise Failure(
                f"--bounds miss the mesh on {name}: the mesh spans [{lo:g}, {hi:g}], the bounds "
                f"[{bounds[2 * axis]:g}, {bounds[2 * axis + 1]:g}]; the volume would be empty"
            )


def _check_arguments(args):
    """What only the command line knows: the output names and that the
    --padding and --bounds given are usable (the filter validates the rest)."""
    from .formats import FormatError, extension

    if args.grid == "adaptive":
        if not args.output.lower().endswith(".vts"):
            raise UsageError(
                f"-o {args.output}: the adaptive grid is a structured grid: the "
                "output must end in .vts"
            )
    elif args.output.lower().endswith(".vts"):
        raise UsageError(
            f"-o {args.output}: .vts is the adaptive grid's format (--grid "
            "adaptive); a uniform grid is written as one of .vti, .vdb, .npy, .raw"
        )
    else:
        try:
            extension(args.output)
        except FormatError as error:
            raise UsageError(f"-o {error}") from error
    if not args.padding >= 0.0:  # the filter clamps it to 0
        raise UsageError(f"--padding {args.padding} must be >= 0")
    if args.picture and not args.picture.lower().endswith(".png"):
        raise UsageError(f"--picture {args.picture}: the picture must end in .png")
    check_bounds(args.bounds, "--bounds", UsageError)
    if (args.attributes or args.attribute_reduction or args.attribute_fill is not None) and (
        args.grid == "adaptive" or not args.output.lower().endswith(".vti")
    ):
        raise UsageError(f"-o {args.output}: --attributes are written to .vti outputs only")
    _check_fraction(args)
    _check_distance(args)


def _check_distance(args):
    """What the distance options alone can tell: --band with --distance, a
    solid mode, the uniform grid, no labels, a dense output."""
    if args.band is not None and not args.distance:
        raise UsageError("--band is the signed distance's half-width: it needs --distance")
    if not args.distance:
        return
    if args.mode in ("surface", "conservative"):
        raise UsageError(
            f"--distance --mode {args.mode}: a distance needs a sign, which only a solid gives: "
            "use --mode solid (or no --mode on a closed mesh)"
        )
    if args.grid == "adaptive":
        raise UsageError(
            "--distance: the signed distance is on the uniform grid, not --grid adaptive"
        )
    if _label_source(args):
        raise UsageError("--distance: label volumes have no one solid to take the sign from")
    if args.output.lower().endswith(".vdb") and args.band == float("inf"):
        raise UsageError(
            f"-o {args.output}: a level set is a narrow band, not --band all: give --band K"
        )


def _label_source(args):
    """The label source the options ask for (a pipeline.LABELS name); None without."""
    if args.labels:
        return "blocks"
    if args.label_array is not None:
        return "array"
    return "component" if args.label_by else None


def _check_labels(args):
    """What the label options alone can tell: one source of labels, --overlap
    with one, the uniform grid, INPUT files to label by file or block."""
    given = [
        option
        for option, value in (
            ("--labels", args.labels),
            ("--label-array", args.label_array is not None),
            ("--label-by", args.label_by),
        )
        if value
    ]
    if len(given) > 1:
        raise UsageError(" and ".join(given) + ": choose one source of labels")
    if args.overlap and not given:
        raise UsageError(
            "--overlap decides between labels: it needs --labels, --label-array or --label-by"
        )
    if given and args.grid == "adaptive":
        raise UsageError(f"{given[0]}: label volumes are on the uniform grid, not --grid adaptive")
    if args.label_array == "":
        raise UsageError("--label-array needs the name of a cell array")
    _check_label_options(args)
    if args.labels and not args.inputs:
        raise UsageError(
            "--labels labels INPUT files (a label a file, or a block of one .vtm or "
            "glTF file); the built-in scene by its parts: --label-by component"
        )
    if args.labels and len({os.path.realpath(path) for path in args.inputs}) < len(args.inputs):
        raise UsageError("--labels: an INPUT is given twice (it would be two labels)")


def _check_label_options(args):
    """--label-array and --overlap parsed (pipeline.label_options) into
    args.label_options; a priority list naming a label below 1 or one twice
    is a usage error too."""
    try:
        args.label_options = label_options(
            _label_source(args),
            args.label_array,
            args.overlap,
            names=("--labels", "--label-array", "--overlap"),
        )
    except (TypeError, ValueError) as error:
        raise UsageError(str(error)) from error
    priority = args.label_options[3]
    if any(label < 1 for label in priority) or len(set(priority)) < len(priority):
        raise UsageError(
            f"--overlap {args.overlap}: the labels are 1, 2, ..., each listed once, highest first"
        )


def _check_sidecar(args, option):
    """Failure, before any work, when a label volume's sidecar would replace
    a file that is not its own (see formats.check_label_sidecar)."""
    from .formats import LABEL_SIDECAR_FORMATS, FormatError, check_label_sidecar, extension

    if _label_source(args) is None or extension(args.output) not in LABEL_SIDECAR_FORMATS:
        return
    try:
        check_label_sidecar(args.output)
    except FormatError as error:
        raise Failure(f"{option} {error}") from error


def _reserve(path, option):
    """The AtomicFile of an output option, made up front: an unusable place
    fails before any work, with Failure naming the option."""
    from .formats import AtomicFile, FormatError

    try:
        return AtomicFile(path)
    except FormatError as error:
        raise Failure(f"{option} {error}") from error


def voxelize(args):
    if args.output_dir is not None:
        return voxelize_batch(args)
    if args.format is not None:
        raise UsageError(
            "--format names the outputs of --output-dir; with -o the output's "
            "extension is its format"
        )
    _check_labels(args)
    if len(args.inputs) > 1 and not args.labels:
        raise UsageError(
            f"{len(args.inputs)} inputs need --output-dir DIR (one output a file) or "
            "--labels (one label volume, a label a file); -o writes one"
        )
    if args.output is None:
        raise UsageError(
            "the following arguments are required: -o/--output (or --output-dir DIR for a batch)"
        )
    args.input = args.inputs[0] if args.inputs else None
    args.part_files = args.inputs if len(args.inputs) > 1 else None
    _check_arguments(args)
    _check_sidecar(args, "-o")
    reserved = []
    try:
        reserved.append(_reserve(args.output, "-o"))
        if args.picture:
            reserved.append(_reserve(args.picture, "--picture"))
        return _voxelize(args, *reserved)
    finally:
        for output in reserved:
            output.discard()


def batch_outputs(inputs, folder, extension):
    """{input: FOLDER/NAME.EXTENSION}, NAME the input's file name without its
    extension; UsageError when two inputs would get one output (a.stl and
    a.ply) or an output is one of the inputs."""
    outputs, owners = {}, {}
    for path in inputs:
        name = os.path.splitext(os.path.basename(path))[0]
        output = os.path.join(folder, f"{name}.{extension}")
        if path in outputs:
            raise UsageError(f"{path} is given twice")
        if output in owners:
            raise UsageError(
                f"{owners[output]} and {path} would both be written to {output}: "
                "rename one, or voxelize them in separate runs"
            )
        owners[output] = path
        outputs[path] = output
    sources = {os.path.realpath(path) for path in inputs}
    for output in outputs.values():
        if os.path.realpath(output) in sources:
            raise UsageError(
                f"{output} is an input and would be overwritten: choose another "
                "--output-dir or --format"
            )
    return outputs


def _make_folder(folder):
    """Create --output-dir and its parents where they do not exist (as mkdir
    -p); Failure when it is a file or cannot be made."""
    if os.path.exists(folder) and not os.path.isdir(folder):
        raise Failure(f"--output-dir {folder}: a file, not a folder")
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as error:
        raise Failure(f"--output-dir {folder}: cannot create it: {error.strerror}") from error


def voxelize_batch(args):
    """Voxelize every INPUT into --output-dir with one voxelizer (one GL
    context); a failing file is reported and skipped (exit status 1)."""
    from .formats import FormatError
    from .scenes import MeshError

    if args.output is not None or args.picture is not None:
        raise UsageError(
            "--output-dir names the outputs itself: -o and --picture are for a single INPUT"
        )
    if not args.inputs:
        raise UsageError("--output-dir needs at least one INPUT")
    _check_labels(args)
    extension = args.format or ("vts" if args.grid == "adaptive" else "vti")
    outputs = batch_outputs(args.inputs, args.output_dir, extension)
    args.output = next(iter(outputs.values()))
    try:
        _check_arguments(args)
    except UsageError as error:
        raise UsageError(f"--format {extension}: {error}") from error
    _make_folder(args.output_dir)
    args.json_line = True  # the --stats line, without --stats' overlap check
    failed, reused = 0, {}
    for path, output in outputs.items():
        args.input, args.output = path, output
        try:
            _check_sidecar(args, "--output-dir")
            reserved = _reserve(output, "--output-dir")
            try:
                _voxelize(args, reserved, reused=reused)
            finally:
                reserved.discard()
            sys.stdout.flush()
        except (Failure, FormatError, MeshError) as error:
            failed += 1
            text = str(error)
            print(
                f"slicemap: error: {text if text.startswith(path) else f'{path}: {text}'} "
                "(skipped)",
                file=sys.stderr,
            )
    if failed:
        print(f"slicemap: {failed} of {len(outputs)} inputs failed", file=sys.stderr)
    return 1 if failed else 0


def _mode_and_fill(filt):
    """The mode an updated voxelizer used (a MODES key: --mode, or the one
    auto chose from the mesh) and its fill rule (a FILLS key)."""
    return filt.GetResolvedModeAsString().lower(), filt.GetResolvedFillRuleAsString().lower()


def _mesh_kind(filt, mode, fill):
    """What Mode Auto saw in the mesh of an updated voxelizer, in words."""
    if filt.GetNumberOfTriangles() == 0:
        return "a mesh without triangles"
    if mode == "solid":
        return "an open mesh that encloses a volume" if fill == "winding" else "a closed mesh"
    if fill == "parity":  # parity has no solid for an open mesh
        return "an open mesh under --fill parity"
    return "a sheet (an open surface that encloses no volume)"


def _print_mode(args, filt, mode, fill):
    """Say which mode and fill rule the run used, and why (stderr)."""
    if args.mode and args.mode != "auto":
        how = "--mode"
    elif args.input is None:
        how = "default for the built-in scene"
    else:
        how = "default for " + _mesh_kind(filt, mode, fill)
    fill = f", fill {fill}" if mode == "solid" else ""
    print(f"slicemap: mode {mode}{fill} ({how})", file=sys.stderr)


def _read_input(args):
    """The mesh (without INPUT the built-in scene; with --labels a multiblock
    of parts) and the seconds reading took."""
    from .scenes import default_scene, read_mesh

    t0 = time.perf_counter()
    if args.labels:
        mesh = _read_parts(args.part_files or [args.input])
    else:
        mesh = default_scene() if args.input is None else read_mesh(args.input)
    seconds = time.perf_counter() - t0
    bounds = [0.0] * 6
    mesh.GetBounds(bounds)
    _check_overlap(args.bounds, bounds)
    return mesh, seconds


def _read_parts(files):
    """The parts of a label volume by block: a block a file of several
    `files` (named by its name without extension), else the blocks of the
    one file (scenes.read_parts)."""
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet, vtkMultiBlockDataSet

    from .scenes import read_mesh, read_parts

    def stem(path):
        return os.path.splitext(os.path.basename(path))[0]

    if len(files) == 1:
        return read_parts(files[0], stem(files[0]))
    parts = vtkMultiBlockDataSet()
    for index, path in enumerate(files):
        parts.SetBlock(index, read_mesh(path))
        parts.GetMetaData(index).Set(vtkCompositeDataSet.NAME(), stem(path))
    return parts


def _axis(args):
    return args.axis if args.axes in (None, "xyz") else args.axes


def _configure(args, mesh, reused=None):
    """The voxelizer the options ask for, not yet updated; with `reused` (a
    dict) the one kept there from the previous call, set anew."""
    filt = _voxelizer(args, mesh, (reused or {}).get("voxelizer"))
    if reused is not None:
        reused["voxelizer"] = filt
    filt.SetBoundsPadding(args.padding)
    filt.SetSlicingAxis(AXES[_axis(args)])
    filt.SetFuseAxes(args.axes == "xyz")
    filt.SetGridType(GRIDS[args.grid])
    set_labels(filt, *args.label_options)  # none given: nothing set
    set_fraction(filt, args.fraction)
    options = ("--attributes", "--attribute-reduction", "--attribute-fill")
    set_attributes(filt, args.attributes, args.attribute_reduction, args.attribute_fill, options)
    return set_distance(filt, args.distance, args.band, ("--distance", "--band"))


def _write_outputs(args, dataset, output, picture, metadata):
    """Write the volume (and the picture) into their reserved temporaries,
    commit them, then the .raw sidecar; return the seconds writing took."""
    from .formats import write_sidecar, write_structured_grid_file, write_volume_file

    t0 = time.perf_counter()
    if args.grid == "adaptive":
        write_structured_grid_file(dataset, output.temporary)
    else:
        write_volume_file(dataset, args.output, output.temporary, grid_type=args.vdb_grid)
    seconds = time.perf_counter() - t0
    if picture:
        from .picture import PictureError, render_volume

        try:
            render_volume(dataset, picture.temporary)
        except PictureError as error:
            raise Failure(f"--picture {args.picture}: {error}") from error
        picture.commit()
    output.commit()
    if args.grid != "adaptive" and args.output.lower().endswith(".raw"):
        write_sidecar(dataset, args.output, metadata)
    return seconds


def _count_overlaps(mesh, mode, fill, args, warnings, triangles):
    """The intersecting triangle pairs of `mesh` (overlapping parts), with a
    warning (added to `warnings`) when there are any; for solids with --stats
    or fill parity, of at most OVERLAP_CHECK_TRIANGLES triangles; else None."""
    if (
        mode != "solid"
        or triangles > OVERLAP_CHECK_TRIANGLES
        or not (args.stats or fill == "parity")
        or _label_source(args) is not None  # parts overlap by design: contested_voxels
    ):
        return None
    from . import vtkSlicemapSelfIntersections

    pairs = vtkSlicemapSelfIntersections.CountPairs(mesh)
    if pairs > 0:
        effect = (
            "parity leaves the overlaps empty (--fill nonzero fills them)"
            if fill == "parity"
            else "nonzero fills them as their union"
        )
        message = (
            f"{pairs} pairs of triangles intersect: the mesh overlaps itself (parts "
            f"that are not booleaned); {effect}"
        )
        warnings.messages.append(message)
        print(f"slicemap: warning: {message}", file=sys.stderr)
    return pairs


def _stats(args, filt, mode_fill, warnings, seconds, overlaps=None, mesh=None):
    """The --stats object of an updated voxelizer (`mode_fill`: what
    _mode_and_fill says of it, `mesh` its input); `seconds` adds to its stages."""
    mode, fill = mode_fill
    image = filt.GetOutput()
    stages = {
        filt.GetStageName(i): filt.GetStageSeconds(i) for i in range(filt.GetNumberOfStages())
    }
    stages.setdefault("context", 0.0)
    stages.update(seconds)
    if args.backend == "auto":
        stages["renderer_query"] = gl_renderer()[1]
    bounds = [0.0] * 6
    filt.GetGridBounds(bounds)
    axis = _axis(args)
    return {
        "input": args.part_files or args.input or "default-scene",
        "output": args.output,
        "backend": backend_of(filt),
        "backend_requested": args.backend,
        # the renderer auto decided by; with gpu asked for, its context's (exact: not asked)
        "renderer": gl_renderer()[0] if args.backend != "exact" else None,
        "mode": mode,
        "fill": fill if mode == "solid" else None,
        "fill_requested": args.fill,
        "axis": axis,
        "axes": "xyz" if args.axes == "xyz" else axis,
        "grid": args.grid,
        "open_edges": filt.GetNumberOfOpenEdges(),
        "components": filt.GetNumberOfComponents(),
        "inconsistent_components": filt.GetNumberOfInconsistentComponents(),
        "repaired_components": filt.GetNumberOfRepairedComponents(),
        "non_orientable_components": filt.GetNumberOfNonOrientableComponents(),
        "flipped_triangles": filt.GetNumberOfFlippedTriangles(),
        "inward_components": filt.GetNumberOfInwardComponents(),
        "reversed_components": filt.GetNumberOfReversedComponents(),
        # the winding rule's holes (-1 where not computed: not a winding solid)
        "boundary_loops": filt.GetNumberOfBoundaryLoops(),
        "cap_area_fraction": filt.GetCapAreaFraction(),
        "winding_samples": filt.GetNumberOfWindingSamples(),
        "self_intersections": overlaps,
        "warnings": warnings.messages,
        "triangles": filt.GetNumberOfTriangles(),
        "dims": list(image.GetDimensions()),
        "bounds": bounds,
        "spacing": list(image.GetSpacing()),
        "origin": list(image.GetOrigin()),
        "occupied_voxels": filt.GetNumberOfOccupiedVoxels(),
        "voxel_volume": filt.GetSolidVolume() if filt.GetSolidVolume() >= 0 else None,
        **_fraction_stats(args, filt, mesh),
        **_label_stats(image),
        **_distance_stats(filt),
        **(
            {"volume": adaptive_volume(filt)} if args.grid == "adaptive" and mode == "solid" else {}
        ),
        "seconds": stages,
    }


def _distance_stats(filt):
    """The --stats keys of the signed distance: its band (voxels; "all") and
    the voxels nearer than its half-width; null without --distance."""
    if not filt.GetGenerateSignedDistance():
        return {"distance_band": None, "band_voxels": None}
    band = "all" if filt.GetDistanceBandIsAll() else filt.GetDistanceBand()
    return {"distance_band": band, "band_voxels": filt.GetNumberOfBandVoxels()}


def _label_stats(image):
    """The --stats keys of the label table: labels (id, name, voxels,
    volume) and contested_voxels; null without a label volume."""
    from .formats import label_table

    table = label_table(image) or {"labels": None, "contested_voxels": None}
    return {"labels": table["labels"], "contested_voxels": table["contested_voxels"]}


def _sparse_output(args, picture):
    """A .vdb of the uniform grid without --picture is built from the
    voxelizer's packed tiles (labels: slabs of them), never the dense volume."""
    return args.output.lower().endswith(".vdb") and args.grid == "uniform" and not picture


def _write_tiles(args, filt, output):
    """Voxelize into the reserved .vdb tile by tile (vtkSlicemapOpenVDBWriter
    as the voxelizer's tile sink; Ctrl-C aborts the voxelizer between tiles),
    commit it; return the seconds writing took beyond voxelizing."""
    from .vtkIOSlicemapOpenVDB import vtkSlicemapOpenVDBWriter

    writer = vtkSlicemapOpenVDBWriter()
    writer.SetFileName(output.temporary)
    writer.SetGridType(writer.FOG_GRID if args.vdb_grid == "fog" else writer.BOOL_GRID)
    if _label_source(args) is not None:
        writer.SetGridTypeToLabels()  # the label table from the voxelizer's field data
    elif args.distance:
        writer.SetGridTypeToLevelSet()  # its SignedDistance, tile by tile
    elif args.fraction:
        writer.SetGridTypeToFog()
        writer.SetInputArrayToProcess(0, 0, 0, 0, "VolumeFraction")
    writer.SetInputConnection(filt.GetOutputPort())
    t0 = time.perf_counter()
    with _AbortOnInterrupt(filt):
        update(writer, run=writer.Write, error=_voxelization_failed)
    seconds = time.perf_counter() - t0 - filt.GetStageSeconds("voxelize")
    output.commit()
    return max(seconds, 0.0)


def _voxelize(args, output, picture=None, reused=None):
    """Read, voxelize, write (into the reserved `output` and `picture`), report;
    `reused` keeps the voxelizer for the next call (see _configure)."""
    from .pipeline import WarningCollector

    mesh, read_seconds = _read_input(args)
    filt = _configure(args, mesh, reused)
    warnings = WarningCollector(filt)
    progress = Progress("voxelize", not args.quiet).attach(filt)
    sparse = _sparse_output(args, picture)
    try:
        if sparse:
            write_seconds = _write_tiles(args, filt, output)
        else:
            _run_voxelizer(filt)
    finally:  # a reused voxelizer gets fresh observers next time
        warnings.remove()
        filt.RemoveObserver(progress)
    mode, fill = _mode_and_fill(filt)
    if not args.quiet:
        _print_mode(args, filt, mode, fill)
    t0 = time.perf_counter()
    overlaps = _count_overlaps(mesh, mode, fill, args, warnings, filt.GetNumberOfTriangles())
    overlap_seconds = time.perf_counter() - t0
    if not sparse:
        dataset = filt.GetAdaptiveOutput() if args.grid == "adaptive" else filt.GetOutput()
        write_seconds = _write_outputs(
            args,
            dataset,
            output,
            picture,
            {"mode": mode, "axis": args.axis, "backend": backend_of(filt)},
        )
    if args.stats or args.json_line:
        print(
            json.dumps(
                _stats(
                    args,
                    filt,
                    (mode, fill),
                    warnings,
                    {"read": read_seconds, "write": write_seconds, "overlaps": overlap_seconds},
                    overlaps,
                    mesh,
                )
            )
        )
    return 0


def _parse(parser, argv):
    """The parsed arguments; an option the subcommand does not know is
    reported with the subcommand's usage (exit status 2), not the top level's."""
    args, unknown = parser.parse_known_args(argv)
    if unknown:
        commands = next(
            action for action in parser._actions if isinstance(action, argparse._SubParsersAction)
        )
        owner = commands.choices.get(args.command, parser)
        owner.error("unrecognized arguments: " + " ".join(unknown))
    return args


def _closed_stdout():
    """stdout was closed early (`slicemap ... | head -1`): send what is left
    to /dev/null, so that Python's exit flush raises nothing; exit status 1."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    os.close(devnull)
    return 1


def main(argv=None):
    """Run the command line; return its exit status (see the module's docstring)."""
    parser = build_parser()
    args = _parse(parser, argv)
    if args.command is None:
        parser.print_help()
        return 2
    from .formats import FormatError
    from .scenes import MeshError

    try:
        status = voxelize(args) if args.command == "voxelize" else volume(args)
        sys.stdout.flush()
        return status
    except UsageError as error:
        print(f"slicemap {args.command}: error: {error}", file=sys.stderr)
        return 2
    except (Failure, FormatError, MeshError) as error:
        print(f"slicemap: error: {error}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        return _closed_stdout()
    except KeyboardInterrupt:
        print("slicemap: interrupted", file=sys.stderr)
        return 130
