vtk_module_add_module(Slicemap::FiltersSlicemapCore
  CLASSES
    vtkSlicemapVoxelizerBase
  SOURCES
    vtkSlicemapComponents.cxx
  PRIVATE_HEADERS
    vtkSlicemapComponents.h)
