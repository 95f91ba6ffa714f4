vtk_add_test_cxx(vtkFiltersSlicemapCxxTests tests
  TestSlicemapAdaptive.cxx,NO_VALID
  TestSlicemapAgainstExact.cxx,NO_VALID
  TestSlicemapAxisAlignedTies.cxx,NO_VALID
  TestSlicemapBadInput.cxx,NO_VALID
  TestSlicemapConservative.cxx,NO_VALID
  TestSlicemapDeterminism.cxx,NO_VALID
  TestSlicemapFusion.cxx,NO_VALID
  TestSlicemapMassProperties.cxx,NO_VALID
  TestSlicemapNoContext.cxx,NO_VALID
  TestSlicemapNonZero.cxx,NO_VALID
  TestSlicemapOutputReuse.cxx,NO_VALID
  TestSlicemapRandomShapes.cxx,NO_VALID
  TestSlicemapResources.cxx,NO_VALID
  TestSlicemapSharing.cxx,NO_VALID
  TestSlicemapStability.cxx,NO_VALID
  TestSlicemapStreaming.cxx,NO_VALID
  TestSlicemapVolumeImage.cxx)
vtk_test_cxx_executable(vtkFiltersSlicemapCxxTests tests)
slicemap_link_cxx_tests(vtkFiltersSlicemapCxxTests)
target_link_libraries(vtkFiltersSlicemapCxxTests PRIVATE SlicemapRenderTestHelpers)
