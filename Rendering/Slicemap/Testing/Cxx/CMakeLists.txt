vtk_add_test_cxx(vtkRenderingSlicemapCxxTests tests
  TestSlicemapRefractionImage.cxx
  TestSlicemapRenderPassResources.cxx,NO_VALID
  TestSlicemapTransmittanceCounts.cxx,NO_VALID
  TestSlicemapTransmittanceImage.cxx)
vtk_test_cxx_executable(vtkRenderingSlicemapCxxTests tests)
# The shared test meshes and helpers (Testing/Cxx); GL itself for the
# resource test's probes of GL object names.
find_package(OpenGL REQUIRED)
if (TARGET OpenGL::OpenGL)
  set(slicemap_test_gl OpenGL::OpenGL)
else ()
  set(slicemap_test_gl OpenGL::GL)
endif ()
target_link_libraries(vtkRenderingSlicemapCxxTests PRIVATE SlicemapTestHelpers ${slicemap_test_gl})
