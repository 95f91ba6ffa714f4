# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Refraction and absorption from a solid slicemap along the view: CGAL's bunny
(bunny00, closed; or any closed mesh) as a coloured glass in front of a
checkered wall. The light enters at the front surface and leaves at the back
one, both with the mesh's interpolated normals (the pass's surface pass); the
thickness between them comes from the slicemap.

    /usr/bin/python3 Examples/Python/refraction_glass.py [MESH.off] [-o bunny.png]

Prints the volume the pass estimates from its slicemap next to
vtkMassProperties' (they agree on closed meshes).
"""

import argparse
import os
import sys

from vtkmodules.vtkFiltersCore import vtkMassProperties

import slicemap  # noqa: F401  (loads the GL modules first)
from slicemap import effects
from slicemap.scenes import MeshError


def default_mesh():
    """CGAL's bunny00 from the test data set-up (build/Data/meshes of this
    example's source tree, or $SLICEMAP_TEST_DATA/meshes), None without it."""
    here = os.path.dirname(os.path.abspath(__file__))
    for data in (
        os.environ.get("SLICEMAP_TEST_DATA"),
        os.path.join(here, "..", "..", "build", "Data"),
    ):
        if data and os.path.isfile(os.path.join(data, "meshes", "bunny00.off")):
            return os.path.normpath(os.path.join(data, "meshes", "bunny00.off"))
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "mesh",
        nargs="?",
        default=None,
        help="a closed mesh (default: CGAL's bunny00.off of the build tree's "
        "test data, build/Data/meshes)",
    )
    parser.add_argument("-o", "--output", default="refraction-bunny.png", help="the PNG written")
    parser.add_argument("--size", type=int, nargs=2, default=(800, 600), help="image size")
    parser.add_argument("--slices", type=int, default=512, help="slices along the view")
    parser.add_argument(
        "--absorption",
        type=float,
        nargs=3,
        default=(0.5, 1.5, 3.0),
        help="Beer-Lambert coefficients (r g b) per unit of thickness",
    )
    parser.add_argument("--ior", type=float, default=1.33, help="index of refraction")
    args = parser.parse_args()
    mesh = args.mesh or default_mesh()
    if mesh is None:
        parser.error(
            "no MESH given and no bunny00.off in build/Data/meshes of the source tree "
            "nor in $SLICEMAP_TEST_DATA/meshes: pass a closed mesh"
        )
    try:
        renderer, window, glass = effects.glass_scene(
            mesh, tuple(args.size), args.slices, tuple(args.absorption), args.ior
        )
    except MeshError as error:
        sys.exit(f"refraction_glass.py: error: {error}")
    refraction = renderer.GetPass()
    refraction.ComputeVolumeOn()
    window.Render()
    effects.write_png(window, args.output)
    mass = vtkMassProperties()
    mass.SetInputData(glass.GetMapper().GetInput())
    mass.Update()
    print(
        f"{args.output}: {refraction.GetNumberOfRefractiveTriangles()} triangles, "
        f"slicemap volume {refraction.GetVolume():.6f}, vtkMassProperties {mass.GetVolume():.6f}"
    )
    window.Finalize()


if __name__ == "__main__":
    main()
