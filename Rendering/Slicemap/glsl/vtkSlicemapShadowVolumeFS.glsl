#version 330 core
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapShadowVolumeFS.glsl: the volumes only count in the stencil
// (color writes off); the darkening quad multiplies the receivers' color by
// shadowFactor through blending (destination times source color).
uniform float shadowFactor;
out vec4 color;
void main()
{
  color = vec4(shadowFactor, shadowFactor, shadowFactor, 1.0);
}
