vtk_module_add_module(Slicemap::CommonSlicemap
  NOWRAP_CLASSES
    vtkSlicemapGrid
    vtkSlicemapTileSink
  HEADERS
    vtkSlicemapModes.h)
