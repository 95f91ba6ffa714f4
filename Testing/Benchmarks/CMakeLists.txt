# The C++ harness of benchmark_off_readers.py (vtkSlicemapOFFReader against
# CGAL's OFF readers). Not built by default: it is one CGAL translation unit.
#   cmake --build build --target benchmark_off_readers
find_package(CGAL REQUIRED)
add_executable(benchmark_off_readers EXCLUDE_FROM_ALL benchmark_off_readers.cxx)
target_link_libraries(benchmark_off_readers PRIVATE
  Slicemap::IOSlicemapGeometry VTK::CommonCore VTK::CommonDataModel CGAL::CGAL)
set_target_properties(benchmark_off_readers PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# The voxelizer benchmark that travels (scripts/device-bundle.sh): built with
# the tests, found its libraries in ../lib whether in build/ or in the bundle.
add_executable(benchmark_device benchmark_device.cxx)
target_link_libraries(benchmark_device PRIVATE
  Slicemap::FiltersSlicemap Slicemap::IOSlicemapGeometry Slicemap::RenderingSlicemapCore
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersModeling VTK::RenderingCore
  VTK::RenderingOpenGL2)
set_target_properties(benchmark_device PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin"
  BUILD_WITH_INSTALL_RPATH ON
  INSTALL_RPATH "\$ORIGIN/../lib")
