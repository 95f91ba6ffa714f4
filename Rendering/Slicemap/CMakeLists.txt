find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(X11 REQUIRED)

vtk_module_add_module(Slicemap::RenderingSlicemap
  CLASSES
    vtkSlicemapEGLRenderWindow
    vtkSlicemapGPUVoxelizer
    vtkSlicemapOffscreenWindow
    vtkSlicemapRefractionPass
    vtkSlicemapTransmittancePass
  SOURCES
    vtkSlicemapRenderingInternals.cxx
  PRIVATE_HEADERS
    vtkSlicemapRenderingInternals.h)
vtk_module_link(Slicemap::RenderingSlicemap PRIVATE OpenGL::EGL X11::X11)
