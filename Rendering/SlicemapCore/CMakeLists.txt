find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(X11 REQUIRED)

# Shaders are GLSL files, turned into C strings at build time as VTK does for
# its own (glsl/vtkSlicemapX.glsl -> const char* vtkSlicemapX in vtkSlicemapX.h).
# The render passes' module (Rendering/Slicemap) encodes its own shaders with
# this function too: it depends on this module, so it is configured after it.
function (slicemap_encode_shaders sources_var headers_var)
  set(sources)
  set(headers)
  foreach (shader_file IN LISTS ARGN)
    vtk_encode_string(
      INPUT         "${shader_file}"
      HEADER_OUTPUT shader_header
      SOURCE_OUTPUT shader_source)
    list(APPEND sources "${shader_source}")
    list(APPEND headers "${shader_header}")
  endforeach ()
  set("${sources_var}" "${sources}" PARENT_SCOPE)
  set("${headers_var}" "${headers}" PARENT_SCOPE)
endfunction ()

slicemap_encode_shaders(slicemap_shader_sources slicemap_shader_headers
  glsl/vtkSlicemapVoxelizeFS.glsl
  glsl/vtkSlicemapVoxelizeGS.glsl
  glsl/vtkSlicemapVoxelizeVS.glsl)

vtk_module_add_module(Slicemap::RenderingSlicemapCore
  CLASSES
    vtkSlicemapEGLRenderWindow
    vtkSlicemapGPUVoxelizer
    vtkSlicemapHeadlessFactory
    vtkSlicemapOffscreenWindow
  SOURCES
    vtkSlicemapRenderTarget.cxx
    vtkSlicemapShaders.cxx
    vtkSlicemapWinding.cxx
    ${slicemap_shader_sources}
  PRIVATE_HEADERS
    vtkSlicemapRenderTarget.h
    vtkSlicemapShaders.h
    vtkSlicemapWinding.h
    ${slicemap_shader_headers})
vtk_module_link(Slicemap::RenderingSlicemapCore PRIVATE OpenGL::EGL X11::X11)
