# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The NIfTI and MetaImage volumes as readers outside VTK see them: nibabel
and SimpleITK, from PyPI in a virtual environment of their own (no system
site packages, so no VTK), made on the first run under the test output folder
and reused. The exact reference's solid bunny, written as .nii, .nii.gz, .mha
and .mhd, must hold the same set voxels, each at its world position
(origin + (i, j, k) * spacing): nibabel's affine gives NIfTI's RAS world,
which is the mesh's frame; SimpleITK reports NIfTI in LPS, (-x, -y, z), and
MetaImage as written. Exit status 77 (skipped) only when PyPI is unreachable.
"""

import json
import os
import subprocess
import sys

import numpy

import slicemap
from slicemap.arrays import volume_array
from slicemap.formats import write_volume
from slicemap.scenes import read_mesh

from slicemap_testing import require_pypi

OUTPUT = os.environ.get("SLICEMAP_TEST_OUTPUT", "/tmp")
VENV = os.path.join(OUTPUT, "venv-independent-readers")
PACKAGES = ("nibabel>=5,<6", "SimpleITK>=2.3,<3")
BUNNY = os.path.join(os.environ.get("SLICEMAP_TEST_DATA", ""), "meshes", "bunny00.off")

# Run by the venv's interpreter: the set voxels' values and world positions.
READ = r"""
import json, sys
import numpy, nibabel, SimpleITK
job = json.load(sys.stdin)
report = {}
for path in job["files"]:
    voxels = job["voxels"]
    entry = {}
    if ".nii" in path:
        image = nibabel.load(path)
        data = numpy.asarray(image.dataobj)
        entry["nibabel"] = {"count": int((data != 0).sum()), "shape": list(data.shape),
                            "values": [int(data[tuple(v)]) for v in voxels],
                            "world": [(image.affine @ [*v, 1])[:3].tolist() for v in voxels],
                            "codes": [int(image.header["qform_code"]),
                                      int(image.header["sform_code"])]}
    image = SimpleITK.ReadImage(path)
    data = SimpleITK.GetArrayViewFromImage(image)
    entry["simpleitk"] = {"count": int((data != 0).sum()), "shape": list(image.GetSize()),
                          "values": [int(image.GetPixel(v)) for v in voxels],
                          "world": [list(image.TransformIndexToPhysicalPoint(v))
                                    for v in voxels]}
    report[path] = entry
json.dump(report, sys.stdout)
"""


def run(*args, **kwargs):
    done = subprocess.run(args, capture_output=True, text=True, timeout=600, **kwargs)
    if done.returncode != 0:
        sys.exit(f"FAILED: {' '.join(args)}\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}")
    return done.stdout


def venv_python():
    """The venv's interpreter, with nibabel and SimpleITK (installed if missing)."""
    python = os.path.join(VENV, "bin", "python")
    probe = [python, "-c", "import nibabel, SimpleITK"]
    if os.path.exists(python) and subprocess.run(probe, capture_output=True).returncode == 0:
        return python
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    run("/usr/bin/python3", "-m", "venv", "--clear", VENV, env=env)
    run(python, "-m", "pip", "install", "--quiet", *PACKAGES, env=env)
    return python


def volume():
    vox = slicemap.vtkSlicemapExactVoxelizer()
    vox.SetInputData(read_mesh(BUNNY))
    vox.SetDimensions(61, 53, 47)
    vox.SetModeToSolid()
    vox.SetFillRuleToParity()
    vox.Update()
    return vox.GetOutput()


def check(report, world, count, dims):
    """The failures (strings) of each file's readings against the written volume."""
    failures = []
    tolerance = 1e-5 * numpy.abs(world).max()  # NIfTI and MetaImage spacing: float32
    lps = world * [-1.0, -1.0, 1.0]
    for path, entry in report.items():
        nifti = ".nii" in path
        for reader, expected in (("nibabel", world), ("simpleitk", lps if nifti else world)):
            if reader not in entry:
                continue
            got = entry[reader]
            error = numpy.abs(numpy.array(got["world"]) - expected).max()
            for what, ok in (
                ("set voxels", got["count"] == count),
                ("dims", got["shape"] == dims),
                ("values", set(got["values"]) == {1}),
                (f"world positions (off by {error:.3g})", error <= tolerance),
            ):
                if not ok:
                    failures.append(f"{os.path.basename(path)}, {reader}: {what}: {got}")
        if nifti and entry["nibabel"]["codes"] != [1, 2]:
            failures.append(f"{path}: qform/sform codes {entry['nibabel']['codes']}, not [1, 2]")
    return failures


def main():
    require_pypi("nibabel", "nibabel and SimpleITK come from there")
    python = venv_python()
    image = volume()
    occupancy = volume_array(image)
    set_voxels = numpy.argwhere(occupancy)
    picks = set_voxels[numpy.random.default_rng(12).choice(len(set_voxels), 40, replace=False)]
    picks = numpy.vstack([set_voxels[0], set_voxels[-1], picks])
    world = numpy.array(image.GetOrigin()) + picks * numpy.array(image.GetSpacing())
    folder = os.path.join(OUTPUT, "independent-readers")
    os.makedirs(folder, exist_ok=True)
    files = [os.path.join(folder, "bunny" + ext) for ext in (".nii", ".nii.gz", ".mha", ".mhd")]
    for path in files:
        write_volume(image, path)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    report = json.loads(
        run(
            python,
            "-c",
            READ,
            env=env,
            input=json.dumps({"files": files, "voxels": picks.tolist()}),
        )
    )
    failures = check(report, world, int(occupancy.sum()), list(image.GetDimensions()))
    if failures:
        sys.exit("FAILED:\n" + "\n".join(failures))
    print(
        f"{len(files)} files, {int(occupancy.sum())} set voxels, {len(picks)} positions "
        "checked by nibabel and SimpleITK"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
