vtk_add_test_cxx(vtkIOSlicemapOpenVDBCxxTests tests
  TestSlicemapOpenVDBRoundTrip.cxx,NO_VALID
  TestSlicemapOpenVDBTiles.cxx,NO_VALID)
vtk_test_cxx_executable(vtkIOSlicemapOpenVDBCxxTests tests)
# The shared test meshes and helpers (Testing/Cxx).
target_link_libraries(vtkIOSlicemapOpenVDBCxxTests PRIVATE SlicemapTestHelpers)
