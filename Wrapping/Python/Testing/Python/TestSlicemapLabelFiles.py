# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Label volumes in files (issue 25): images carrying a ``Labels`` array and
the label table in their field data, built by hand (unsigned char up to 255,
unsigned short from 256, unsigned int for 70,000), written as every format.

- slicemap.formats reads each back with the same labels, type, geometry and
  table (.vti: field data; .nii/.nii.gz/.mha/.mhd/.npy: the STEM.json sidecar;
  .vdb: the grid's metadata; .raw: its sidecar).
- As 3D Slicer and ITK-SNAP see them: nibabel reads the NIfTI files as label
  maps (intent code NIFTI_INTENT_LABEL, an unsigned integer datatype, the
  labels at their world positions); SimpleITK reads NIfTI and MetaImage as
  unsigned integer images with the same labels, and the MetaImage header's
  ElementType is an unsigned integer; vdb_print shows an int32 grid "labels"
  with background 0 and the table as metadata.
- The sidecar never replaces a file the user has, nor another volume's
  sidecar; a failed write leaves neither the volume nor the sidecar.

nibabel and SimpleITK come from PyPI in the venv of scripts/readers-venv.sh
(the ctest fixture makes it); the test runs again inside it. Skipped with the
reason only when PyPI could not be reached.
"""

import os
import sys

VENV = os.environ.get("SLICEMAP_READERS_VENV", "")
PYTHON = os.path.join(VENV, "bin", "python")
if VENV and os.path.exists(PYTHON) and os.path.realpath(sys.prefix) != os.path.realpath(VENV):
    os.execv(PYTHON, [PYTHON] + sys.argv)  # run again inside the venv

import json  # noqa: E402
import shutil  # noqa: E402
import subprocess  # noqa: E402
import unittest  # noqa: E402
from unittest import mock  # noqa: E402

import numpy  # noqa: E402

from slicemap import formats  # noqa: E402
from slicemap.arrays import image_from_array, volume_array  # noqa: E402

from slicemap_test_helpers import TemporaryDirectoryTestCase  # noqa: E402
from slicemap_testing import SKIP  # noqa: E402

try:
    import nibabel
    import SimpleITK
except ImportError:
    nibabel = SimpleITK = None

DIMS = (23, 17, 11)
SPACING = (0.5, 0.75, 1.25)
ORIGIN = (-3.25, 10.0, 0.5)
# The largest label of each case and the type that holds it.
CASES = ((255, numpy.uint8), (256, numpy.uint16), (70000, numpy.uint32))
SIDECAR_KEYS = {
    "volume",
    "dims",
    "spacing",
    "origin",
    "bounds",
    "array",
    "dtype",
    "components",
    "background",
    "labels",
    "contested_voxels",
}
METAIMAGE_TYPES = {numpy.uint8: "MET_UCHAR", numpy.uint16: "MET_USHORT", numpy.uint32: "MET_UINT"}


def unavailable():
    """Why PyPI's readers are missing when PyPI was unreachable (the fixture
    says so), else None."""
    try:
        with open(VENV + ".unavailable") as reason:
            return reason.read().strip()
    except OSError:
        return None


def labels_array(top, dtype):
    """Labels 1, 7 and `top` in overlapping-free boxes, label 5 at random
    voxels (seed 25); labels 2 (in the table, no voxel) and 0 elsewhere."""
    labels = numpy.zeros(DIMS, dtype=dtype, order="F")
    labels[1:9, 2:12, 1:6] = 1
    labels[10:22, 0:7, 3:10] = 7
    labels[12:20, 9:17, 0:11] = top
    rng = numpy.random.default_rng(25)
    labels[tuple(rng.integers(0, DIMS, size=(40, 3)).T)] = 5
    return labels


def label_image(top, dtype):
    """A hand-built label volume (Labels active, beside an Occupancy union)
    with its table; the table itself."""
    labels = labels_array(top, dtype)
    image = image_from_array(labels, spacing=SPACING, origin=ORIGIN, name=formats.LABELS)
    occupancy = image_from_array((labels != 0).astype(numpy.uint8), name="Occupancy")
    image.GetPointData().AddArray(occupancy.GetPointData().GetScalars())
    voxel = float(numpy.prod(SPACING))
    names = {1: "heart", 2: "empty part", 5: "speckle", 7: "lungs", top: "ribs"}
    table = {
        "labels": [
            {
                "id": i,
                "name": names[i],
                "voxels": int((labels == i).sum()),
                "volume": int((labels == i).sum()) * voxel,
            }
            for i in sorted(names)
        ],
        "contested_voxels": 13,
    }
    formats.set_label_table(image, table)
    return image, labels, table


def world(voxels):
    return numpy.array(ORIGIN) + numpy.asarray(voxels) * numpy.array(SPACING)


class TestLabelFiles(TemporaryDirectoryTestCase):
    def require_readers(self):
        """Skip without PyPI; fail when the venv lacks the readers otherwise."""
        if nibabel is not None:
            return
        if unavailable():
            self.skipTest(unavailable())
        self.fail(
            f"nibabel and SimpleITK do not import (venv {VENV or 'SLICEMAP_READERS_VENV unset'})"
        )

    def write(self, image, stem, ext):
        """Write `image` as STEM-EXT.EXT: one label sidecar (STEM-EXT.json) each."""
        path = self.path(f"{stem}-{ext[1:].replace('.', '-')}{ext}")
        formats.write_volume(image, path)
        return path

    def test_read_back_by_slicemap(self):
        for top, dtype in CASES:
            image, labels, table = label_image(top, dtype)
            for ext in formats.FORMATS:
                with self.subTest(top=top, ext=ext):
                    back = formats.read_volume(self.write(image, f"labels-{top}", ext))
                    got = volume_array(back)
                    self.assertEqual(back.GetPointData().GetScalars().GetName(), "Labels")
                    self.assertEqual(got.dtype, numpy.dtype(dtype))
                    self.assertTrue(numpy.array_equal(got, labels))
                    self.assertEqual(formats.label_table(back), table)
                    numpy.testing.assert_allclose(back.GetSpacing(), SPACING, rtol=1e-6)
                    numpy.testing.assert_allclose(back.GetOrigin(), ORIGIN, rtol=1e-6)

    def test_sidecar_schema(self):
        image, labels, table = label_image(256, numpy.uint16)
        for ext in formats.LABEL_SIDECAR_FORMATS:
            with self.subTest(ext=ext):
                path = self.write(image, "organs", ext)
                with open(formats.label_sidecar_path(path)) as stream:
                    sidecar = json.load(stream)
                self.assertEqual(set(sidecar), SIDECAR_KEYS)
                self.assertEqual(sidecar["volume"], os.path.basename(path))
                self.assertEqual(sidecar["dims"], list(DIMS))
                self.assertEqual(sidecar["array"], "Labels")
                self.assertEqual(numpy.dtype(sidecar["dtype"]), numpy.uint16)
                self.assertEqual(sidecar["background"], 0)
                self.assertEqual(sidecar["labels"], table["labels"])
                self.assertEqual(sidecar["contested_voxels"], 13)
        with open(self.write(image, "organs", ".raw") + ".json") as stream:
            self.assertEqual(json.load(stream)["labels"], table["labels"])

    def test_vti_keeps_both_arrays_and_the_field_data(self):
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader

        image, labels, table = label_image(70000, numpy.uint32)
        reader = vtkXMLImageDataReader()
        reader.SetFileName(self.write(image, "parts", ".vti"))
        reader.Update()
        back = reader.GetOutput()
        self.assertTrue(numpy.array_equal(volume_array(back, "Labels"), labels))
        self.assertTrue(numpy.array_equal(volume_array(back, "Occupancy"), labels != 0))
        self.assertEqual(formats.label_table(back), table)
        self.assertEqual(os.listdir(self.dir), ["parts-vti.vti"])  # no sidecar

    def test_nibabel_reads_label_maps(self):
        self.require_readers()
        picks = numpy.argwhere(labels_array(256, numpy.uint16))[::97]
        for top, dtype in CASES:
            image, labels, _ = label_image(top, dtype)
            for ext in (".nii", ".nii.gz"):
                with self.subTest(top=top, ext=ext):
                    nifti = nibabel.load(self.write(image, f"map-{top}", ext))
                    self.assertEqual(nifti.header.get_intent()[0], "label")
                    self.assertEqual(int(nifti.header["intent_code"]), 1002)
                    self.assertEqual(nifti.header.get_data_dtype(), numpy.dtype(dtype))
                    self.assertTrue(numpy.array_equal(numpy.asarray(nifti.dataobj), labels))
                    mapped = (nifti.affine @ numpy.c_[picks, numpy.ones(len(picks))].T)[:3].T
                    numpy.testing.assert_allclose(mapped, world(picks), rtol=1e-6)

    def test_simpleitk_reads_integer_images(self):
        self.require_readers()
        for top, dtype in CASES:
            image, labels, _ = label_image(top, dtype)
            for ext in (".nii.gz", ".mha", ".mhd"):
                with self.subTest(top=top, ext=ext):
                    path = self.write(image, f"itk-{top}", ext)
                    itk = SimpleITK.ReadImage(path)
                    got = SimpleITK.GetArrayFromImage(itk).transpose(2, 1, 0)  # z, y, x
                    self.assertEqual(got.dtype, numpy.dtype(dtype))
                    self.assertTrue(numpy.array_equal(got, labels))
                    lps = [-1.0, -1.0, 1.0] if ".nii" in ext else [1.0, 1.0, 1.0]
                    numpy.testing.assert_allclose(
                        itk.TransformIndexToPhysicalPoint((3, 4, 5)),
                        world([3, 4, 5]) * lps,
                        rtol=1e-6,
                    )
                    if ext != ".nii.gz":
                        with open(path, "rb") as stream:
                            header = stream.read(1024).split(b"ElementDataFile")[0].decode()
                        self.assertIn(f"ElementType = {METAIMAGE_TYPES[dtype]}", header)

    @unittest.skipIf(shutil.which("vdb_print") is None, "vdb_print is not installed")
    def test_vdb_print_sees_an_int32_label_grid(self):
        image, labels, table = label_image(256, numpy.uint16)
        path = self.write(image, "parts", ".vdb")
        done = subprocess.run(["vdb_print", "-m", path], capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        lines = [line.strip() for line in done.stdout.splitlines()]
        self.assertTrue(any(line.split()[:2] == ["labels", "int32"] for line in lines), lines)
        self.assertIn("background: 0", lines)
        metadata = next(line for line in lines if line.startswith("slicemap_labels:"))
        self.assertEqual(json.loads(metadata.split(":", 1)[1]), table)
        self.assertEqual(os.listdir(self.dir), ["parts-vdb.vdb"])

    def test_sidecar_replaces_no_other_file(self):
        image, labels, _ = label_image(255, numpy.uint8)
        with open(self.path("scan.json"), "w") as stream:
            stream.write('{"mine": true}\n')
        with self.assertRaisesRegex(formats.FormatError, "scan.json, which exists"):
            formats.write_volume(image, self.path("scan.nii.gz"))
        self.assertEqual(sorted(os.listdir(self.dir)), ["scan.json"])  # no volume, no temporary
        os.remove(self.path("scan.json"))
        formats.write_volume(image, self.path("scan.nii.gz"))
        formats.write_volume(image, self.path("scan.nii.gz"))  # its own sidecar: replaced
        with self.assertRaisesRegex(formats.FormatError, "not the label sidecar of this volume"):
            formats.write_volume(image, self.path("scan.mha"))  # scan.nii.gz's sidecar
        self.assertEqual(sorted(os.listdir(self.dir)), ["scan.json", "scan.nii.gz"])
        formats.write_volume(image, self.path("scan.vdb"))  # no sidecar: no conflict
        formats.write_volume(image, self.path("scan.vti"))

    def test_failed_write_leaves_nothing(self):
        image, labels, _ = label_image(255, numpy.uint8)
        failing = mock.patch.object(
            formats, "_write_nifti", side_effect=formats.FormatError("boom")
        )
        with failing, self.assertRaisesRegex(formats.FormatError, "boom"):
            formats.write_volume(image, self.path("heart.nii"))
        self.assertEqual(os.listdir(self.dir), [])
        floats = image_from_array(numpy.full(DIMS, 1.5, dtype=numpy.float32), name="Labels")
        with self.assertRaisesRegex(formats.FormatError, "integers, not float"):
            formats.write_volume(floats, self.path("float.vdb"))
        self.assertEqual(os.listdir(self.dir), [])


def main():
    program = unittest.main(exit=False)
    if not program.result.wasSuccessful():
        return 1
    if program.result.skipped and unavailable():
        print(f"SKIP: {unavailable()}")
        return SKIP
    return 0


if __name__ == "__main__":
    sys.exit(main())
