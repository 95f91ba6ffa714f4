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

Writes go through a temporary folder next to the target, then renames: a
failed write never leaves a partial file nor clobbers an existing one.
"""

import json
import os
import shutil
import tempfile

FORMATS = (".vti", ".vdb", ".npy", ".raw", ".nii", ".nii.gz", ".mha", ".mhd")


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


def _scalars(image):
    scalars = image.GetPointData().GetScalars()
    if scalars is None:
        raise FormatError("the volume has no point scalars to write")
    return scalars


def describe(image, extra=None):
    """The sidecar's content for `image` (a dict that json can write)."""
    import numpy
    from vtkmodules.util.numpy_support import get_numpy_array_type

    scalars = _scalars(image)
    dims = list(image.GetDimensions())
    spacing = list(image.GetSpacing())
    origin = list(image.GetOrigin())
    info = {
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
        "order": "x fastest: value (i, j, k) at i + nx * (j + ny * k)",
        "numpy": "numpy.fromfile(path, dtype).reshape(dims, order='F')",
    }
    info.update(extra or {})
    return info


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
    update(writer, run=writer.Write, error=FormatError, fallback=f"{path}: writing failed")


def _identity():
    from vtkmodules.vtkCommonMath import vtkMatrix4x4

    return vtkMatrix4x4()


def _write_nifti(image, path):
    from vtkmodules.vtkIOImage import vtkNIFTIImageWriter

    writer = vtkNIFTIImageWriter()
    writer.SetFileName(path)  # .nii.gz: gzip-compressed, by the name
    writer.SetInputData(image)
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

    Raises
    ------
    FormatError
        Unknown extension, missing or unwritable folder, no scalars, or a
        failed write; raised before anything is written where it can be.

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
        write_volume_file(image, path, out.temporary, grid_type)
    if ext == ".raw":
        write_sidecar(image, path, metadata)


def write_volume_file(image, path, target, grid_type="bool"):
    """Write `image` in the format of `path`'s extension into the file `target`,
    as is (no temporary, no rename, no sidecar; a .mhd's data file goes beside
    `target`, named after it): for callers that manage the file themselves,
    like the command line."""
    ext = extension(path)
    if grid_type not in ("bool", "fog"):
        raise FormatError(f"grid type '{grid_type}' is not 'bool' or 'fog'")
    _scalars(image)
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


def write_sidecar(image, path, metadata=None):
    """Write the .json sidecar of the .raw volume `path` (atomically)."""
    info = describe(image, metadata)

    with AtomicFile(sidecar_path(path)) as out, open(out.temporary, "w") as stream:
        json.dump(info, stream, indent=1)
        stream.write("\n")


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
    sidecar is next to them. .raw needs its sidecar.
    """
    from vtkmodules.vtkCommonDataModel import vtkImageData

    from .pipeline import update

    ext = extension(path)
    if not os.path.isfile(path):
        raise FormatError(f"{path}: no such file")
    if ext not in (".npy", ".raw"):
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
        if ext not in (".vti", ".vdb"):  # the array name is not kept
            image.GetPointData().GetScalars().SetName("Occupancy")
        return image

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
    spacing = info["spacing"] if info else (1.0, 1.0, 1.0)
    origin = info["origin"] if info else (0.0, 0.0, 0.0)
    name = info.get("array", "Occupancy") if info else "Occupancy"
    return image_from_array(array, spacing=spacing, origin=origin, name=name or "Occupancy")
