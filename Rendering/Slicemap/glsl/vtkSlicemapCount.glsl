// vtkSlicemapCount.glsl: reading slicemap columns in the render passes'
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// shaders (valid GLSL 1.50, VTK's polydata shaders, and 3.30). Slice s of a
// column is bit s % 32 of channel (s / 32) % 4 of layer s / 128.
uint smPopCount(uint x)
{
  x = x - ((x >> 1u) & 0x55555555u);
  x = (x & 0x33333333u) + ((x >> 2u) & 0x33333333u);
  x = (x + (x >> 4u)) & 0x0F0F0F0Fu;
  return (x * 0x01010101u) >> 24u;
}
// The slice before which a point at slice coordinate z counts the blockers
// of its column, 'bias' slices of the map before it: floor(z - bias), in the
// map's slices [0, slices].
int smSliceBefore(float z, float bias, int slices)
{
  return int(clamp(floor(z - bias), 0.0, float(slices)));
}
// The same in a fitted column, whose slices spread between its nearest and
// farthest crossing: 'range' is the range pass's (near, -far), in the map's
// slice coordinates (a column with one crossing: all or none; none crosses:
// (3e38, 3e38)).
int smFittedSliceBefore(vec2 range, float z, float bias, int slices)
{
  float near = range.x, far = -range.y, t = z - bias;
  if (!(far > near)) return t > near ? slices : 0;
  return int(clamp(floor((t - near) / (far - near) * float(slices)), 0.0, float(slices)));
}
// the words of layer 'layer' of the column 'col' (channel c: slices
// layer * 128 + c * 32 ..), their bits of slices at or past 'slice' cleared
uvec4 smLayerBefore(usampler2DArray map, ivec2 col, int layer, int slice)
{
  uvec4 t = texelFetch(map, ivec3(col, layer), 0);
  for (int c = 0; c < 4; ++c)
  {
    int left = slice - layer * 128 - c * 32; // the word's slices before 'slice'
    if (left <= 0) t[c] = 0u;
    else if (left < 32) t[c] &= (1u << uint(left)) - 1u;
  }
  return t;
}
// set bits of the column 'col' in slices [0, slice)
uint smCount(usampler2DArray map, ivec2 col, int slice)
{
  uint n = 0u;
  for (int layer = 0; layer * 128 < slice; ++layer)
  {
    uvec4 t = smLayerBefore(map, col, layer, slice);
    n += smPopCount(t.x) + smPopCount(t.y) + smPopCount(t.z) + smPopCount(t.w);
  }
  return n;
}
// depth (along the light's axis) of the set slices in [0, slice) of a
// perspective slicemap, whose slice coordinate s lies at depth
// 1 / (invNear - s * invStep)
float smFilledDepth(usampler2DArray map, ivec2 col, int slice, float invNear, float invStep)
{
  float depth = 0.0;
  for (int layer = 0; layer * 128 < slice; ++layer)
  {
    uvec4 t = smLayerBefore(map, col, layer, slice);
    for (int c = 0; c < 4; ++c)
    {
      int lo = layer * 128 + c * 32;
      for (uint w = t[c]; w != 0u; w &= w - 1u)
      {
        float k = float(lo + int(smPopCount((w & (~w + 1u)) - 1u)));
        depth += 1.0 / (invNear - (k + 1.0) * invStep) - 1.0 / (invNear - k * invStep);
      }
    }
  }
  return depth;
}
