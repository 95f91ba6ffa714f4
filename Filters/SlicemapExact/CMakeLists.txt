# CGAL is header-only here. Its heaviest headers (AABB tree, Surface_mesh,
# Side_of_triangle_mesh, polygon soup repair) stay in
# vtkSlicemapExactSideOfMesh.cxx and vtkSlicemapSelfIntersections.cxx; the
# crossing scans (vtkSlicemapExactParity.cxx) take the kernel's predicates
# only, conservative mode (vtkSlicemapExactConservative.cxx) its
# triangle-box test, and vtkSlicemapExactBackend.cxx and
# vtkSlicemapExactVoxelizer.cxx no CGAL.
find_package(CGAL REQUIRED)

vtk_module_add_module(Slicemap::FiltersSlicemapExact
  CLASSES
    vtkSlicemapExactBackend
    vtkSlicemapExactVoxelizer
    vtkSlicemapSelfIntersections
  SOURCES
    vtkSlicemapExactConservative.cxx
    vtkSlicemapExactParity.cxx
    vtkSlicemapExactSideOfMesh.cxx
    vtkSlicemapTriangleBoxFilter.cxx
  PRIVATE_HEADERS
    vtkSlicemapExactConservative.h
    vtkSlicemapExactSupport.h
    vtkSlicemapTriangleBoxFilter.h)
vtk_module_link(Slicemap::FiltersSlicemapExact PRIVATE CGAL::CGAL)
