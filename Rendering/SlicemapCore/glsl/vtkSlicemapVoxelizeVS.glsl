#version 330 core
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapVoxelizeVS.glsl: column-space vertices (x, y pixels, z slices)
// moved to the tile; the geometry shader draws each triangle's pixel box.
in vec3 position;
uniform vec2 tileOrigin; // lower-left pixel of this tile
out vec3 tilePosition;
void main()
{
  tilePosition = vec3(position.xy - tileOrigin, position.z);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
