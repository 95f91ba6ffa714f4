# C++ test helpers shared by the modules' tests: test meshes, random closed
# shapes, the GPU-against-exact comparison with its tie rule. A static library
# the tests link (target_link_libraries(... SlicemapTestHelpers)); no GL in it.
find_package(CGAL REQUIRED)
add_library(SlicemapTestHelpers STATIC
  SlicemapRandomShapes.cxx
  SlicemapTestUtilities.cxx)
target_include_directories(SlicemapTestHelpers PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(SlicemapTestHelpers
  PUBLIC
    Slicemap::FiltersSlicemapCore
    Slicemap::FiltersSlicemapExact
    Slicemap::IOSlicemapGeometry
    VTK::CommonComputationalGeometry
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonTransforms
    VTK::FiltersCore
    VTK::FiltersGeneral
    VTK::FiltersSources
    VTK::TestingCore
  PRIVATE
    # CGAL (header-only) for the random shapes: corefinement and convex hulls.
    CGAL::CGAL)
if (SLICEMAP_SANITIZE)
  # CGAL's corefinement instantiated for exact constructions takes ~10 minutes
  # to compile with sanitizers; it only generates test shapes: leave it plain.
  set_source_files_properties(SlicemapRandomShapes.cxx PROPERTIES
    COMPILE_OPTIONS "-fno-sanitize=address,undefined")
endif ()

# The rendering tests' window, pixels and baseline comparison (GL): a library
# of its own, linked only by the tests that render (RenderingSlicemap's and
# the GPU filter's image test).
add_library(SlicemapRenderTestHelpers STATIC
  SlicemapRenderTestWindow.cxx)
target_include_directories(SlicemapRenderTestHelpers PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(SlicemapRenderTestHelpers
  PUBLIC
    Slicemap::RenderingSlicemapCore
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::RenderingCore
    VTK::TestingRendering)
