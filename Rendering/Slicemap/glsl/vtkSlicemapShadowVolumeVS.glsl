#version 330 core
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapShadowVolumeVS.glsl: shadow volume faces (and the full-viewport
// quad that darkens shadowed receivers, with worldToClip the identity).
// Vertices are world points relative to the scene's center, or directions
// with w = 0 for the ends of volumes extruded to infinity.
in vec4 vertex;
uniform mat4 worldToClip;
void main()
{
  gl_Position = worldToClip * vertex;
}
