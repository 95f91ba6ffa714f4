// vtkSlicemapRefractionImpl.glsl: the refraction pass's composite (rfMode 0)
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
  vec3 f = rfWorld(vec2(col) + 0.5, float(first));
  // normal from the neighbours' front surfaces, 1 to 4 pixels away (the
  // slices quantize depth: the wider stencils smooth their steps)
  vec3 v = rfParallel != 0 ? rfViewDirection : normalize(f - rfEye);
  vec3 n = vec3(0.0);
  for (int k = 1; k <= 4; ++k)
  {
    vec3 dx = rfFront(col + ivec2(k, 0), limit, f) - rfFront(col - ivec2(k, 0), limit, f);
    vec3 dy = rfFront(col + ivec2(0, k), limit, f) - rfFront(col - ivec2(0, k), limit, f);
    vec3 nk = cross(dx, dy);
    if (dot(nk, nk) > 0.0) n += normalize(nk) * (dot(nk, v) > 0.0 ? -1.0 : 1.0);
  }
  n = dot(n, n) > 0.0 ? normalize(n) : -v;
  vec3 r = refract(v, n, rfEta);
  if (dot(r, r) == 0.0) r = reflect(v, n);
  vec4 exitClip = rfWorldToClip * vec4(f + r * thickness, 1.0);
  vec2 uv = clamp((exitClip.xy / exitClip.w) * 0.5 + 0.5, vec2(0.0), vec2(1.0));
  // the viewport's texture coordinates
  vec3 seen = texture(bgColor, uv).rgb * exp(-rfSigma * thickness);
  float f0 = (1.0 - rfEta) / (1.0 + rfEta);
  f0 *= f0;
  float fresnel = f0 + (1.0 - f0) * pow(1.0 - clamp(-dot(v, n), 0.0, 1.0), 5.0);
  gl_FragData[0] = vec4(mix(seen, rfSurface, fresnel), 1.0);
