vtk_add_test_cxx(vtkFiltersSlicemapCxxTests tests
  TestSlicemapAdaptive.cxx,NO_VALID
  TestSlicemapAgainstExact.cxx,NO_VALID
  TestSlicemapBadInput.cxx,NO_VALID
  TestSlicemapConservative.cxx,NO_VALID
  TestSlicemapExactReference.cxx,NO_VALID
  TestSlicemapFusion.cxx,NO_VALID
  TestSlicemapMassProperties.cxx,NO_VALID
  TestSlicemapRefractionImage.cxx
  TestSlicemapStability.cxx,NO_VALID
  TestSlicemapTransmittanceCounts.cxx,NO_VALID
  TestSlicemapTransmittanceImage.cxx
  TestSlicemapVolumeImage.cxx)
vtk_test_cxx_executable(vtkFiltersSlicemapCxxTests tests
  SlicemapTestUtilities.cxx)
