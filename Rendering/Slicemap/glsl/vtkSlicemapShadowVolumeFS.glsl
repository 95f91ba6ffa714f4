#version 330 core
// vtkSlicemapShadowVolumeFS.glsl: the volumes only count in the stencil
// (color writes off); the darkening quad multiplies the receivers' color by
// shadowFactor through blending (destination times source color).
uniform float shadowFactor;
out vec4 color;
void main()
{
  color = vec4(shadowFactor, shadowFactor, shadowFactor, 1.0);
}
