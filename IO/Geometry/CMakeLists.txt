vtk_module_add_module(Slicemap::IOSlicemapGeometry
  CLASSES
    vtkSlicemapOFFReader)
