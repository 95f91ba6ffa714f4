vtk_add_test_cxx(vtkFiltersSlicemapCxxTests tests
  TestSlicemapAdaptive.cxx,NO_VALID
  TestSlicemapAgainstExact.cxx,NO_VALID
  TestSlicemapBadInput.cxx,NO_VALID
  TestSlicemapConservative.cxx,NO_VALID
  TestSlicemapDeterminism.cxx,NO_VALID
  TestSlicemapFusion.cxx,NO_VALID
  TestSlicemapMassProperties.cxx,NO_VALID
  TestSlicemapNoContext.cxx,NO_VALID
  TestSlicemapNonZero.cxx,NO_VALID
  TestSlicemapRandomShapes.cxx,NO_VALID
  TestSlicemapResources.cxx,NO_VALID
  TestSlicemapSharing.cxx,NO_VALID
  TestSlicemapStability.cxx,NO_VALID
  TestSlicemapVolumeImage.cxx)
vtk_test_cxx_executable(vtkFiltersSlicemapCxxTests tests)
# The shared test meshes, random shapes and GPU-against-exact comparison
# (Testing/Cxx); GL itself for the resource test's probes of GL object names.
find_package(OpenGL REQUIRED)
if (TARGET OpenGL::OpenGL)
  set(slicemap_test_gl OpenGL::OpenGL)
else ()
  set(slicemap_test_gl OpenGL::GL)
endif ()
target_link_libraries(vtkFiltersSlicemapCxxTests PRIVATE SlicemapTestHelpers ${slicemap_test_gl})
