#version 330 core
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapRefractionSurfaceVS.glsl: the refraction pass's surface pass,
// the refractive actors' triangles with their points' normals (the
// geometry buffer's, world coordinates relative to its center) through the
// camera's projection.
//VTK::Slicemap::Dec
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 worldToClip;
out vec3 worldNormal;
void main()
{
  worldNormal = normal;
  gl_Position = worldToClip * vec4(position, 1.0);
}
