// vtkSlicemapRefractionDec.glsl: the refraction pass's composite (rfMode 0)
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// and per-pixel volume (rfMode 1) over the viewport, declarations: at
// the FSQ::Decl tag of VTK's full-screen-quad fragment shader, after
// vtkSlicemapCount.glsl (smPopCount).
uniform sampler2D bgColor;
uniform sampler2D bgDepth;
uniform usampler2DArray slicemap;
uniform sampler2D rfFrontSurface; // nearest surface: unit normal, window depth (1: none)
uniform sampler2D rfBackSurface;  // farthest surface: unit normal, window depth (0: none)
uniform int rfMode;
uniform int rfSlices;
uniform vec2 rfSize;
uniform vec2 rfOrigin;
uniform float rfZn;
uniform float rfZf;
uniform mat4 rfClipToWorld;
uniform mat4 rfWorldToClip;
uniform vec3 rfEye;
uniform vec3 rfViewDirection;
uniform int rfParallel;
uniform float rfEta;
uniform vec3 rfSigma;
uniform vec3 rfSurface;
uniform float rfPixelArea;

// world point of a viewport position (pixels) at normalized device depth z
vec3 rfWorldAtDepth(vec2 pixel, float z)
{
  vec4 h = rfClipToWorld * vec4(pixel / rfSize * 2.0 - 1.0, z, 1.0);
  return h.xyz / h.w;
}

// world point of column pixel (pixel center) at slice coordinate s
vec3 rfWorld(vec2 pixel, float s)
{
  return rfWorldAtDepth(pixel, rfZn + (rfZf - rfZn) * s / float(rfSlices));
}

// the viewport position (pixels) of a world point
vec2 rfPixel(vec3 x)
{
  vec4 h = rfWorldToClip * vec4(x, 1.0);
  return (h.xy / h.w * 0.5 + 0.5) * rfSize;
}

// first filled slice below 'limit', or -1
int rfFirst(ivec2 col, int limit)
{
  for (int layer = 0; layer * 128 < limit; ++layer)
  {
    uvec4 t = texelFetch(slicemap, ivec3(col, layer), 0);
    for (int c = 0; c < 4; ++c)
    {
      int lo = layer * 128 + c * 32;
      if (lo >= limit) return -1;
      uint w = t[c];
      if (limit - lo < 32) w &= (1u << uint(limit - lo)) - 1u;
      if (w != 0u) return lo + int(smPopCount((w & (~w + 1u)) - 1u));
    }
  }
  return -1;
}

float rfDepth(vec3 x)
{
  return dot(x - rfEye, rfViewDirection);
}

// thickness along the pixel's ray and volume of the filled slices below
// 'limit': runs of filled slices, each from its first slice to past its last
void rfRuns(ivec2 col, int limit, out float thickness, out float volume)
{
  vec2 pixel = vec2(col) + 0.5;
  thickness = 0.0;
  volume = 0.0;
  int start = -1;
  for (int k0 = 0; k0 < limit; k0 += 32)
  {
    uvec4 t = texelFetch(slicemap, ivec3(col, k0 / 128), 0);
    uint w = t[(k0 / 32) % 4];
    int n = min(32, limit - k0);
    if (n < 32) w &= (1u << uint(n)) - 1u;
    if ((w == 0u && start < 0) || (w == 0xFFFFFFFFu && start >= 0)) continue;
    for (int b = 0; b < n; ++b)
    {
      bool filled = ((w >> uint(b)) & 1u) != 0u;
      if (filled && start < 0)
      {
        start = k0 + b;
      }
      else if (!filled && start >= 0)
      {
        vec3 a = rfWorld(pixel, float(start)), e = rfWorld(pixel, float(k0 + b));
        thickness += length(e - a);
        float da = rfDepth(a), de = rfDepth(e);
        volume += rfParallel != 0 ? rfPixelArea * (de - da)
                                  : rfPixelArea * (de * de * de - da * da * da) / 3.0;
        start = -1;
      }
    }
  }
  if (start >= 0)
  {
    vec3 a = rfWorld(pixel, float(start)), e = rfWorld(pixel, float(limit));
    thickness += length(e - a);
    float da = rfDepth(a), de = rfDepth(e);
    volume += rfParallel != 0 ? rfPixelArea * (de - da)
                              : rfPixelArea * (de * de * de - da * da * da) / 3.0;
  }
}
