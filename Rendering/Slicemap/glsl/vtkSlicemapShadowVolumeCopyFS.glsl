//VTK::System::Dec
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapShadowVolumeCopyFS.glsl: the shadowed scene, drawn in the
// pass's own framebuffer (it has the stencil the volumes count in), onto the
// renderer's viewport: color and depth, with VTK's full-screen-quad vertex
// shader.
in vec2 texCoord;
uniform sampler2D svColor;
uniform sampler2D svDepth;
//VTK::Output::Dec
void main()
{
  gl_FragData[0] = texture(svColor, texCoord);
  gl_FragDepth = texture(svDepth, texCoord).r;
}
