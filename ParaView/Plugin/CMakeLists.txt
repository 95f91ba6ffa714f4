# The project's modules, scanned from their own vtk.module files, so the
# plugin is built from exactly the sources the VTK 9.1 build uses.
set(slicemap_root "${CMAKE_CURRENT_SOURCE_DIR}/../..")
paraview_add_plugin(Slicemap
  REQUIRED_ON_SERVER
  # The panels show each property's <Documentation>; the Qt help pages would
  # need Qt's help tools besides.
  XML_DOCUMENTATION OFF
  VERSION "${PROJECT_VERSION}"
  MODULES
    Slicemap::CommonSlicemap
    Slicemap::RenderingSlicemap
    Slicemap::FiltersSlicemapCore
    Slicemap::FiltersSlicemap
    Slicemap::FiltersSlicemapExact
    Slicemap::IOSlicemapGeometry
    Slicemap::IOSlicemapOpenVDB
  MODULE_FILES
    "${slicemap_root}/Common/Slicemap/vtk.module"
    "${slicemap_root}/Rendering/Slicemap/vtk.module"
    "${slicemap_root}/Filters/SlicemapCore/vtk.module"
    "${slicemap_root}/Filters/Slicemap/vtk.module"
    "${slicemap_root}/Filters/SlicemapExact/vtk.module"
    "${slicemap_root}/IO/Geometry/vtk.module"
    "${slicemap_root}/IO/OpenVDB/vtk.module"
  # The modules' own tests belong to the VTK 9.1 build (they link its helpers).
  MODULE_ARGS
    TEST_DIRECTORY_NAME NONE
  SERVER_MANAGER_XML
    SlicemapFilters.xml
    SlicemapReaders.xml
    SlicemapWriters.xml)
