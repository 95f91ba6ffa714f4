# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Transmittance shadows of hair (the paper's other example): a head with a few
thousand strands, each a vtkPolyData polyline that the transmittance pass casts
as a thin ribbon facing the sun (LineWidth), so that the strands shadow each
other, the head and the ground.

    /usr/bin/python3 Examples/Python/transmittance_hair.py [--strands N] [-o hair.png]
"""

import argparse

import slicemap  # noqa: F401  (loads the GL modules first)
from slicemap import effects


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--strands", type=int, default=4000)
    parser.add_argument(
        "--width",
        type=float,
        default=0.004,
        help="the ribbons' width in world units (the head's radius is 0.5)",
    )
    parser.add_argument("-o", "--output", default="transmittance-hair.png")
    parser.add_argument("--size", type=int, nargs=2, default=(800, 600))
    args = parser.parse_args()
    renderer, window = effects.hair_scene(tuple(args.size), args.strands, width=args.width)
    print(effects.render_shadows_png(renderer, window, args.output))


if __name__ == "__main__":
    main()
