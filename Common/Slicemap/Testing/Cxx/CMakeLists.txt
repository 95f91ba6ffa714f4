vtk_add_test_cxx(vtkCommonSlicemapCxxTests tests
  TestSlicemapGrid.cxx,NO_VALID,NO_DATA)
vtk_test_cxx_executable(vtkCommonSlicemapCxxTests tests)
# SlicemapTest::Expect (Testing/Cxx); no GL.
target_link_libraries(vtkCommonSlicemapCxxTests PRIVATE SlicemapTestHelpers)
