vtk_module_add_module(Slicemap::CommonSlicemap
  NOWRAP_CLASSES
    vtkSlicemapBoundaryWinding
    vtkSlicemapGrid
    vtkSlicemapTileSink
  HEADERS
    vtkSlicemapModes.h)
