vtk_add_test_cxx(vtkFiltersSlicemapCoreCxxTests tests
  TestSlicemapBoundaryCaps.cxx,NO_VALID,NO_DATA
  TestSlicemapComponents.cxx,NO_VALID,NO_DATA
  TestSlicemapGridResolution.cxx,NO_VALID,NO_DATA
  TestSlicemapOrientationRepair.cxx,NO_VALID,NO_DATA)
vtk_test_cxx_executable(vtkFiltersSlicemapCoreCxxTests tests)
# SlicemapTest::Expect (Testing/Cxx); no GL.
target_link_libraries(vtkFiltersSlicemapCoreCxxTests PRIVATE SlicemapTestHelpers)
