#version 330 core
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
out vec4 result;
void main()
{
  ivec2 col = ivec2(floor(column.xy));
  if (any(lessThan(col, ivec2(0))) || any(greaterThanEqual(col, ivec2(smResolution))))
  {
    result = vec4(-1.0, -1.0, -1.0, -1.0);
    return;
  }
  int slice = int(clamp(floor(column.z - smBias), 0.0, float(smSlices)));
  result = vec4(float(smCount(map, col, slice)), float(col.x), float(col.y), float(slice));
}
