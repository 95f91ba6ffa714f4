vtk_module_add_module(Slicemap::FiltersSlicemapAuto
  CLASSES
    vtkSlicemapAutoVoxelizer)
