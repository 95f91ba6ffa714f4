#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Shadow volumes culled and clamped with the receivers' slicemap
(vtkSlicemapShadowVolumePass, CC shadow volumes) against the same volumes
without culling or clamping, against VTK's vtkShadowMapPass and against no
shadows, on one scene, in one run.

The scene (slicemap.forest): --rows x --rows closed trees (a cone on a
cylinder, 60 triangles each) on a ground patch, and --balloons balloons
(closed spheres, casting only) spread over twice the patch's width, one
directional sun. Two timings: a still sun (the receivers' slicemap is built
once and kept) and a sun turning by a degree a frame (rebuilt every frame).
Prints a Markdown table: median seconds a frame (Render() until glFinish)
over --frames frames after a warm-up frame, ratios to the plain volumes and
to vtkShadowMapPass, and for the volumes the GL query counts of the still
frame: samples that passed the depth test (GL_SAMPLES_PASSED) and fragment
shader invocations (GL_ARB_pipeline_statistics_query), triangles drawn,
casters culled and volumes that start at the receivers.

Then the agreement with vtkShadowMapPass on the forest without balloons
(every prop casts and receives there, as vtkShadowMapPass has it), among
the sunlit pixels (those the sun brightens by more than 30, sum of RGB
0-765: elsewhere a shadow map has no light to take away, while the volumes
darken a tree's own far side too): a pixel is shadowed when it is darker
than the unshadowed image by more than 6; the fraction of sunlit pixels
shadowed in one image only, and that fraction among the sunlit pixels
shadowed in either; and the pixels that differ between culled/clamped and
plain volumes.

    PYTHONPATH=build/lib/python3.11/dist-packages xvfb-run -a /usr/bin/python3 \\
        Testing/Benchmarks/benchmark_shadow_volumes.py
"""

import argparse
import math
import os
import platform
import statistics
import time

import numpy

from slicemap import effects, forest

MODES = (
    ("volumes, culled + clamped", dict(shadows="volumes", culling=True, clamping=True)),
    ("volumes, culled", dict(shadows="volumes", culling=True, clamping=False)),
    ("volumes, clamped", dict(shadows="volumes", culling=False, clamping=True)),
    ("volumes, plain (to infinity)", dict(shadows="volumes", culling=False, clamping=False)),
    ("vtkShadowMapPass (2048²)", dict(shadows="map")),
    ("no shadows", dict(shadows="none")),
)


def frame(window):
    start = time.perf_counter()
    window.Render()
    window.WaitForCompletion()
    return time.perf_counter() - start


def timings(args, options, turn):
    renderer, window = forest.forest_scene(
        size=args.size, rows=args.rows, balloons=args.balloons, **options
    )
    sun = renderer.GetLights().GetItemAsObject(0)
    frame(window)  # warm-up: shaders, meshes, the receivers' slicemap
    seconds = []
    for f in range(args.frames):
        if turn:
            a = math.radians(f + 1)
            x, y, z = -1.0, -0.6, 1.1
            sun.SetPosition(x * math.cos(a) - y * math.sin(a), x * math.sin(a) + y * math.cos(a), z)
        seconds.append(frame(window))
    counts = None
    p = renderer.GetPass()
    if options["shadows"] == "volumes" and not turn:
        counts = (
            p.GetShadowVolumeSamples(),
            p.GetShadowVolumeFragments(),
            p.GetNumberOfShadowVolumeTriangles(),
            p.GetNumberOfCasters(),
            p.GetNumberOfCulledCasters(),
            p.GetNumberOfNearClampedCasters(),
        )
    window.Finalize()
    return statistics.median(seconds), counts


def image(args, sun=1.0, **options):
    renderer, window = forest.forest_scene(size=args.size, rows=args.rows, balloons=0, **options)
    renderer.GetLights().GetItemAsObject(0).SetIntensity(sun)
    window.Render()
    out = forest.pixels(window).astype(numpy.int32)
    window.Finalize()
    return out


def agreement(args):
    lit = image(args, shadows="none")
    dark = image(args, shadows="none", sun=0.0)
    cc = image(args, shadows="volumes")
    plain = image(args, shadows="volumes", culling=False, clamping=False)
    shadow_map = image(args, shadows="map")
    darker = lambda img: (lit - img).sum(axis=1) > 6  # noqa: E731
    # where the sun lights the surface: elsewhere a shadow map has nothing to take
    sunlit = (lit - dark).sum(axis=1) > 30
    sv, sm = darker(cc) & sunlit, darker(shadow_map) & sunlit
    disagree = numpy.count_nonzero(sv ^ sm)
    differing = numpy.count_nonzero((cc != plain).any(axis=1))
    return (
        disagree / max(numpy.count_nonzero(sunlit), 1),
        disagree / max(numpy.count_nonzero(sv | sm), 1),
        differing,
        sv.size,
    )


def picture(args, path):
    renderer, window = forest.forest_scene(size=(960, 600), rows=args.rows, balloons=args.balloons)
    window.Render()
    effects.write_png(window, path)
    window.Finalize()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=20, help="trees per side (default 20: 400)")
    parser.add_argument("--balloons", type=int, default=100)
    parser.add_argument("--frames", type=int, default=5)
    # square: VTK 9.1's vtkShadowMapPass misplaces shadows in a window that is not
    parser.add_argument("--size", type=int, nargs=2, default=(700, 700))
    parser.add_argument("--picture", help="also write the culled, clamped forest to this PNG")
    args = parser.parse_args()
    if args.picture:
        picture(args, args.picture)
    load = os.getloadavg()[0]
    results = []
    for name, options in MODES:
        still, counts = timings(args, options, turn=False)
        moving, _ = timings(args, options, turn=True)
        results.append((name, still, moving, counts))
    plain = next(r for r in results if r[0].startswith("volumes, plain"))
    smap = next(r for r in results if r[0].startswith("vtkShadowMapPass"))
    print(
        f"{args.rows * args.rows} trees, {args.balloons} balloons, {args.size[0]}x{args.size[1]},"
        f" median of {args.frames} frames; {platform.node()}, Mesa llvmpipe, "
        f"{os.cpu_count()} shared cores, load average {load:.1f} at the start\n"
    )
    print(
        "| method | s/frame, still sun | s/frame, turning sun | still: x plain volumes | "
        "still: x shadow map | samples passed | fragment shader invocations | "
        "volume triangles | culled / casters | volumes from receivers |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, still, moving, counts in results:
        extra = "| | | | |"
        if counts:
            samples, fragments, triangles, casters, culled, near = counts
            extra = (
                f"| {samples:,} | {fragments:,} | {triangles:,} | {culled} / {casters} | {near} |"
            )
        print(
            f"| {name} | {still:.3f} | {moving:.3f} | {still / plain[1]:.2f} | "
            f"{still / smap[1]:.2f} {extra}"
        )
    all_pixels, shadowed, differing, total = agreement(args)
    print(
        f"\nAgainst vtkShadowMapPass ({args.rows * args.rows} trees, no balloons): "
        f"{100 * all_pixels:.2f}% of the sunlit pixels, {100 * shadowed:.1f}% of those "
        f"shadowed in either image, are shadowed in one only. Culled + clamped vs plain "
        f"volumes: {differing} of {total} pixels differ."
    )


if __name__ == "__main__":
    main()
