#version 330 core
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapRefractionSurfaceFS.glsl: the interpolated normal and the window
// depth of the surface the depth test keeps (the nearest or the farthest).
//VTK::Slicemap::Dec
in vec3 worldNormal;
out vec4 surface;
void main()
{
  surface = vec4(normalize(worldNormal), gl_FragCoord.z);
}
