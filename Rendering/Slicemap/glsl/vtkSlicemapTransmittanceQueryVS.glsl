#version 330 core
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapTransmittanceQueryVS.glsl: vtkSlicemapTransmittancePass's
// blocker counts, one query point a pixel of a width x height target (point
// i at pixel (i % width, i / width)), carrying its column-space position.
// Positions are relative to the casters' center, as the slicemaps' triangles.
in vec3 position;
uniform mat4 worldToColumn;
uniform int width;
uniform int height;
flat out vec3 column;
void main()
{
  vec4 h = worldToColumn * vec4(position, 1.0);
  column = h.w > 0.0 ? h.xyz / h.w : vec3(-1.0e6);
  vec2 pixel = vec2(float(gl_VertexID % width), float(gl_VertexID / width)) + 0.5;
  gl_Position = vec4(pixel / vec2(float(width), float(height)) * 2.0 - 1.0, 0.0, 1.0);
}
