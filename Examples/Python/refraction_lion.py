"""Refraction and absorption from a solid slicemap along the view: CGAL's lion
(or any closed mesh) as a coloured glass in front of a checkered wall.

    /usr/bin/python3 Examples/Python/refraction_lion.py [MESH.off] [-o lion.png]

Prints the volume the pass estimates from its slicemap next to
vtkMassProperties' (they agree on closed meshes; CGAL's lion has holes, so
its "volume" is only the parity solid's).
"""
import argparse
import os

from vtkmodules.vtkFiltersCore import vtkMassProperties

import slicemap  # noqa: F401  (loads the GL modules first)
from slicemap import effects


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.join(here, "..", "..", "build", "Data", "meshes", "lion.off")
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", nargs="?", default=default)
    parser.add_argument("-o", "--output", default="refraction-lion.png")
    parser.add_argument("--size", type=int, nargs=2, default=(800, 600))
    parser.add_argument("--slices", type=int, default=512)
    parser.add_argument("--absorption", type=float, nargs=3, default=(0.5, 1.5, 3.0),
                        help="Beer-Lambert coefficients (r g b) per unit of thickness")
    parser.add_argument("--ior", type=float, default=1.33, help="index of refraction")
    args = parser.parse_args()
    renderer, window, glass = effects.glass_scene(args.mesh, tuple(args.size), args.slices,
                                                  tuple(args.absorption), args.ior)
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
