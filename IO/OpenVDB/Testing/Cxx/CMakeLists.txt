vtk_add_test_cxx(vtkIOSlicemapOpenVDBCxxTests tests
  TestSlicemapOpenVDBRoundTrip.cxx,NO_VALID)
# The shared test meshes and helpers of the filters' tests.
vtk_test_cxx_executable(vtkIOSlicemapOpenVDBCxxTests tests
  "${Slicemap_SOURCE_DIR}/Filters/Slicemap/Testing/Cxx/SlicemapTestUtilities.cxx")
target_include_directories(vtkIOSlicemapOpenVDBCxxTests PRIVATE
  "${Slicemap_SOURCE_DIR}/Filters/Slicemap/Testing/Cxx")
