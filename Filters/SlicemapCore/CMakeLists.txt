vtk_module_add_module(Slicemap::FiltersSlicemapCore
  CLASSES
    vtkSlicemapVoxelizerBase)
