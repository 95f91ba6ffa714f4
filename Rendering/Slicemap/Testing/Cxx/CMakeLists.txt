vtk_add_test_cxx(vtkRenderingSlicemapCxxTests tests
  TestSlicemapRefractionImage.cxx
  TestSlicemapTransmittanceCounts.cxx,NO_VALID
  TestSlicemapTransmittanceImage.cxx)
vtk_test_cxx_executable(vtkRenderingSlicemapCxxTests tests)
# The shared test meshes and helpers (Testing/Cxx).
target_link_libraries(vtkRenderingSlicemapCxxTests PRIVATE SlicemapTestHelpers)
