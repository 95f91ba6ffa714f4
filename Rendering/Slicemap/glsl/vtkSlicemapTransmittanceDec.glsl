// vtkSlicemapTransmittanceDec.glsl: transmittance shadows in VTK's polydata
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// fragment shader, put by vtkSlicemapTransmittancePass in place of VTK's
// Light::Dec tag (kept below, so that VTK's light declarations follow). In
// place of the Slicemap::Dec tag the pass puts its #defines and then
// vtkSlicemapCount.glsl:
// - SM_FILTER_RADIUS r: 0 reads the fragment's column; r > 0 a box of 2r - 1
//   columns a side around it, the end columns weighted by the fragment's
//   position (r = 1: bilinear between the 4 nearest columns);
// - SM_OPACITY_GROUPS: slicemaps a light, one an opacity group (1 to 4);
// - SM_EXTINCTION 1: Beer-Lambert along the length inside the casters (one
//   solid slicemap a light); 0: each blocker of group g lets 1 - smAlpha<g>
//   through;
// - SM_ADAPTIVE 1: each column's slices are fitted between its nearest and
//   farthest crossing, read from the light's range texture (the functions
//   below take it as one more argument, 'ranges').
// After this file the pass declares, for each shadowing light j, its
// uniforms smTransform<j>, ..., smMap<j>_<g> and smLight<j>(vc), which calls
// smTransmittance() with them.
//VTK::Light::Dec
//VTK::Slicemap::Dec
uniform int smSlices;
uniform int smResolution;
uniform float smBias;
uniform float smSigma;
uniform float smAlpha0;
#if SM_OPACITY_GROUPS > 1
uniform float smAlpha1;
#endif
#if SM_OPACITY_GROUPS > 2
uniform float smAlpha2;
#endif
#if SM_OPACITY_GROUPS > 3
uniform float smAlpha3;
#endif

#if SM_ADAPTIVE
#define SM_RANGES_PARAM , sampler2D ranges
#define SM_RANGES_ARG , ranges
#else
#define SM_RANGES_PARAM
#define SM_RANGES_ARG
#endif

float smAttenuate(float alpha, uint n)
{
  return n == 0u ? 1.0 : pow(max(1.0 - alpha, 0.0), float(n));
}

// One light's slicemap parameters (its uniforms): view coordinates to
// column space (x, y columns, z slices, after division by w), and the depth
// of its slices: sliceLength (orthographic) or invNear and invStep
// (perspective, see smFilledDepth); positionVC the light's position.
struct smLightMap
{
  mat4 transform;
  bool perspective;
  float sliceLength;
  float invNear;
  float invStep;
  vec3 positionVC;
};

// The transmittance of the light's column 'col' before the slice of the
// fragment at vc (z: its slice coordinate, w: its column-space w); maps 1 to
// 3 are read only when there are that many opacity groups (the pass repeats
// map0 otherwise).
float smColumn(ivec2 col, float z, vec4 vc, float w, smLightMap light,
  usampler2DArray map0, usampler2DArray map1, usampler2DArray map2, usampler2DArray map3
  SM_RANGES_PARAM)
{
  float t = 1.0;
  if (all(greaterThanEqual(col, ivec2(0))) && all(lessThan(col, ivec2(smResolution))))
  {
#if SM_ADAPTIVE
    // the column's slice k: the map's slice coordinates near + k * scale
    vec2 range = texelFetch(ranges, col, 0).xy;
    int slice = smFittedSliceBefore(range, z, smBias, smSlices);
    float near = range.x;
    float scale = -range.y > near ? (-range.y - near) / float(smSlices) : 0.0;
#else
    int slice = smSliceBefore(z, smBias, smSlices);
    float near = 0.0, scale = 1.0;
#endif
#if SM_EXTINCTION
    if (light.perspective)
    {
      float len = smFilledDepth(map0, col, slice, light.invNear - near * light.invStep,
        light.invStep * scale) * length(vc.xyz - light.positionVC) / w;
      t = exp(-smSigma * len);
    }
    else
    {
      t = exp(-smSigma * float(smCount(map0, col, slice)) * light.sliceLength * scale);
    }
#else
    t *= smAttenuate(smAlpha0, smCount(map0, col, slice));
#if SM_OPACITY_GROUPS > 1
    t *= smAttenuate(smAlpha1, smCount(map1, col, slice));
#endif
#if SM_OPACITY_GROUPS > 2
    t *= smAttenuate(smAlpha2, smCount(map2, col, slice));
#endif
#if SM_OPACITY_GROUPS > 3
    t *= smAttenuate(smAlpha3, smCount(map3, col, slice));
#endif
#endif
  }
  return t;
}

#if SM_FILTER_RADIUS == 0
#define SM_FILTER_FIRST 0
#define SM_FILTER_LAST 0
#define SM_FILTER_WIDTH 1
#else
#define SM_FILTER_FIRST (1 - SM_FILTER_RADIUS)
#define SM_FILTER_LAST SM_FILTER_RADIUS
#define SM_FILTER_WIDTH (2 * SM_FILTER_RADIUS - 1)
#endif

// The light's transmittance at the fragment vc (view coordinates), filtered
// over SM_FILTER_WIDTH^2 columns.
float smTransmittance(vec4 vc, smLightMap light,
  usampler2DArray map0, usampler2DArray map1, usampler2DArray map2, usampler2DArray map3
  SM_RANGES_PARAM)
{
  vec4 h = light.transform * vc;
  if (h.w <= 0.0) return 1.0;
  vec3 c = h.xyz / h.w;
#if SM_FILTER_RADIUS == 0
  ivec2 base = ivec2(floor(c.xy));
#else
  // a box moved smoothly with the fragment: the end columns weighted by the
  // fragment's fraction
  vec2 q = c.xy - 0.5;
  ivec2 base = ivec2(floor(q));
  vec2 fr = q - floor(q);
#endif
  float sum = 0.0;
  for (int dy = SM_FILTER_FIRST; dy <= SM_FILTER_LAST; ++dy)
  for (int dx = SM_FILTER_FIRST; dx <= SM_FILTER_LAST; ++dx)
  {
    ivec2 col = base + ivec2(dx, dy);
#if SM_FILTER_RADIUS == 0
    float weight = 1.0;
#else
    float wx = dx == SM_FILTER_FIRST ? 1.0 - fr.x : (dx == SM_FILTER_LAST ? fr.x : 1.0);
    float wy = dy == SM_FILTER_FIRST ? 1.0 - fr.y : (dy == SM_FILTER_LAST ? fr.y : 1.0);
    float weight = wx * wy;
#endif
    sum += weight * smColumn(col, c.z, vc, h.w, light, map0, map1, map2, map3 SM_RANGES_ARG);
  }
  return sum / float(SM_FILTER_WIDTH * SM_FILTER_WIDTH);
}
