# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Volume files by extension: .vti, .vdb, .npy, .raw (+ a .json sidecar),
.nii, .nii.gz, .mha and .mhd (+ its .zraw data file).

Every format keeps the grid: voxel ``(i, j, k)`` of the volume is array
element ``[i, j, k]`` (numpy) or value ``i + nx * (j + ny * k)`` (raw bytes,
x fastest, as VTK stores it), its center at ``origin + (i, j, k) * spacing``.

- ``.vti``: VTK XML image data (zlib-compressed), geometry included.
- ``.vdb``: an OpenVDB grid (``BoolGrid``, or a fog ``FloatGrid`` with
  ``grid_type="fog"``); the grid's transform carries spacing and origin.
- ``.npy``: the scalars as a numpy array of shape ``(nx, ny, nz)``
  (Fortran order, so the file holds VTK's bytes unchanged); geometry is not
  kept, use a sidecar-carrying format for that.
- ``.raw``: the bare values, plus ``OUTPUT.raw.json`` with ``dims``,
  ``spacing``, ``origin``, ``bounds``, ``dtype``, ``order`` and how to load it.
- ``.nii``, ``.nii.gz``: NIfTI-1 (vtkNIFTIImageWriter), uint8, with a qform
  (code 1) and an sform (code 2) that both map voxel ``(i, j, k)`` to the
  mesh's own coordinates ``origin + (i, j, k) * spacing``: the mesh's x, y, z
  are written as NIfTI's world x, y, z, which NIfTI defines as RAS (no flip;
  nibabel's ``affine`` gives them back; ITK-based readers such as SimpleITK
  turn NIfTI into LPS, so they report ``(-x, -y, z)``).
- ``.mha``, ``.mhd``: MetaImage (vtkMetaImageWriter, zlib), ``Offset`` the
  origin and ``ElementSpacing`` the spacing, in the mesh's coordinates as
  they are (ITK reads them unchanged); ``.mhd`` keeps its data in
  ``NAME.zraw`` beside it.

Label volumes (a ``Labels`` point array, as the voxelizers make with a
label source, and the label table in the field data: ``LabelIds``,
``LabelNames``, ``LabelVoxelCounts``, ``LabelVolumes``, ``ContestedVoxels``)
are written as ``Labels`` itself: .vti as is (the table in its field data);
.nii/.nii.gz with the intent code NIFTI_INTENT_LABEL (1002), .mha/.mhd and
.npy as the integer image, each with the table in a JSON sidecar
``STEM.json`` beside it (see label_sidecar); .vdb as an Int32Grid named
"labels" with the table as its JSON metadata "slicemap_labels"; the .raw
sidecar gains the table.

A volume with volume fractions (a ``VolumeFraction`` point array, as the
voxelizers make with GenerateVolumeFraction) or a signed distance (a
``SignedDistance`` array: GenerateSignedDistance) keeps it beside Occupancy
in .vti; the formats that hold one array (.npy, .raw, .nii, .nii.gz, .mha,
.mhd) hold it instead (float32; the distance in world units, negative
inside; the .raw sidecar names it), one of the two at a time; .vdb holds
the fractions as a fog grid and the distance as a narrow-band level set.

Writes go through a temporary folder next to the target, then renames: a
failed write never leaves a partial file nor clobbers an existing one; a
label sidecar never replaces a file that is not the sidecar of the same
volume.
"""

import json
import os
import shutil
import tempfile

FORMATS = (".vti", ".vdb", ".npy", ".raw", ".nii", ".nii.gz", ".mha", ".mhd")
LABELS = "Labels"  # the voxelizers' label array
FRACTION = "VolumeFraction"  # the voxelizers' volume fractions
DISTANCE = "SignedDistance"  # the voxelizers' signed distance array
# The formats whose label table goes into a STEM.json sidecar.
LABEL_SIDECAR_FORMATS = (".nii", ".nii.gz", ".mha", ".mhd", ".npy")
NIFTI_INTENT_LABEL = 1002


class FormatError(ValueError):
    """A volume file cannot be written or read."""


def extension(path):
    """The volume format of `path` (".vti", ...); FormatError if there is none."""
    ext = os.path.splitext(path)[1].lower()
    if path.lower().endswith(".nii.gz"):
        ext = ".nii.gz"
    if ext not in FORMATS:
        raise FormatError(f"{path}: the volume must end in one of " + ", ".join(FORMATS))
    return ext


def sidecar_path(path):
    """The JSON description written next to a .raw volume."""
    return path + ".json"


def label_sidecar_path(path):
    """The JSON label table written next to a label volume `path`:
    STEM.json (out.nii.gz: out.json)."""
    return path[: -len(extension(path))] + ".json"


def _scalars(image):
    """The array a volume file holds: Labels where the image has them, else
    SignedDistance or VolumeFraction where it has one, else the point scalars."""
    data = image.GetPointData()
    scalars = (
        data.GetArray(LABELS)
        or data.GetArray(DISTANCE)
        or data.GetArray(FRACTION)
        or data.GetScalars()
    )
    if scalars is None:
        raise FormatError("the volume has no point scalars to write")
    return scalars


def _has_labels(image):
    return image.GetPointData().GetArray(LABELS) is not None


def label_table(image):
    """The label table of `image`'s field data as ``{"labels": [{"id",
    "name", "voxels", "volume"}, ...], "contested_voxels": N}``, in label
    order, each entry with "fraction_volume" too where the volume has
    fractions (LabelFractionVolumes: the part's exact volume); None when the
    image has no LabelIds."""
    fields = image.GetFieldData()
    ids = fields.GetArray("LabelIds")
    if ids is None:
        return None
    names = fields.GetAbstractArray("LabelNames")
    counts = fields.GetArray("LabelVoxelCounts")
    volumes = fields.GetArray("LabelVolumes")
    contested = fields.GetArray("ContestedVoxels")
    exact = fields.GetArray("LabelFractionVolumes")
    labels = [
        {
            "id": int(ids.GetValue(i)),
            "name": names.GetValue(i) if names else f"label {int(ids.GetValue(i))}",
            "voxels": int(counts.GetTuple1(i)) if counts else None,
            "volume": volumes.GetTuple1(i) if volumes else None,
            **({"fraction_volume": exact.GetTuple1(i)} if exact else {}),
        }
        for i in range(ids.GetNumberOfTuples())
    ]
    return {
        "labels": labels,
        "contested_voxels": int(contested.GetTuple1(0)) if contested else None,
    }


def set_label_table(image, table):
    """Put `table` (as label_table gives it) into `image`'s field data."""
    from vtkmodules.vtkCommonCore import (
        vtkDoubleArray,
        vtkIdTypeArray,
        vtkIntArray,
        vtkStringArray,
    )

    labels = table.get("labels") or []
    columns = (
        (vtkIntArray, "LabelIds", [entry["id"] for entry in labels]),
        (vtkStringArray, "LabelNames", [entry["name"] for entry in labels]),
        (vtkIdTypeArray, "LabelVoxelCounts", [entry["voxels"] for entry in labels]),
        (vtkDoubleArray, "LabelVolumes", [entry["volume"] for entry in labels]),
        (
            vtkDoubleArray,
            "LabelFractionVolumes",
            [entry.get("fraction_volume") for entry in labels],
        ),
        (vtkIdTypeArray, "ContestedVoxels", [table.get("contested_voxels")]),
    )
    for kind, name, values in columns:
        if any(value is None for value in values):
            continue
        array = kind()
        array.SetName(name)
        for value in values:
            array.InsertNextValue(value)
        image.GetFieldData().AddArray(array)


def _geometry(image):
    """The grid and the written array of `image` (a dict that json can write)."""
    import numpy
    from vtkmodules.util.numpy_support import get_numpy_array_type

    scalars = _scalars(image)
    dims = list(image.GetDimensions())
    spacing = list(image.GetSpacing())
    origin = list(image.GetOrigin())
    return {
        "dims": dims,
        "spacing": spacing,
        "origin": origin,
        "bounds": [
            v
            for a in range(3)
            for v in (origin[a] - 0.5 * spacing[a], origin[a] + (dims[a] - 0.5) * spacing[a])
        ],
        "array": scalars.GetName() or "",
        "dtype": numpy.dtype(get_numpy_array_type(scalars.GetDataType())).str,
        "components": scalars.GetNumberOfComponents(),
    }


def describe(image, extra=None):
    """The .raw sidecar's content for `image` (a dict that json can write),
    with the label table when the image has one."""
    info = _geometry(image)
    info["order"] = "x fastest: value (i, j, k) at i + nx * (j + ny * k)"
    info["numpy"] = "numpy.fromfile(path, dtype).reshape(dims, order='F')"
    info.update(label_table(image) or {})
    info.update(extra or {})
    return info


def _written_table(image):
    """The label table written with the label volume `image`: its field
    data's, or without one the labels present, unnamed ("label N"), counted
    from the array."""
    import numpy

    from .arrays import volume_array

    table = label_table(image)
    if table is not None:
        return table
    ids, counts = numpy.unique(volume_array(image, LABELS), return_counts=True)
    voxel = float(numpy.prod(image.GetSpacing()))
    labels = [
        {"id": int(i), "name": f"label {int(i)}", "voxels": int(n), "volume": int(n) * voxel}
        for i, n in zip(ids, counts)
        if i != 0
    ]
    return {"labels": labels, "contested_voxels": None}


def label_sidecar(image, path):
    """The label sidecar of the label volume `image` written as `path`: which
    volume it describes (``volume``, the file's name), its grid (as in the
    .raw sidecar), ``background`` 0, and the table (``labels``: id, name,
    voxels, volume; ``contested_voxels``)."""
    info = {"volume": os.path.basename(path), **_geometry(image), "background": 0}
    info.update(_written_table(image))
    return info


def _own_label_sidecar(path):
    """The label sidecar of the volume `path` (a dict), or None when STEM.json
    is missing, unreadable or another file's."""
    try:
        with open(label_sidecar_path(path)) as stream:
            info = json.load(stream)
    except (OSError, ValueError):
        return None
    return info if isinstance(info, dict) and info.get("volume") == os.path.basename(path) else None


def check_label_sidecar(path):
    """FormatError when writing labels to `path` would replace a file that is
    not its own label sidecar (STEM.json of another volume, or the user's)."""
    sidecar = label_sidecar_path(path)
    if os.path.lexists(sidecar) and _own_label_sidecar(path) is None:
        raise FormatError(
            f"{path}: its label table goes to {sidecar}, which exists and is not the "
            "label sidecar of this volume; move it or choose another output name"
        )


def _write_xml(writer, dataset, path):
    writer.SetFileName(path)
    writer.SetInputData(dataset)
    writer.SetDataModeToAppended()
    writer.SetCompressorTypeToZLib()
    if writer.Write() != 1:
        raise FormatError(f"{path}: writing failed")


def _write_vti(image, path):
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

    _write_xml(vtkXMLImageDataWriter(), image, path)


def write_structured_grid_file(grid, target):
    """Write an adaptive (deformed) grid, a vtkStructuredGrid, into the file
    `target` as VTK XML (.vts), as is."""
    from vtkmodules.vtkIOXML import vtkXMLStructuredGridWriter

    _write_xml(vtkXMLStructuredGridWriter(), grid, target)


def _write_vdb(image, path, grid_type):
    from .pipeline import update
    from .vtkIOSlicemapOpenVDB import vtkSlicemapOpenVDBWriter

    writer = vtkSlicemapOpenVDBWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.SetGridType(writer.FOG_GRID if grid_type == "fog" else writer.BOOL_GRID)
    name = image.GetPointData().GetScalars().GetName()
    if name == DISTANCE:
        writer.SetGridTypeToLevelSet()
    elif name == FRACTION:
        writer.SetGridTypeToFog()
    if _has_labels(image):
        writer.SetGridTypeToLabels()
        writer.SetLabelTable(json.dumps(_written_table(image)))
    update(writer, run=writer.Write, error=FormatError, fallback=f"{path}: writing failed")


def _values_image(image, path, ext):
    """The image a format other than .vti holds: `image`'s SignedDistance or
    VolumeFraction alone where it has one, else `image`."""
    data = image.GetPointData()
    present = [name for name in (DISTANCE, FRACTION) if data.GetArray(name) is not None]
    if len(present) > 1:
        raise FormatError(
            f"{path}: {ext} holds one array and the volume has both {DISTANCE} and "
            f"{FRACTION}: write .vti, or ask for one of them"
        )
    return _one_array_image(image, present[0]) if present else image


def _one_array_image(image, name):
    """`image`'s geometry with its array `name` (Labels, VolumeFraction,
    SignedDistance) as its one array, the active scalars (the image the files
    other than .vti hold), the field data kept."""
    from vtkmodules.vtkCommonDataModel import vtkImageData

    one = vtkImageData()
    one.CopyStructure(image)
    one.GetPointData().SetScalars(image.GetPointData().GetArray(name))
    one.GetFieldData().ShallowCopy(image.GetFieldData())
    return one


def _identity():
    from vtkmodules.vtkCommonMath import vtkMatrix4x4

    return vtkMatrix4x4()


def _write_nifti(image, path):
    from vtkmodules.vtkIOImage import vtkNIFTIImageHeader, vtkNIFTIImageWriter

    writer = vtkNIFTIImageWriter()
    writer.SetFileName(path)  # .nii.gz: gzip-compressed, by the name
    writer.SetInputData(image)
    if _has_labels(image):  # a label map to 3D Slicer, ITK-SNAP, FSLeyes
        header = vtkNIFTIImageHeader()
        header.SetIntentCode(NIFTI_INTENT_LABEL)
        header.SetIntentName(LABELS)
        writer.SetNIFTIHeader(header)
    # VTK maps its data coordinates (origin + ijk * spacing) through these
    # into NIfTI's world: identity keeps the mesh's coordinates.
    writer.SetQFormMatrix(_identity())
    writer.SetSFormMatrix(_identity())
    writer.Write()
    if writer.GetErrorCode():
        raise FormatError(f"{path}: writing failed")


def _write_metaimage(image, path):
    from vtkmodules.vtkIOImage import vtkMetaImageWriter

    writer = vtkMetaImageWriter()
    writer.SetFileName(path)  # .mhd: the data in NAME.zraw beside it
    writer.SetInputData(image)
    writer.SetCompression(True)
    writer.Write()
    if writer.GetErrorCode():
        raise FormatError(f"{path}: writing failed")


def _write_npy(image, path):
    import numpy

    from .arrays import volume_array

    with open(path, "wb") as stream:
        numpy.save(stream, volume_array(image))


def _write_raw(image, path):
    from .arrays import volume_array

    with open(path, "wb") as stream:
        volume_array(image).ravel(order="F").tofile(stream)


class AtomicFile:
    """A file written in a temporary folder next to it, under its own name,
    and moved into place by commit(): a failed write never leaves a partial
    file nor clobbers an existing one. Files a writer puts beside it (a .mhd's
    .zraw data) are moved too, before it. The folder is made at once, so an
    unusable place fails before any work.

    Use as ``with AtomicFile(path) as out: write(out.temporary)``, which
    commits when the block succeeds, or call commit() and discard() (which
    removes the temporary folder if it is still there) yourself.

    Raises
    ------
    FormatError
        `path` is a folder, its folder is missing or unwritable; at commit,
        nothing was written or a rename failed.
    """

    def __init__(self, path):
        self.path = path
        directory = os.path.dirname(os.path.abspath(path))
        if os.path.isdir(path):
            raise FormatError(f"{path}: is a folder")
        if not os.path.isdir(directory):
            raise FormatError(f"{path}: the folder {directory} does not exist")
        try:
            self.folder = tempfile.mkdtemp(prefix=".slicemap-", dir=directory)
        except OSError as error:
            raise FormatError(f"{path}: cannot write in {directory}: {error.strerror}") from error
        self.temporary = os.path.join(self.folder, os.path.basename(path))

    def commit(self):
        if not os.path.isfile(self.temporary) or os.path.getsize(self.temporary) == 0:
            raise FormatError(f"{self.path}: writing failed (nothing was written)")
        directory = os.path.dirname(os.path.abspath(self.path))
        companions = sorted(set(os.listdir(self.folder)) - {os.path.basename(self.path)})
        try:
            for name in companions + [os.path.basename(self.path)]:
                os.replace(os.path.join(self.folder, name), os.path.join(directory, name))
        except OSError as error:
            raise FormatError(f"{self.path}: cannot replace it: {error.strerror}") from error

    def discard(self):
        shutil.rmtree(self.folder, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, kind, value, traceback):
        try:
            if kind is None:
                self.commit()
        finally:
            self.discard()


def write_volume(image, path, grid_type="bool", metadata=None):
    """Write `image` (vtkImageData with point scalars) to `path` by its extension.

    Parameters
    ----------
    image : vtkImageData
        The volume, e.g. a voxelizer's output.
    path : str
        Ends in .vti, .vdb, .npy, .raw, .nii, .nii.gz, .mha or .mhd.
    grid_type : {"bool", "fog"}
        For .vdb: a BoolGrid (default) or a fog FloatGrid.
    metadata : dict, optional
        Extra entries for the .raw sidecar (mode, backend, ...).

    A label volume (a ``Labels`` point array) is written as its labels, with
    its table (see the module's description); the label sidecar STEM.json
    is committed with the volume.

    Raises
    ------
    FormatError
        Unknown extension, missing or unwritable folder, no scalars, a label
        sidecar that would replace another file, or a failed write; raised
        before anything is written where it can be.

    Examples
    --------
    >>> import os, tempfile, vtk, slicemap
    >>> from slicemap.formats import write_volume, read_volume
    >>> vox = slicemap.vtkSlicemapExactVoxelizer()
    >>> sphere = vtk.vtkSphereSource()   # keep the source referenced
    >>> vox.SetInputConnection(sphere.GetOutputPort())
    >>> vox.SetDimensions(16, 16, 16)
    >>> vox.SetModeToSolid()
    >>> vox.Update()
    >>> folder = tempfile.mkdtemp()
    >>> write_volume(vox.GetOutput(), os.path.join(folder, "ball.vdb"))
    >>> back = read_volume(os.path.join(folder, "ball.vdb"))
    >>> back.GetDimensions(), back.GetPointData().GetScalars().GetName()
    ((16, 16, 16), 'Occupancy')
    """
    ext = extension(path)
    with AtomicFile(path) as out:
        write_volume_file(image, path, out.temporary, grid_type)  # a label sidecar beside it
    if ext == ".raw":
        write_sidecar(image, path, metadata)


def write_volume_file(image, path, target, grid_type="bool"):
    """Write `image` in the format of `path`'s extension into the file `target`,
    as is (no temporary, no rename, no .raw sidecar; a .mhd's data file and a
    label volume's sidecar go beside `target`, named after it): for callers
    that manage the file themselves, like the command line (an AtomicFile's
    commit moves them with it)."""
    ext = extension(path)
    if grid_type not in ("bool", "fog"):
        raise FormatError(f"grid type '{grid_type}' is not 'bool' or 'fog'")
    _scalars(image)
    if _has_labels(image) and ext != ".vti":
        if ext in LABEL_SIDECAR_FORMATS:
            check_label_sidecar(path)
            _write_json(label_sidecar(image, path), label_sidecar_path(target))
        image = _one_array_image(image, LABELS)
    elif ext != ".vti":
        image = _values_image(image, path, ext)
    if ext == ".vti":
        _write_vti(image, target)
    elif ext == ".vdb":
        _write_vdb(image, target, grid_type)
    elif ext == ".npy":
        _write_npy(image, target)
    elif ext in (".nii", ".nii.gz"):
        _write_nifti(image, target)
    elif ext in (".mha", ".mhd"):
        _write_metaimage(image, target)
    else:
        _write_raw(image, target)


def _write_json(info, target):
    with open(target, "w") as stream:
        json.dump(info, stream, indent=1)
        stream.write("\n")


def write_sidecar(image, path, metadata=None):
    """Write the .json sidecar of the .raw volume `path` (atomically)."""
    info = describe(image, metadata)

    with AtomicFile(sidecar_path(path)) as out:
        _write_json(info, out.temporary)


def _vtk_volume_reader(path, ext, grid_name):
    if ext == ".vti":
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader

        return vtkXMLImageDataReader()
    if ext in (".nii", ".nii.gz"):
        from vtkmodules.vtkIOImage import vtkNIFTIImageReader

        return vtkNIFTIImageReader()
    if ext in (".mha", ".mhd"):
        from vtkmodules.vtkIOImage import vtkMetaImageReader

        return vtkMetaImageReader()
    from .vtkIOSlicemapOpenVDB import vtkSlicemapOpenVDBReader

    reader = vtkSlicemapOpenVDBReader()
    if grid_name:
        reader.SetGridName(grid_name)
    return reader


def _nifti_origin(reader, path):
    """The world position of voxel (0, 0, 0) of an axis-aligned NIfTI file:
    VTK's reader gives origin 0 and the offset in the sform (or qform)."""
    matrix = reader.GetSFormMatrix() or reader.GetQFormMatrix()
    if matrix is None:
        return (0.0, 0.0, 0.0)
    if any(matrix.GetElement(r, c) != float(r == c) for r in range(3) for c in range(3)):
        raise FormatError(
            f"{path}: the NIfTI volume is rotated or flipped; only axis-aligned "
            "volumes (as write_volume writes them) are read"
        )
    return tuple(matrix.GetElement(r, 3) for r in range(3))


def read_volume(path, grid_name=None):
    """Read a volume written by write_volume (or any .vti/.vdb/.mha/.mhd, or
    an axis-aligned .nii/.nii.gz) into vtkImageData.

    .npy files carry no geometry: spacing 1 and origin 0 unless a .json
    sidecar is next to them (NAME.npy.json, or the label sidecar STEM.json).
    .raw needs its sidecar. A label volume comes back as Labels with its
    table in the field data (from its label sidecar, the .vdb's metadata or
    the .raw sidecar).
    """
    ext = extension(path)
    if not os.path.isfile(path):
        raise FormatError(f"{path}: no such file")
    if ext in (".npy", ".raw"):
        return _read_array_volume(path, ext)
    return _read_vtk_volume(path, ext, grid_name)


def _read_vtk_volume(path, ext, grid_name):
    """A volume that a VTK reader (ours for .vdb) reads."""
    from vtkmodules.vtkCommonDataModel import vtkImageData

    from .pipeline import update

    reader = _vtk_volume_reader(path, ext, grid_name)
    reader.SetFileName(path)
    image = vtkImageData()
    image.ShallowCopy(
        update(
            reader,
            error=FormatError,
            scalars=True,
            prefix=f"{path}: cannot read it as {ext}: ",
            fallback="no point scalars",
        )
    )
    if ext in (".nii", ".nii.gz"):
        image.SetOrigin(_nifti_origin(reader, path))
    if ext not in (".vti", ".vdb"):  # those keep the array's name and the label table
        image.GetPointData().GetScalars().SetName("Occupancy")
        _restore_labels(image, _own_label_sidecar(path))
    return image


def _read_array_volume(path, ext):
    """A .npy or .raw volume, with the geometry of its sidecar."""
    import numpy

    from .arrays import image_from_array

    info = None
    if os.path.isfile(sidecar_path(path)):
        with open(sidecar_path(path)) as stream:
            info = json.load(stream)
    if ext == ".npy":
        array = numpy.load(path)
        if array.ndim != 3:
            raise FormatError(f"{path}: a volume needs 3 dimensions, the array has {array.ndim}")
    else:
        if info is None:
            raise FormatError(f"{path}: its sidecar {sidecar_path(path)} is missing")
        dims = tuple(int(n) for n in info["dims"])
        array = numpy.fromfile(path, dtype=numpy.dtype(info["dtype"]))
        if array.size != dims[0] * dims[1] * dims[2]:
            raise FormatError(f"{path}: {array.size} values, but the sidecar says dims {dims}")
        array = array.reshape(dims, order="F")
    labels = _own_label_sidecar(path) if ext == ".npy" else None
    info = info or labels
    spacing = info["spacing"] if info else (1.0, 1.0, 1.0)
    origin = info["origin"] if info else (0.0, 0.0, 0.0)
    name = info.get("array", "Occupancy") if info else "Occupancy"
    image = image_from_array(array, spacing=spacing, origin=origin, name=name or "Occupancy")
    _restore_labels(image, labels or (info if info and "labels" in info else None))
    return image


def _restore_labels(image, table):
    """A volume read with its label table (`table`, a sidecar's or the .vdb
    metadata's; None: none): its array is Labels and the table its field data."""
    if table is None:
        return
    image.GetPointData().GetScalars().SetName(LABELS)
    set_label_table(image, table)
