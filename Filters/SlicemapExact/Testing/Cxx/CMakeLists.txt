vtk_add_test_cxx(vtkFiltersSlicemapExactCxxTests tests
  TestSlicemapExactReference.cxx,NO_VALID
  TestSlicemapExactConservativeFilter.cxx,NO_VALID
  TestSlicemapExactNonZero.cxx,NO_VALID
  TestSlicemapExactOrientation.cxx,NO_VALID
  TestSlicemapExactTiles.cxx,NO_VALID
  TestSlicemapUnionVolume.cxx,NO_VALID
  TestSlicemapSignedDistance.cxx,NO_VALID
  TestSlicemapVolumeFraction.cxx,NO_VALID)
vtk_test_cxx_executable(vtkFiltersSlicemapExactCxxTests tests)
# The shared test meshes and helpers (Testing/Cxx): no GL in them. CGAL for
# the union reference (corefinement) in TestSlicemapUnionVolume.cxx and the
# distance reference (AABB tree) in TestSlicemapSignedDistance.cxx.
find_package(CGAL REQUIRED)
target_link_libraries(vtkFiltersSlicemapExactCxxTests PRIVATE SlicemapTestHelpers CGAL::CGAL)
