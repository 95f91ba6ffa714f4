find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(X11 REQUIRED)

# Shaders are GLSL files, turned into C strings at build time as VTK does for
# its own (glsl/vtkSlicemapX.glsl -> const char* vtkSlicemapX in vtkSlicemapX.h).
set(slicemap_shader_files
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
  glsl/vtkSlicemapTransmittanceQueryVS.glsl
  glsl/vtkSlicemapVoxelizeFS.glsl
  glsl/vtkSlicemapVoxelizeGS.glsl
  glsl/vtkSlicemapVoxelizeVS.glsl)
set(slicemap_shader_sources)
set(slicemap_shader_headers)
foreach (shader_file IN LISTS slicemap_shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    HEADER_OUTPUT shader_header
    SOURCE_OUTPUT shader_source)
  list(APPEND slicemap_shader_sources "${shader_source}")
  list(APPEND slicemap_shader_headers "${shader_header}")
endforeach ()

vtk_module_add_module(Slicemap::RenderingSlicemap
  CLASSES
    vtkSlicemapEGLRenderWindow
    vtkSlicemapGPUVoxelizer
    vtkSlicemapHeadlessFactory
    vtkSlicemapOffscreenWindow
    vtkSlicemapRefractionPass
    vtkSlicemapShadowVolumePass
    vtkSlicemapTransmittancePass
  SOURCES
    vtkSlicemapDelegateFramebuffer.cxx
    vtkSlicemapRenderTarget.cxx
    vtkSlicemapRenderingInternals.cxx
    vtkSlicemapShadowVolumes.cxx
    vtkSlicemapWinding.cxx
    ${slicemap_shader_sources}
  PRIVATE_HEADERS
    vtkSlicemapDelegateFramebuffer.h
    vtkSlicemapRenderTarget.h
    vtkSlicemapRenderingInternals.h
    vtkSlicemapShadowVolumes.h
    vtkSlicemapWinding.h
    ${slicemap_shader_headers})
vtk_module_link(Slicemap::RenderingSlicemap PRIVATE OpenGL::EGL X11::X11)
