// vtkSlicemapRefractionImpl.glsl: the refraction pass's composite (rfMode 0)
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// and per-pixel volume (rfMode 1), body of main(): at the FSQ::Impl tag of
// VTK's full-screen-quad fragment shader, after vtkSlicemapRefractionDec.glsl.
  ivec2 col = ivec2(floor(gl_FragCoord.xy - rfOrigin));
  float depth = texture(bgDepth, texCoord).r;
  if (rfMode == 1)
  {
    float thickness, volume;
    rfRuns(col, rfSlices, thickness, volume);
    gl_FragData[0] = vec4(volume, thickness, 0.0, 1.0);
    return;
  }
  // filled slices whose centers lie in front of the opaque scene
  float sBg = ((depth * 2.0 - 1.0) - rfZn) / (rfZf - rfZn) * float(rfSlices);
  int limit = int(clamp(ceil(sBg - 0.5), 0.0, float(rfSlices)));
  int first = rfFirst(col, limit);
  vec4 background = texture(bgColor, texCoord);
  gl_FragDepth = depth;
  if (first < 0)
  {
    gl_FragData[0] = background;
    return;
  }
  float thickness, volume;
  rfRuns(col, limit, thickness, volume);
  // enter at the front surface (the surface pass's depth and interpolated
  // normal; the first filled slice where it has none)
  vec2 pixel = vec2(col) + 0.5;
  vec4 front = texelFetch(rfFrontSurface, col, 0);
  vec3 f = front.w < 1.0 ? rfWorldAtDepth(pixel, front.w * 2.0 - 1.0)
                         : rfWorld(pixel, float(first));
  vec3 v = rfParallel != 0 ? rfViewDirection : normalize(f - rfEye);
  vec3 n = front.w < 1.0 ? normalize(front.xyz) : -v;
  n = dot(n, v) > 0.0 ? -n : n; // against the view ray, whatever the winding
  vec3 r = refract(v, n, rfEta);
  if (dot(r, r) == 0.0) r = reflect(v, n);
  // leave at the back surface where the ray has run the slicemap's thickness,
  // refracted out (reflected inside past the critical angle)
  vec3 x = f + r * thickness;
  ivec2 exitCol = ivec2(clamp(floor(rfPixel(x)), vec2(0.0), rfSize - 1.0));
  vec4 back = texelFetch(rfBackSurface, exitCol, 0);
  vec3 exitDir = r;
  if (back.w > 0.0)
  {
    vec3 m = normalize(back.xyz);
    m = dot(m, r) > 0.0 ? -m : m; // against the ray
    exitDir = refract(r, m, 1.0 / rfEta);
    if (dot(exitDir, exitDir) == 0.0) exitDir = reflect(r, m);
  }
  // the background where the outgoing ray has run as far as the opaque
  // scene behind the exit point
  vec2 exitUV = (vec2(exitCol) + 0.5) / rfSize;
  vec3 behind = rfWorldAtDepth(vec2(exitCol) + 0.5, texture(bgDepth, exitUV).r * 2.0 - 1.0);
  vec2 uv = clamp(rfPixel(x + exitDir * length(behind - x)) / rfSize, vec2(0.0), vec2(1.0));
  vec3 seen = texture(bgColor, uv).rgb * exp(-rfSigma * thickness);
  float f0 = (1.0 - rfEta) / (1.0 + rfEta);
  f0 *= f0;
  float fresnel = f0 + (1.0 - f0) * pow(1.0 - clamp(-dot(v, n), 0.0, 1.0), 5.0);
  gl_FragData[0] = vec4(mix(seen, rfSurface, fresnel), 1.0);
