#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""What --backend auto chooses between: the GPU slicemap and the exact CPU backend.

Prints a Markdown table: median seconds of the "voxelize" stage (input polydata
to finished vtkImageData; the GL context made before, untimed) over --repeat
runs, the backends alternating, for CGAL's bunny00 (75k triangles) at 128^3 and
256^3, bunny00 after two Loop subdivisions (1.2M triangles) at 256^3, and a
rotated cube (12 triangles, each spanning hundreds of voxels: a coarse CAD-like
mesh at high resolution) at 512^3, in solid (nonzero) and conservative mode;
conservative also by the exact backend without its floating-point filter
(UseConservativeFilter off: CGAL for every box, the path before it; not for
the cube, where it takes minutes), and by CudaVox (cuda_voxelizer's CPU path,
OpenMP) when it imports. The conservative columns count the voxels each misses or adds
against the exact result. The header names what auto picks on this renderer.

    /usr/bin/python3 Testing/Benchmarks/benchmark_backends.py --data build/Data/meshes

With CudaVox: a venv over Debian's VTK (``python3 -m venv --system-site-packages``),
``pip install CudaVox==1.7``, then ``pip uninstall numpy`` (its wheel is built for
numpy 1, Debian's), and run the script with that venv's python, OMP_NUM_THREADS=2.
"""

import argparse
import os
import platform
import statistics
import sys
import time

import numpy as np
import vtk
from benchmark_fill import bunny  # the script's folder is on sys.path
from vtkmodules.util.numpy_support import vtk_to_numpy

import slicemap
from slicemap.pipeline import choose_backend, gl_renderer
from slicemap.scenes import read_mesh


def run(voxelizer, mesh, n, mode):
    voxelizer.SetInputData(mesh)
    voxelizer.SetDimensions(n, n, n)
    voxelizer.SetMode(slicemap.pipeline.MODES[mode])
    voxelizer.SetFillRuleToParity()
    voxelizer.Modified()
    voxelizer.Update()
    volume = vtk_to_numpy(voxelizer.GetOutput().GetPointData().GetScalars()).astype(bool)
    return voxelizer.GetStageSeconds("voxelize"), volume


def cudavox(mesh, n, bounds):
    """CudaVox's CPU conservative voxelization (forceCPU; OMP_NUM_THREADS threads)
    on our grid, as a bool array in our x-fastest layout, and its seconds;
    (None, None) when CudaVox does not import."""
    try:
        import CudaVox
    except ImportError:
        return None, None
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float32)
    faces = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3).astype(np.int64)
    t0 = time.perf_counter()
    grid = CudaVox.run(
        faces,
        np.zeros((0, 4), np.int64),
        np.ones(len(faces), np.int64),
        points,
        np.array(bounds[0::2], np.float32),
        np.array(bounds[1::2], np.float32),
        np.array([n, n, n], np.int32),
        False,
        True,
        False,
        False,
    )
    seconds = time.perf_counter() - t0
    return seconds, np.asarray(grid, bool).transpose(2, 1, 0).ravel()  # [x, y, z] -> x fastest


def rotated_cube():
    """A unit cube turned about all three axes: 12 triangles, none along a grid axis."""
    transform = vtk.vtkTransform()
    transform.RotateX(23)
    transform.RotateY(37)
    transform.RotateZ(11)
    cube = vtk.vtkCubeSource()  # kept: a port does not hold its producer
    turn = vtk.vtkTransformPolyDataFilter()
    turn.SetInputConnection(cube.GetOutputPort())
    turn.SetTransform(transform)
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputConnection(turn.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


def missed_extra(volume, reference):
    return (
        f"{int(np.count_nonzero(reference & ~volume))} missed, "
        f"{int(np.count_nonzero(volume & ~reference))} extra"
    )


def median_rows(methods, mesh, n, mode, repeat):
    """{name: (median seconds, last volume)} of the methods, alternating."""
    times, volumes = {name: [] for name in methods}, {}
    for _ in range(repeat):
        for name, voxelizer in methods.items():
            seconds, volumes[name] = run(voxelizer, mesh, n, mode)
            times[name].append(seconds)
    return {name: (statistics.median(times[name]), volumes[name]) for name in methods}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="build/Data/meshes", help="folder of CGAL's meshes")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    small = read_mesh(os.path.join(args.data, "bunny00.off"))
    # name, mesh, n, whether CGAL alone runs too (minutes for the cube's large triangles)
    scenes = [
        ("bunny00", small, 128, True),
        ("bunny00", small, 256, True),
        ("bunny00 x16 (Loop 2)", bunny(args.data), 256, True),
        ("cube, rotated", rotated_cube(), 512, False),
    ]
    renderer = gl_renderer()[0]
    print(f"# Backends, {time.strftime('%Y-%m-%d')}")
    print(
        f"machine: {platform.node()}, {os.cpu_count()} cores; GL renderer: {renderer}; "
        f"auto picks: {choose_backend('auto')}"
    )
    print(
        f"median of {args.repeat} runs (methods alternating), seconds of the 'voxelize' stage; "
        "conservative: voxels missed or added against the exact result; CudaVox: its CPU "
        "path, forced, OMP_NUM_THREADS threads\n"
    )
    print(
        "| scene | triangles | n | mode | gpu s | exact s | exact / gpu | exact, no filter s "
        "| CudaVox CPU s | gpu vs exact | CudaVox vs exact |"
    )
    print("|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    gpu = slicemap.vtkSlicemapVoxelizer()
    exact = slicemap.vtkSlicemapExactVoxelizer()
    unfiltered = slicemap.vtkSlicemapExactVoxelizer()
    unfiltered.SetUseConservativeFilter(False)
    run(gpu, small, 16, "solid")  # the GL context and shaders, untimed
    for name, mesh, n, with_unfiltered in scenes:
        for mode in ("solid", "conservative"):
            methods = {"gpu": gpu, "exact": exact}
            if mode == "conservative" and with_unfiltered:
                methods["unfiltered"] = unfiltered
            rows = median_rows(methods, mesh, n, mode, args.repeat)
            reference = rows["exact"][1]
            cells = ["-"] * 4
            if "unfiltered" in rows:
                cells[0] = f"{rows['unfiltered'][0]:.3f}"
                assert np.array_equal(rows["unfiltered"][1], reference)
            if mode == "conservative":
                cells[2] = missed_extra(rows["gpu"][1], reference)
                bounds = [0.0] * 6
                exact.GetGridBounds(bounds)
                seconds, volume = cudavox(mesh, n, bounds)
                if seconds is not None:
                    cells[1] = f"{seconds:.3f}"
                    cells[3] = missed_extra(volume, reference)
            print(
                f"| {name} | {mesh.GetNumberOfPolys()} | {n} | {mode} | {rows['gpu'][0]:.3f} | "
                f"{rows['exact'][0]:.3f} | {rows['exact'][0] / rows['gpu'][0]:.2f}x | "
                f"{cells[0]} | {cells[1]} | {cells[2]} | {cells[3]} |"
            )
            sys.stdout.flush()


if __name__ == "__main__":
    main()
