vtk_add_test_cxx(vtkFiltersSlicemapExactCxxTests tests
  TestSlicemapExactReference.cxx,NO_VALID)
vtk_test_cxx_executable(vtkFiltersSlicemapExactCxxTests tests)
# The shared test meshes and helpers (Testing/Cxx): no GL in them.
target_link_libraries(vtkFiltersSlicemapExactCxxTests PRIVATE SlicemapTestHelpers)
