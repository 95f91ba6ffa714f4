"""Refraction and absorption from a solid slicemap along the view: CGAL's lion
(or any closed mesh) as a coloured glass in front of a checkered wall.

    /usr/bin/python3 Examples/Python/refraction_lion.py [MESH.off] [-o lion.png]

Prints the volume the pass estimates from its slicemap next to
vtkMassProperties' (they agree on closed meshes; CGAL's lion has holes, so
its "volume" is only the parity solid's).
"""
import argparse
import os
import sys

from vtkmodules.vtkFiltersCore import vtkMassProperties

import slicemap  # noqa: F401  (loads the GL modules first)
from slicemap import effects
from slicemap.scenes import MeshError


def default_mesh():
    """CGAL's lion from the test data set-up (build/Data/meshes of this
    example's source tree, or $SLICEMAP_TEST_DATA/meshes), None without it."""
    here = os.path.dirname(os.path.abspath(__file__))
    for data in (os.environ.get("SLICEMAP_TEST_DATA"),
                 os.path.join(here, "..", "..", "build", "Data")):
        if data and os.path.isfile(os.path.join(data, "meshes", "lion.off")):
            return os.path.normpath(os.path.join(data, "meshes", "lion.off"))
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mesh", nargs="?", default=None,
                        help="a closed mesh (default: CGAL's lion.off of the build tree's "
                             "test data, build/Data/meshes)")
    parser.add_argument("-o", "--output", default="refraction-lion.png", help="the PNG written")
    parser.add_argument("--size", type=int, nargs=2, default=(800, 600), help="image size")
    parser.add_argument("--slices", type=int, default=512, help="slices along the view")
    parser.add_argument("--absorption", type=float, nargs=3, default=(0.5, 1.5, 3.0),
                        help="Beer-Lambert coefficients (r g b) per unit of thickness")
    parser.add_argument("--ior", type=float, default=1.33, help="index of refraction")
    args = parser.parse_args()
    mesh = args.mesh or default_mesh()
    if mesh is None:
        parser.error("no MESH given and no lion.off in build/Data/meshes of the source tree "
                     "nor in $SLICEMAP_TEST_DATA/meshes: pass a closed mesh")
    try:
        renderer, window, glass = effects.glass_scene(mesh, tuple(args.size), args.slices,
                                                      tuple(args.absorption), args.ior)
    except MeshError as error:
        sys.exit(f"refraction_lion.py: error: {error}")
    refraction = renderer.GetPass()
    refraction.ComputeVolumeOn()
    window.Render()
    effects.write_png(window, args.output)
    mass = vtkMassProperties()
    mass.SetInputData(glass.GetMapper().GetInput())
    mass.Update()
    print(f"{args.output}: {refraction.GetNumberOfRefractiveTriangles()} triangles, "
          f"slicemap volume {refraction.GetVolume():.6f}, vtkMassProperties {mass.GetVolume():.6f}")
    window.Finalize()


if __name__ == "__main__":
    main()
