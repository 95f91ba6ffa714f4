#version 330 core
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapBakeVS.glsl: the render passes' slicemaps. Column space from
// world coordinates relative to the geometry's center (the triangles are
// uploaded re-centred, in float); then the core's geometry and fragment
// shaders voxelize as they do for the filters.
in vec3 position;
uniform mat4 worldToColumn;
out vec3 tilePosition;
void main()
{
  vec4 h = worldToColumn * vec4(position, 1.0);
  // behind a positional light: off the map, so its triangles are culled
  tilePosition = h.w > 0.0 ? h.xyz / h.w : vec3(-1.0e6, -1.0e6, -1.0e6);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
