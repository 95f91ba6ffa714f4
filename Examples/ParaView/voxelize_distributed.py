# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Voxelize a mesh in pieces with the Slicemap ParaView plugin, one piece a
rank, and write the volume as a .pvti (a .vti a piece, and the .pvti that
puts them together, written by the first rank).

    mpiexec -n 2 build-paraview/bin/pvbatch Examples/ParaView/voxelize_distributed.py \\
        mesh.off volume.pvti --dimensions 128 128 128 --mode Solid

ParaView splits the volume's whole extent among the ranks and each asks the
Voxelize filter for its own extent; every rank reads the whole mesh (the
filter asks its input for all of it). Rank 0 prints its extent and
seconds (pvbatch runs the script on rank 0, the other ranks serve it; the
save is collective, so they cover every piece). The plugin comes from
--plugin, else $SLICEMAP_PARAVIEW_PLUGIN
(which build-paraview/bin/pvbatch sets)."""

import argparse
import os
import time

from paraview import servermanager
from paraview.simple import LoadPlugin, SaveData


def parse():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mesh", help="the mesh (.off)")
    parser.add_argument("output", help="the volume to write (.pvti)")
    parser.add_argument("--dimensions", type=int, nargs=3, default=[128, 128, 128])
    parser.add_argument("--mode", default="Solid", choices=["Surface", "Solid", "Conservative"])
    parser.add_argument(
        "--backend",
        default="Auto",
        choices=["Auto", "GPU", "Exact"],
        help="the Voxelize filter's Backend (Auto: exact on a software "
        "OpenGL renderer such as llvmpipe, else GPU)",
    )
    parser.add_argument("--plugin", default=os.environ.get("SLICEMAP_PARAVIEW_PLUGIN"))
    args = parser.parse_args()
    if not args.output.endswith(".pvti"):
        parser.error(f"{args.output}: the output must be a .pvti")
    if not args.plugin:
        parser.error("give --plugin or set SLICEMAP_PARAVIEW_PLUGIN")
    return args


def main():
    args = parse()
    LoadPlugin(args.plugin, ns=globals())
    reader = SlicemapOFFReader(FileName=args.mesh)
    voxels = Voxelize(
        Input=reader, Dimensions=args.dimensions, Mode=args.mode, Backend=args.backend
    )
    start = time.perf_counter()
    SaveData(args.output, proxy=voxels)
    seconds = time.perf_counter() - start
    controller = servermanager.vtkProcessModule.GetProcessModule().GetGlobalController()
    piece = voxels.GetClientSideObject().GetOutputDataObject(0)
    print(
        f"rank {controller.GetLocalProcessId()} of {controller.GetNumberOfProcesses()}: "
        f"extent {list(piece.GetExtent())}, {seconds:.2f} s",
        flush=True,
    )


if __name__ == "__main__":
    main()
