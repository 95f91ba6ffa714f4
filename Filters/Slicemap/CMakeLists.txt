vtk_module_add_module(Slicemap::FiltersSlicemap
  CLASSES
    vtkSlicemapGPUBackend
    vtkSlicemapVoxelizer)
