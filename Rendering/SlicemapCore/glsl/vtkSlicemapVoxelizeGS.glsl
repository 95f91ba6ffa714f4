#version 330 core
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapVoxelizeGS.glsl: each triangle drawn as the bounding rectangle
// of the pixels it may cover, every vertex carrying the whole triangle
// (p0, p1, p2): the fragment shader decides coverage from the unsnapped
// vertices, which the rasterizer would snap (llvmpipe to 1/256 pixel).
// CONSERVATIVE: the pixels whose slightly dilated squares meet the
// triangle's bounding box, parallel and degenerate triangles included.
//VTK::Slicemap::Dec
layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;
in vec3 tilePosition[];
uniform vec2 tileSize;
#if CONSERVATIVE
uniform float eps; // dilation of the pixel squares, in pixels
#endif
flat out vec3 p0;
flat out vec3 p1;
flat out vec3 p2;
void main()
{
  vec3 a = tilePosition[0], b = tilePosition[1], c = tilePosition[2];
#if CONSERVATIVE
  // pixels x whose square [x - eps, x + 1 + eps] meets [min, max]
  vec2 first = max(ceil(min(min(a.xy, b.xy), c.xy) - 1.0 - eps), vec2(0.0));
  vec2 last = min(floor(max(max(a.xy, b.xy), c.xy) + eps), tileSize - 1.0);
#else
  if (cross(b - a, c - a).z == 0.0)
  {
    return; // parallel to the columns (or degenerate): no crossing
  }
  // the pixels whose centers (i + 0.5) lie in the triangle's bounding box;
  // most triangles of a dense mesh contain none and stop here
  vec2 first = max(ceil(min(min(a.xy, b.xy), c.xy) - 0.5), vec2(0.0));
  vec2 last = min(floor(max(max(a.xy, b.xy), c.xy) - 0.5), tileSize - 1.0);
#endif
  if (any(greaterThan(first, last)))
  {
    return;
  }
  vec2 lo = first, hi = last + 1.0;
  vec2 ndcLo = lo / tileSize * 2.0 - 1.0, ndcHi = hi / tileSize * 2.0 - 1.0;
  vec2 corners[4] = vec2[4](ndcLo, vec2(ndcHi.x, ndcLo.y), vec2(ndcLo.x, ndcHi.y), ndcHi);
  int count = 4;
#if CONSERVATIVE
  // A single row or column of pixels (most triangles of a dense mesh): one
  // thin triangle through its pixel centers and no others, instead of two.
  vec2 size = hi - lo;
  if (size.y == 1.0)
  {
    corners[0] = vec2(lo.x, lo.y + 0.25);
    corners[1] = vec2(lo.x + 2.0 * size.x, lo.y + 0.25);
    corners[2] = vec2(lo.x, lo.y + 0.75);
    count = 3;
  }
  else if (size.x == 1.0)
  {
    corners[0] = vec2(lo.x + 0.25, lo.y);
    corners[1] = vec2(lo.x + 0.25, lo.y + 2.0 * size.y);
    corners[2] = vec2(lo.x + 0.75, lo.y);
    count = 3;
  }
  if (count == 3)
  {
    for (int i = 0; i < 3; ++i)
    {
      corners[i] = corners[i] / tileSize * 2.0 - 1.0;
    }
  }
#endif
  for (int i = 0; i < count; ++i)
  {
    p0 = a;
    p1 = b;
    p2 = c;
    gl_Position = vec4(corners[i], 0.0, 1.0);
    EmitVertex();
  }
  EndPrimitive();
}
