# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Transmittance shadows of a procedural tree (as in Eisemann & Decoret's Figure 1)
and of a grass patch: thousands of half-transparent leaf quads or blades whose
soft, layered shadows come from slicemaps built from the sun.

    /usr/bin/python3 Examples/Python/transmittance_tree.py [--leaves N] [-o tree.png] \
        [--grass grass.png]
"""

import argparse

import slicemap  # noqa: F401  (loads the GL modules first)
from slicemap import effects


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--leaves", type=int, default=4000)
    parser.add_argument("--blades", type=int, default=3000)
    parser.add_argument("-o", "--output", default="transmittance-tree.png")
    parser.add_argument("--grass", default="transmittance-grass.png")
    parser.add_argument("--size", type=int, nargs=2, default=(800, 600))
    args = parser.parse_args()
    for build, count, path in (
        (effects.tree_scene, args.leaves, args.output),
        (effects.grass_scene, args.blades, args.grass),
    ):
        renderer, window = build(tuple(args.size), count)
        print(effects.render_shadows_png(renderer, window, path))


if __name__ == "__main__":
    main()
