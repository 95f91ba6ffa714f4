# CGAL is header-only here; keep its headers in vtkSlicemapExactVoxelizer.cxx,
# vtkSlicemapExactConservative.cxx and vtkSlicemapSelfIntersections.cxx alone
# (one such translation unit costs ~30 s and 1.5 GB to compile).
find_package(CGAL REQUIRED)

vtk_module_add_module(Slicemap::FiltersSlicemapExact
  CLASSES
    vtkSlicemapExactVoxelizer
    vtkSlicemapSelfIntersections
  SOURCES
    vtkSlicemapExactConservative.cxx
    vtkSlicemapTriangleBoxFilter.cxx
  PRIVATE_HEADERS
    vtkSlicemapExactConservative.h
    vtkSlicemapTriangleBoxFilter.h)
vtk_module_link(Slicemap::FiltersSlicemapExact PRIVATE CGAL::CGAL)
