vtk_add_test_cxx(vtkFiltersSlicemapCxxTests tests
  TestSlicemapAdaptive.cxx,NO_VALID
  TestSlicemapAgainstExact.cxx,NO_VALID
  TestSlicemapBadInput.cxx,NO_VALID
  TestSlicemapConservative.cxx,NO_VALID
  TestSlicemapDeterminism.cxx,NO_VALID
  TestSlicemapExactReference.cxx,NO_VALID
  TestSlicemapFusion.cxx,NO_VALID
  TestSlicemapMassProperties.cxx,NO_VALID
  TestSlicemapNoContext.cxx,NO_VALID
  TestSlicemapRandomShapes.cxx,NO_VALID
  TestSlicemapRefractionImage.cxx
  TestSlicemapResources.cxx,NO_VALID
  TestSlicemapSharing.cxx,NO_VALID
  TestSlicemapStability.cxx,NO_VALID
  TestSlicemapTransmittanceCounts.cxx,NO_VALID
  TestSlicemapTransmittanceImage.cxx
  TestSlicemapVolumeImage.cxx)
vtk_test_cxx_executable(vtkFiltersSlicemapCxxTests tests
  SlicemapRandomShapes.cxx
  SlicemapTestUtilities.cxx)
# CGAL (header-only) for the random shapes: corefinement and convex hulls;
# GL itself for the resource test's probes of GL object names.
find_package(CGAL REQUIRED)
find_package(OpenGL REQUIRED)
if (TARGET OpenGL::OpenGL)
  set(slicemap_test_gl OpenGL::OpenGL)
else ()
  set(slicemap_test_gl OpenGL::GL)
endif ()
target_link_libraries(vtkFiltersSlicemapCxxTests PRIVATE CGAL::CGAL ${slicemap_test_gl})
if (SLICEMAP_SANITIZE)
  # CGAL's corefinement instantiated for exact constructions takes ~10 minutes
  # to compile with sanitizers; it only generates test shapes: leave it plain.
  set_source_files_properties(SlicemapRandomShapes.cxx PROPERTIES
    COMPILE_OPTIONS "-fno-sanitize=address,undefined")
endif ()
