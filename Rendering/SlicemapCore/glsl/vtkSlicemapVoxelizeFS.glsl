#version 330 core
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapVoxelizeFS.glsl: each fragment writes a 1024-bit mask of its
// column, slices 128 t .. 128 t + 127 to output t; the framebuffer's logic op
// (OR for surface, XOR for solid) combines the masks of all its fragments.
// Variants, 0 or 1 each (#defined by the C++ in place of the tag below):
// - CONSERVATIVE: a voxel is set when the triangle touches its closed box:
//   the triangle is clipped to the pixel's prism in 3D (Liang-Barsky on the
//   edges, z carried along) and every slice between the clipped polygon's
//   lowest and highest point is set. 'eps' (pixels and slices) dilates the
//   box so that float rounding never loses a touching triangle.
// - otherwise coverage as the CGAL reference decides it: edge functions from
//   the unsnapped vertices, each edge evaluated in one canonical direction so
//   that neighbours agree bit for bit, points on an edge moved symbolically
//   by (e, e^2); the depth is the triangle's plane at the pixel center.
//   ADAPTIVE: each column's slices spread between its own near and far
//   depth, read from the columnRanges texture ((near, -far) with
//   FAR_NEGATED defined: the RANGES target as it is). RANGES: no masks; writes
//   (depth, -depth), blended with GL_MIN into each column's depth range.
//   NONZERO (solid, fill rule nonzero): no masks; each fragment appends its
//   signed crossing (pixel, first slice whose center lies beyond it, the
//   triangle's orientation in the pixel plane) to the 'Crossings' buffer,
//   whose columns the C++ sums into winding numbers (same coverage and slice
//   as the XOR pass, so parity and nonzero share every tie rule).
//VTK::Slicemap::Dec
#if NONZERO
#extension GL_ARB_shader_storage_buffer_object : require
#endif
flat in vec3 p0;
flat in vec3 p1;
flat in vec3 p2;

#if RANGES
layout(location = 0) out vec2 range;
#elif NONZERO
uniform float sliceShift; // 0: all the slices in one draw
uniform int passSlices;   // the column's slices
uniform int capacity;     // crossings the buffer holds; the count goes on past it
layout(std430, binding = 0) buffer Crossings
{
  uint crossingCount;
  uint unused;
  uvec2 crossing[]; // (x | y << 16 in the tile, first slice << 1 | counter-clockwise)
};
#else
uniform float sliceShift; // first slice of this pass
uniform int passSlices;
layout(location = 0) out uvec4 mask0;
layout(location = 1) out uvec4 mask1;
layout(location = 2) out uvec4 mask2;
layout(location = 3) out uvec4 mask3;
layout(location = 4) out uvec4 mask4;
layout(location = 5) out uvec4 mask5;
layout(location = 6) out uvec4 mask6;
layout(location = 7) out uvec4 mask7;

// bits first .. last (inclusive) of the word holding slices lo .. lo + 31
uint rangeWord(int first, int last, int lo)
{
  int a = max(first - lo, 0);
  int b = min(last - lo, 31);
  if (a > b) return 0u;
  uint upTo = (b == 31) ? 0xFFFFFFFFu : ((1u << uint(b + 1)) - 1u);
  return upTo & (0xFFFFFFFFu << uint(a));
}

uvec4 target(int first, int last, int t)
{
  int lo = t * 128;
  return uvec4(rangeWord(first, last, lo), rangeWord(first, last, lo + 32),
    rangeWord(first, last, lo + 64), rangeWord(first, last, lo + 96));
}

// set slices first .. last of this pass
void writeMasks(int first, int last)
{
  mask0 = target(first, last, 0);
  mask1 = target(first, last, 1);
  mask2 = target(first, last, 2);
  mask3 = target(first, last, 3);
  mask4 = target(first, last, 4);
  mask5 = target(first, last, 5);
  mask6 = target(first, last, 6);
  mask7 = target(first, last, 7);
}
#endif

#if CONSERVATIVE
uniform float eps;

float zmin;
float zmax;

// The part of edge a-b inside the square lo-hi (Liang-Barsky) widens [zmin, zmax].
void clipEdge(vec3 a, vec3 b, vec2 lo, vec2 hi)
{
  vec3 d = b - a;
  float t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 2; ++k)
  {
    if (d[k] == 0.0)
    {
      if (a[k] < lo[k] || a[k] > hi[k]) return;
    }
    else
    {
      float ta = (lo[k] - a[k]) / d[k];
      float tb = (hi[k] - a[k]) / d[k];
      t0 = max(t0, min(ta, tb));
      t1 = min(t1, max(ta, tb));
    }
  }
  if (t0 > t1) return;
  float za = a.z + t0 * d.z, zb = a.z + t1 * d.z;
  zmin = min(zmin, min(za, zb));
  zmax = max(zmax, max(za, zb));
}

float edgeFunction(vec2 a, vec2 b, vec2 p)
{
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// A square corner inside the projected triangle widens [zmin, zmax] by the
// plane's depth there (clamped to the triangle's depth range).
void corner(vec2 p, vec3 n, float lowest, float highest)
{
  float w0 = edgeFunction(p0.xy, p1.xy, p);
  float w1 = edgeFunction(p1.xy, p2.xy, p);
  float w2 = edgeFunction(p2.xy, p0.xy, p);
  bool inside = (w0 >= 0.0 && w1 >= 0.0 && w2 >= 0.0) || (w0 <= 0.0 && w1 <= 0.0 && w2 <= 0.0);
  if (!inside || n.z == 0.0) return;
  vec2 d = p - p0.xy;
  float z = clamp(p0.z - (n.x * d.x + n.y * d.y) / n.z, lowest, highest);
  zmin = min(zmin, z);
  zmax = max(zmax, z);
}

void main()
{
  vec2 lo = floor(gl_FragCoord.xy) - eps;
  vec2 hi = floor(gl_FragCoord.xy) + 1.0 + eps;
  // the triangle meets the prism over the square in a convex polygon whose
  // vertices are edge points inside the square or square corners inside it
  zmin = 3.0e38;
  zmax = -3.0e38;
  clipEdge(p0, p1, lo, hi);
  clipEdge(p1, p2, lo, hi);
  clipEdge(p2, p0, lo, hi);
  vec3 n = cross(p1 - p0, p2 - p0);
  float lowest = min(min(p0.z, p1.z), p2.z), highest = max(max(p0.z, p1.z), p2.z);
  corner(lo, n, lowest, highest);
  corner(vec2(hi.x, lo.y), n, lowest, highest);
  corner(vec2(lo.x, hi.y), n, lowest, highest);
  corner(hi, n, lowest, highest);
  if (zmin > zmax)
  {
    discard;
  }
  // slices k whose closed [k - eps, k + 1 + eps] meets [zmin, zmax]
  float f = max(ceil(zmin - sliceShift - 1.0 - eps), 0.0);
  float l = min(floor(zmax - sliceShift + eps), float(passSlices - 1));
  if (f > l)
  {
    discard;
  }
  writeMasks(int(f), int(l));
}

#else // surface, solid, adaptive and depth ranges
#if !RANGES
uniform int solid;
#endif
#if ADAPTIVE
uniform sampler2D columnRanges; // near, far of each pixel of the tile (column space)
uniform float totalSlices;
#endif

// Side of the point on the edge from 'from' to 'to': +1 or -1, never 0.
// The value is computed along the edge's canonical (lexicographic) direction,
// so the two triangles sharing an edge get exactly opposite answers.
float side(vec2 from, vec2 to, vec2 p)
{
  bool flip = to.x < from.x || (to.x == from.x && to.y < from.y);
  vec2 a = flip ? to : from;
  vec2 b = flip ? from : to;
  vec2 e = b - a;
  float s = e.x * (p.y - a.y) - e.y * (p.x - a.x);
  if (s == 0.0)
  {
    s = (e.y != 0.0) ? -e.y : e.x; // the point moved by (eps, eps^2)
  }
  return flip ? -sign(s) : sign(s);
}

void main()
{
  vec2 p = gl_FragCoord.xy; // the column through this pixel center
  float s0 = side(p0.xy, p1.xy, p);
  float s1 = side(p1.xy, p2.xy, p);
  float s2 = side(p2.xy, p0.xy, p);
  if (s0 == 0.0 || s0 != s1 || s1 != s2)
  {
    discard;
  }
  vec3 n = cross(p1 - p0, p2 - p0);
  vec2 d = p - p0.xy;
  float depth = p0.z - (n.x * d.x + n.y * d.y) / n.z;
#if RANGES
  range = vec2(depth, -depth);
#else
#if ADAPTIVE
  // slice k of this column covers near + [k, k + 1) * (far - near) / totalSlices;
  // every crossing lies in [near, far], the far one in the last slice
  vec2 r = texelFetch(columnRanges, ivec2(gl_FragCoord.xy), 0).xy;
#ifdef FAR_NEGATED
  r.y = -r.y; // the range pass's own target, (near, -far), read on the GPU
#endif
  float len = r.y - r.x;
  float g = len > 0.0 ? (depth - r.x) / len * totalSlices : 0.0;
  float f = ((solid != 0) ? floor(g + 0.5) : clamp(floor(g), 0.0, totalSlices - 1.0)) - sliceShift;
#else
  float sliceCoord = depth - sliceShift;
  // surface: the slice containing the crossing, [k, k+1);
  // solid: the first slice whose center k + 0.5 lies beyond the crossing.
  float f = (solid != 0) ? floor(sliceCoord + 0.5) : floor(sliceCoord);
#endif
  if (f >= float(passSlices) || (solid == 0 && f < 0.0))
  {
    discard;
  }
  int first = int(max(f, 0.0));
#if NONZERO
  uint i = atomicAdd(crossingCount, 1u);
  if (i < uint(capacity))
  {
    uvec2 pixel = uvec2(gl_FragCoord.xy);
    crossing[i] = uvec2(pixel.x | (pixel.y << 16), (uint(first) << 1) | (s0 > 0.0 ? 1u : 0u));
  }
#else
  // surface: the one slice; solid: every slice from 'first' on
  writeMasks(first, solid != 0 ? 0x7FFFFFFF : first);
#endif
#endif
}
#endif
