# The ParaView flavour: Slicemap's modules, from the same sources, built
# against ParaView's own VTK, plus the "Slicemap" plugin (server-manager XML:
# the Voxelize filters, the OFF and OpenVDB readers, the OpenVDB writer, the
# "Render View (Slicemap)" of Views/).
# A project of its own, since ParaView's VTK cannot be mixed with Debian's VTK
# 9.1 in one build: scripts/setup-paraview.sh configures it against the
# ParaView unpacked into a private prefix.
cmake_minimum_required(VERSION 3.13)
project(SlicemapParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)

# Only the components a plugin needs: the whole ParaView would ask for Qt's
# development files.
find_package(ParaView 5.10 REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingViews)
# ParaView's own VTK (VTK_DIR now points into ParaView's package), with the
# modules Slicemap's modules use, so that their packages (GL, X11, GLEW) are found.
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonSystem CommonTransforms
  CommonMath CommonMisc FiltersCore FiltersGeometry IOCore ParallelCore RenderingCore
  RenderingOpenGL2 opengl
  Python WrappingPythonCore)
# Where the wrapped modules go in this build (package slicemap_paraview).
set(SLICEMAP_PARAVIEW_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
option(SLICEMAP_PARAVIEW_TESTING "Build the ParaView flavour's tests" ON)

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  slicemap_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-plugins"
  PLUGINS              ${slicemap_plugins}
  TARGET               slicemap_paraview_plugins)

# bin/pvpython, bin/pvbatch, bin/pvserver and bin/paraview: ParaView's executables from
# wherever its package lies (a private prefix needs its library folder on the
# loader's path), with this build's plugin on PV_PLUGIN_PATH, so it loads
# itself (the GUI; scripts call LoadPlugin), and the wrapped modules on
# PYTHONPATH (import slicemap_paraview).
get_filename_component(slicemap_paraview_libdir "${ParaView_DIR}/../.." ABSOLUTE)
get_filename_component(slicemap_paraview_bindir "${slicemap_paraview_libdir}/../../bin" ABSOLUTE)
set(SLICEMAP_PARAVIEW_PLUGIN_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-plugins/Slicemap")
set(SLICEMAP_PARAVIEW_PLUGIN "${SLICEMAP_PARAVIEW_PLUGIN_DIR}/Slicemap.so")
set(SLICEMAP_PARAVIEW_PYTHONPATH "${CMAKE_BINARY_DIR}/${SLICEMAP_PARAVIEW_PYTHON_DESTINATION}")
foreach (tool IN ITEMS pvpython pvbatch pvserver paraview)
  set(slicemap_paraview_tool "${tool}")
  configure_file(paraview-tool.sh.in "${CMAKE_BINARY_DIR}/bin/${tool}" @ONLY
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
      WORLD_READ WORLD_EXECUTE)
endforeach ()

if (SLICEMAP_PARAVIEW_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
