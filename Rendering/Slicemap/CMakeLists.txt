# The passes' own shaders (slicemap_encode_shaders: Rendering/SlicemapCore);
# they bake with the core's voxelizing shaders (vtkSlicemapRendering::Bake).
slicemap_encode_shaders(slicemap_shader_sources slicemap_shader_headers
  glsl/vtkSlicemapBakeVS.glsl
  glsl/vtkSlicemapCount.glsl
  glsl/vtkSlicemapRefractionDec.glsl
  glsl/vtkSlicemapRefractionImpl.glsl
  glsl/vtkSlicemapRefractionSurfaceFS.glsl
  glsl/vtkSlicemapRefractionSurfaceVS.glsl
  glsl/vtkSlicemapShadowVolumeCopyFS.glsl
  glsl/vtkSlicemapShadowVolumeFS.glsl
  glsl/vtkSlicemapShadowVolumeVS.glsl
  glsl/vtkSlicemapTransmittanceDec.glsl
  glsl/vtkSlicemapTransmittanceImpl.glsl
  glsl/vtkSlicemapTransmittanceQueryFS.glsl
  glsl/vtkSlicemapTransmittanceQueryVS.glsl)

vtk_module_add_module(Slicemap::RenderingSlicemap
  CLASSES
    vtkSlicemapRefractionPass
    vtkSlicemapShadowVolumePass
    vtkSlicemapTransmittancePass
  SOURCES
    vtkSlicemapDelegateFramebuffer.cxx
    vtkSlicemapGeometryBuffer.cxx
    vtkSlicemapLightSpace.cxx
    vtkSlicemapRenderingInternals.cxx
    vtkSlicemapShadowVolumes.cxx
    vtkSlicemapTransmittanceQuery.cxx
    ${slicemap_shader_sources}
  PRIVATE_HEADERS
    vtkSlicemapDelegateFramebuffer.h
    vtkSlicemapGeometryBuffer.h
    vtkSlicemapLightSpace.h
    vtkSlicemapRenderingInternals.h
    vtkSlicemapShadowVolumes.h
    vtkSlicemapTransmittanceQuery.h
    ${slicemap_shader_headers})
