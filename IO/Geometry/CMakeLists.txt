vtk_module_add_module(Slicemap::IOSlicemapGeometry
  CLASSES
    vtkSlicemapOFFReader
  SOURCES
    vtkSlicemapOFFTokenizer.cxx
  PRIVATE_HEADERS
    vtkSlicemapOFFTokenizer.h)
