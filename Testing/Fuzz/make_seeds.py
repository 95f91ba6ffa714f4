#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Seed corpora of scripts/fuzz.sh: OUT/off, OUT/ply, OUT/stl, OUT/obj.

Each gets the bad-file battery of TestSlicemapBadFiles.py (a sphere written by
VTK's writers, binary and ASCII, whole and cut at 3, 40 and 85 %; empty and
garbage files; absurd counts; NaN and infinite coordinates), the regression
files kept from earlier fuzzing (Wrapping/Python/Testing/Data/BadFiles), and
for OFF the heads of CGAL's test meshes.

    /usr/bin/python3 Testing/Fuzz/make_seeds.py OUT [--meshes build/Data/meshes]
"""

import argparse
import glob
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "Wrapping", "Python", "Testing", "Python"))
from TestSlicemapBadFiles import ABSURD_COUNTS, write_mesh  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402

EXTS = (".off", ".ply", ".stl", ".obj")
MESH_HEAD = 65536  # libFuzzer's -max_len cuts longer inputs anyway


def battery(out):
    """(extension, name, bytes) of the bad-file battery."""
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(24)
    sphere.SetPhiResolution(12)
    sphere.Update()
    for ext in EXTS:
        for binary in (True, False) if ext in (".stl", ".ply") else (False,):
            path = os.path.join(out, f"sphere-{int(binary)}{ext}")
            write_mesh(path, sphere.GetOutput(), binary)
            with open(path, "rb") as f:
                data = f.read()
            os.remove(path)
            yield ext, f"sphere-{int(binary)}", data
            for percent in (3, 40, 85):
                yield ext, f"cut{percent}-{int(binary)}", data[: len(data) * percent // 100]
            if not binary:
                for bad in (b"nan", b"inf"):
                    yield ext, f"{bad.decode()}", data.replace(b"0.", bad + b" ", 1)
        yield ext, "empty", b""
        yield ext, "garbage-text", b"this is not a mesh\n" * 4
        yield ext, "garbage-binary", bytes((i * 7919) % 256 for i in range(3000))
    for name, text in ABSURD_COUNTS.items():
        yield os.path.splitext(name)[1], "absurd-" + name, text.encode("latin-1")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out")
    parser.add_argument("--meshes", default=os.path.join(ROOT, "build", "Data", "meshes"))
    args = parser.parse_args()
    for ext in EXTS:
        os.makedirs(os.path.join(args.out, ext[1:]), exist_ok=True)
    seeds = list(battery(args.out))
    kept = glob.glob(os.path.join(ROOT, "Wrapping", "Python", "Testing", "Data", "BadFiles", "*"))
    for path in kept + sorted(glob.glob(os.path.join(args.meshes, "*.off"))):
        with open(path, "rb") as f:
            seeds.append((os.path.splitext(path)[1], os.path.basename(path), f.read(MESH_HEAD)))
    for ext, name, data in seeds:
        if ext in EXTS:
            with open(os.path.join(args.out, ext[1:], name), "wb") as f:
                f.write(data)
    print(f"make_seeds: {len(seeds)} seeds in {args.out}")


if __name__ == "__main__":
    main()
