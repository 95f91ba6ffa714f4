# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Atheris (libFuzzer for Python) harness of the structural pre-checks of PLY,
STL and OBJ files (slicemap.meshcheck) and of what they guard: each input is
written to a file of the chosen format and read with slicemap.scenes.read_mesh,
the CLI's path, so VTK's reader sees whatever passes the checks.

A MeshError (a refusal naming the problem) is fine; any other exception, a
crash of VTK's reader (abort, segfault) or a hang (-timeout) is a finding.
Coverage feedback comes from meshcheck, the code under test.

    PYTHONPATH=build/lib/python3.11/dist-packages VENV/bin/python \\
        Testing/Fuzz/fuzz_meshcheck.py --format ply [libFuzzer options] CORPUS SEEDS

scripts/fuzz.sh runs it; see there for the venv.
"""

import os
import sys

import atheris

with atheris.instrument_imports(include=["slicemap.meshcheck"]):
    import slicemap.meshcheck  # noqa: F401

from vtkmodules.vtkCommonCore import vtkObject  # noqa: E402

from slicemap.scenes import MeshError, read_mesh  # noqa: E402


def main():
    args = sys.argv[:]
    ext = ".ply"
    if "--format" in args:
        at = args.index("--format")
        ext = "." + args[at + 1]
        del args[at : at + 2]
    if ext not in (".ply", ".stl", ".obj"):
        sys.exit("fuzz_meshcheck: --format is ply, stl or obj")
    path = f"/dev/shm/slicemap-fuzz-{os.getpid()}{ext}"
    vtkObject.GlobalWarningDisplayOff()  # refusals are expected, in their thousands

    def test_one_input(data):
        with open(path, "wb") as f:
            f.write(data)
        try:
            read_mesh(path)
        except MeshError:
            pass

    atheris.Setup(args, test_one_input)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
