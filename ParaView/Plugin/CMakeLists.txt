# The project's modules, scanned from their own vtk.module files, so the
# plugin is built from exactly the sources the VTK 9.1 build uses.
set(slicemap_root "${CMAKE_CURRENT_SOURCE_DIR}/../..")
set(slicemap_plugin_modules
    Slicemap::CommonSlicemap
    Slicemap::RenderingSlicemapCore
    Slicemap::RenderingSlicemap
    Slicemap::FiltersSlicemapCore
    Slicemap::FiltersSlicemap
    Slicemap::FiltersSlicemapExact
    Slicemap::FiltersSlicemapAuto
    Slicemap::IOSlicemapGeometry
    Slicemap::IOSlicemapOpenVDB
)
# The render view with the passes: ParaView's own module (RemotingViews)
# under it, so it is in the plugin but not in the Python package below.
set(slicemap_plugin_view_modules Slicemap::RemotingSlicemapViews)
paraview_add_plugin(Slicemap
  REQUIRED_ON_SERVER
  # The panels show each property's <Documentation>; the Qt help pages would
  # need Qt's help tools besides.
  XML_DOCUMENTATION OFF
  VERSION "${PROJECT_VERSION}"
  MODULES ${slicemap_plugin_modules} ${slicemap_plugin_view_modules}
  MODULE_FILES
    "${slicemap_root}/Common/Slicemap/vtk.module"
    "${slicemap_root}/Rendering/SlicemapCore/vtk.module"
    "${slicemap_root}/Rendering/Slicemap/vtk.module"
    "${slicemap_root}/Filters/SlicemapCore/vtk.module"
    "${slicemap_root}/Filters/Slicemap/vtk.module"
    "${slicemap_root}/Filters/SlicemapExact/vtk.module"
    "${slicemap_root}/Filters/SlicemapAuto/vtk.module"
    "${slicemap_root}/IO/Geometry/vtk.module"
    "${slicemap_root}/IO/OpenVDB/vtk.module"
    "${slicemap_root}/ParaView/Views/vtk.module"
  # The modules' own tests belong to the VTK 9.1 build (they link its helpers).
  MODULE_ARGS
    TEST_DIRECTORY_NAME NONE
  SERVER_MANAGER_XML
    SlicemapFilters.xml
    SlicemapReaders.xml
    SlicemapViews.xml
    SlicemapWriters.xml)

# The same modules for pvpython and pvbatch's Python, against ParaView's VTK:
# the package slicemap_paraview (not "slicemap", the VTK 9.1 build's name,
# which the tests put on PYTHONPATH too), whose __init__ imports every class,
# the render passes among them. bin/pvpython and bin/pvbatch put its folder
# on PYTHONPATH.
vtk_module_wrap_python(
  MODULES ${slicemap_plugin_modules}
  TARGET              Slicemap::ParaViewPython
  PYTHON_PACKAGE      "slicemap_paraview"
  MODULE_DESTINATION  "${SLICEMAP_PARAVIEW_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/paraview-plugins/Slicemap"
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF)
configure_file(slicemap_paraview/__init__.py
  "${CMAKE_BINARY_DIR}/${SLICEMAP_PARAVIEW_PYTHON_DESTINATION}/slicemap_paraview/__init__.py"
  COPYONLY)
