#version 330 core
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapTransmittanceQueryFS.glsl: vtkSlicemapTransmittancePass's
// blocker counts. Each query point's pixel gets (blockers in one slicemap,
// column x, column y, slice), the count by the shading's own smCount(), or
// -1 everywhere when the point is off the map. vtkSlicemapCount.glsl goes in
// place of the tag below.
//VTK::Slicemap::Dec
flat in vec3 column;
uniform usampler2DArray map;
uniform int smSlices;
uniform int smResolution;
uniform float smBias;
uniform int fitted;        // 1: the map's columns are fitted to their ranges
uniform sampler2D ranges;  // then each column's (near, -far)
out vec4 result;
void main()
{
  ivec2 col = ivec2(floor(column.xy));
  if (any(lessThan(col, ivec2(0))) || any(greaterThanEqual(col, ivec2(smResolution))))
  {
    result = vec4(-1.0, -1.0, -1.0, -1.0);
    return;
  }
  int slice = fitted != 0
    ? smFittedSliceBefore(texelFetch(ranges, col, 0).xy, column.z, smBias, smSlices)
    : smSliceBefore(column.z, smBias, smSlices);
  result = vec4(float(smCount(map, col, slice)), float(col.x), float(col.y), float(slice));
}
