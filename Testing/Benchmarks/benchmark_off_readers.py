#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""OFF reading: vtkSlicemapOFFReader against CGAL's readers, speed and bad files.

Prints two Markdown tables. Speed: CGAL's bunny00 Loop-subdivided twice (1.2M
triangles, written to a temporary .off), median wall seconds of --repeat reads,
each in a fresh process, and the peak resident memory the read added. Bad files:
every malformed OFF case the tests use (TestSlicemapBadInput.cxx,
TestSlicemapBadFiles.py, TestSlicemapOFFReader.cxx) and a few more, with what each
reader says; "must" is what the tests need (read it, or refuse it).

    cmake --build build --target benchmark_off_readers
    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 \\
        Testing/Benchmarks/benchmark_off_readers.py --data build/Data/meshes \\
        > docs/benchmark-off-readers.md

Each read runs in its own process under an address-space limit (--limit-mib) and
a time limit, so that a reader that allocates what a header claims fails there.
"""

import argparse
import os
import platform
import resource
import statistics
import struct
import subprocess
import sys
import tempfile
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersSources import vtkSphereSource

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_voxelize import load  # noqa: E402  (the benchmarks' 1.2M-triangle bunny)

READERS = ("slicemap", "cgal-soup", "cgal-soup-vtk", "cgal-mesh")
TRI = b"0 0 0\n1 0 0\n0 1 0\n"


def write_off(path, mesh):
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    offsets = vtk_to_numpy(mesh.GetPolys().GetOffsetsArray())
    ids = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray())
    with open(path, "w") as f:
        f.write(f"OFF\n{len(points)} {len(offsets) - 1} 0\n")
        np.savetxt(f, points, fmt="%.17g")
        if np.all(np.diff(offsets) == 3):
            np.savetxt(
                f, np.hstack([np.full((len(offsets) - 1, 1), 3), ids.reshape(-1, 3)]), fmt="%d"
            )
        else:
            for a, b in zip(offsets[:-1], offsets[1:]):
                f.write(" ".join(str(v) for v in [b - a, *ids[a:b]]) + "\n")


def sphere_off(folder):
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(24)
    sphere.SetPhiResolution(12)
    sphere.Update()
    path = os.path.join(folder, "sphere.off")
    write_off(path, sphere.GetOutput())
    with open(path, "rb") as f:
        return f.read()


def bad_files(folder):
    """(name, must, contents): must is 'read' or 'refuse'."""
    s = sphere_off(folder)
    lines = s.decode().splitlines()
    first = lines[2].split()
    non_finite = {
        bad: ("\n".join(lines[:2] + [" ".join([bad] + first[1:])] + lines[3:]) + "\n").encode()
        for bad in ("nan", "inf")
    }
    binary = (
        b"OFF BINARY\n"
        + struct.pack(">3i", 3, 1, 0)
        + struct.pack(">9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
        + struct.pack(">5i", 3, 0, 1, 2, 0)
    )
    return [
        ("empty", "refuse", b""),
        ("not OFF: one line of text", "refuse", b"this is not a mesh\n"),
        ("not OFF: 4 lines of text", "refuse", b"this is not a mesh\n" * 4),
        ("not OFF: 10 bytes of binary", "refuse", b"\x01\x02\xff\x00\x7f OFF"),
        ("not OFF: 3000 bytes of noise", "refuse", bytes((i * 7919) % 256 for i in range(3000))),
        ("header typo OFFF", "refuse", b"OFFF\n3 1 0\n" + TRI + b"3 0 1 2\n"),
        ("no counts", "refuse", b"OFF\n"),
        ("negative vertex count", "refuse", b"OFF\n-3 1 0\n"),
        ("fractional vertex count 3.5", "refuse", b"OFF\n3.5 1 0\n" + TRI + b"3 0 1 2\n"),
        ("vertex count 1e12, 3 bytes of data", "refuse", b"OFF\n1000000000000 1 0\n0 0 0\n"),
        ("face count 2e9, 1 face", "refuse", b"OFF\n3 2000000000 0\n" + TRI + b"3 0 1 2\n"),
        ("counts 5e7 / 5e7, 6 bytes of data", "refuse", b"OFF\n50000000 50000000 0\n0 0 0\n"),
        ("sphere cut at 3%", "refuse", s[: len(s) * 3 // 100]),
        ("sphere cut at 40%", "refuse", s[: len(s) * 40 // 100]),
        ("sphere cut at 85%", "refuse", s[: len(s) * 85 // 100]),
        ("vertex list truncated", "refuse", b"OFF\n4 2 0\n0 0 0\n1 0 0\n"),
        ("vertex with 2 coordinates", "refuse", b"OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n"),
        ("non-numeric coordinate", "refuse", b"OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n"),
        ("coordinate 1e999", "refuse", b"OFF\n3 1 0\n0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n"),
        (
            "NOFF vertex without normal",
            "refuse",
            b"NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0\n0 1 0 0 0 1\n3 0 1 2\n",
        ),
        ("face truncated", "refuse", b"OFF\n3 1 0\n" + TRI + b"3 0 1\n"),
        ("face of 1e9 vertices", "refuse", b"OFF\n3 1 0\n" + TRI + b"1000000000 0 1 2\n"),
        ("face of 0 vertices", "refuse", b"OFF\n3 1 0\n" + TRI + b"0\n"),
        ("index out of range", "refuse", b"OFF\n3 1 0\n" + TRI + b"3 0 1 7\n"),
        ("negative index", "refuse", b"OFF\n3 1 0\n" + TRI + b"3 0 -1 2\n"),
        ("fractional index 1.5", "refuse", b"OFF\n3 1 0\n" + TRI + b"3 0 1.5 2\n"),
        ("nan coordinate", "read", b"OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"),
        ("sphere, nan coordinate", "read", non_finite["nan"]),
        ("sphere, inf coordinate", "read", non_finite["inf"]),
        ("points only (0 faces)", "read", b"OFF\n3 0 0\n" + TRI),
        ("flat square", "read", b"OFF\n4 2 0\n0 0 0\n2 0 0\n0 1 0\n2 1 0\n3 0 1 2\n3 1 3 2\n"),
        (
            "comments, blank lines, CRLF",
            "read",
            b"# c\r\nOFF # k\r\n\r\n3 1 0 # n\r\n0 0 0\r\n1 0 0 # v\r\n0 1 0\r\n# f\r\n3 0 1 2\r\n",
        ),
        ("counts on the header line", "read", b"OFF 3 1 0\n" + TRI + b"3 0 1 2\n"),
        ("no edge count", "read", b"OFF\n3 1\n" + TRI + b"3 0 1 2\n"),
        (
            "COFF, face colour",
            "read",
            b"COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
            b"0 1 0 0 0 255 255\n3 0 1 2 1 0 0\n",
        ),
        ("data after the last face", "read", b"OFF\n3 1 0\n" + TRI + b"3 0 1 2\nextra\n"),
        ("4OFF (homogeneous)", "either", b"4OFF\n3 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n"),
        ("nOFF (n-dimensional)", "either", b"nOFF\n3\n3 1 0\n" + TRI + b"3 0 1 2\n"),
        ("binary OFF", "either", binary),
    ]


def limit_memory(mib):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (mib << 20, mib << 20))

    return apply


def read_once(harness, reader, path, limit_mib, timeout):
    """-> (ok, seconds, peak MiB, points, cells, message)."""
    try:
        done = subprocess.run(
            [harness, reader, path],
            capture_output=True,
            text=True,
            timeout=timeout,
            preexec_fn=limit_memory(limit_mib),
        )
    except subprocess.TimeoutExpired:
        return False, timeout, float("nan"), 0, 0, f"HANGS (killed after {timeout} s)"
    lines = done.stdout.splitlines()
    fields = lines[-1].split("\t") if lines else []
    if done.returncode != 0 or len(fields) != 6:
        return (
            False,
            float("nan"),
            float("nan"),
            0,
            0,
            f"CRASHES (exit {done.returncode}): {done.stderr.strip()[-200:]}",
        )
    return (
        fields[0] == "ok",
        float(fields[1]),
        float(fields[2]),
        int(fields[3]),
        int(fields[4]),
        fields[5],
    )


def speed_table(args, folder):
    mesh = load(os.path.join(args.data, "bunny00.off"), 2)
    path = os.path.join(folder, "bunny00-loop2.off")
    write_off(path, mesh)
    print(
        f"Speed: bunny00 Loop-subdivided twice, {mesh.GetNumberOfPoints()} points, "
        f"{mesh.GetNumberOfPolys()} triangles, {os.path.getsize(path) / 2**20:.1f} MiB of "
        f"ASCII OFF; median of {args.repeat} reads, each in a fresh process\n"
    )
    print(
        "| reader | seconds (median) | min | max | vs slicemap | peak memory added, MiB | "
        "points | cells |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    runs = {reader: [] for reader in READERS}
    for _ in range(args.repeat):  # interleaved, so that load changes hit every reader alike
        for reader in READERS:
            runs[reader].append(read_once(args.harness, reader, path, args.limit_mib, args.timeout))
    ours = statistics.median(r[1] for r in runs["slicemap"])
    for reader in READERS:
        seconds = [r[1] for r in runs[reader]]
        ok, _, peak, points, cells, message = runs[reader][-1]
        note = "" if ok else f" (fails: {message})"
        median = statistics.median(seconds)
        print(
            f"| {reader}{note} | {median:.3f} | {min(seconds):.3f} | {max(seconds):.3f} | "
            f"{median / ours:.1f}x | {peak:.0f} | {points} | {cells} |"
        )
        sys.stdout.flush()


def cell(result, must):
    ok, seconds, peak, points, cells, message = result
    verdict = "reads" if ok else "refuses"
    wrong = (must == "read" and not ok) or (must == "refuse" and ok)
    text = f"{'**' if wrong else ''}{verdict}{'**' if wrong else ''}"
    if ok:
        text += f" ({points} points, {cells} cells)"
    if message:
        text += ": " + message.replace("|", "\\|")
    if peak > 10 or seconds > 0.5:
        text += f" [{peak:.0f} MiB, {seconds:.2f} s]"
    return text


def bad_file_table(args, folder):
    print(
        "\nBad files: what each reader says (**bold**: not what the tests need; "
        "[memory, time] where over 10 MiB or 0.5 s)\n"
    )
    print("| case | must | slicemap | cgal-soup |")
    print("|---|---|---|---|")
    for i, (name, must, data) in enumerate(bad_files(folder)):
        path = os.path.join(folder, f"case{i:02d}.off")
        with open(path, "wb") as f:
            f.write(data)
        row = [
            cell(read_once(args.harness, reader, path, args.limit_mib, args.timeout), must)
            for reader in ("slicemap", "cgal-soup")
        ]
        print(f"| {name} | {must} | " + " | ".join(r.replace(path, "FILE") for r in row) + " |")
        sys.stdout.flush()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", default="build/Data/meshes", help="folder of CGAL's meshes")
    parser.add_argument(
        "--harness",
        default="build/bin/benchmark_off_readers",
        help="the C++ harness (cmake --build build --target benchmark_off_readers)",
    )
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument(
        "--limit-mib", type=int, default=4096, help="address-space limit of each read, MiB"
    )
    parser.add_argument("--timeout", type=float, default=60, help="time limit of each read, s")
    parser.add_argument("--skip-speed", action="store_true", help="only the bad-file table")
    args = parser.parse_args()
    if not os.access(args.harness, os.X_OK):
        sys.exit(
            f"{args.harness}: not built; run cmake --build build --target benchmark_off_readers"
        )
    print(f"# OFF readers: vtkSlicemapOFFReader and CGAL 5.5, {time.strftime('%Y-%m-%d')}")
    print(f"machine: {platform.node()}, {os.cpu_count()} cores\n")
    with tempfile.TemporaryDirectory() as folder:
        if not args.skip_speed:
            speed_table(args, folder)
        bad_file_table(args, folder)


if __name__ == "__main__":
    main()
