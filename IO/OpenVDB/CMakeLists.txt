# OpenVDB 10 (Debian: libopenvdb-dev); its FindOpenVDB module also wants
# boost-iostreams. Keep OpenVDB's headers in vtkSlicemapOpenVDBGrids.cxx alone:
# they are heavy to compile.
if (NOT OpenVDB_FOUND)
  list(APPEND CMAKE_MODULE_PATH "/usr/lib/x86_64-linux-gnu/cmake/OpenVDB"
    "/usr/lib/cmake/OpenVDB" "/usr/local/lib/cmake/OpenVDB")
  find_package(OpenVDB REQUIRED)
endif ()

vtk_module_add_module(Slicemap::IOSlicemapOpenVDB
  CLASSES
    vtkSlicemapOpenVDBReader
    vtkSlicemapOpenVDBWriter
  SOURCES
    vtkSlicemapOpenVDBGrids.cxx
  PRIVATE_HEADERS
    vtkSlicemapOpenVDBGrids.h)
vtk_module_link(Slicemap::IOSlicemapOpenVDB PRIVATE OpenVDB::openvdb)
