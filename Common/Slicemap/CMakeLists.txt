vtk_module_add_module(Slicemap::CommonSlicemap
  NOWRAP_CLASSES
    vtkSlicemapGrid
  HEADERS
    vtkSlicemapModes.h)
