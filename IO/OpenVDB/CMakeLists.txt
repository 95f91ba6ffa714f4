# OpenVDB 10 (Debian: libopenvdb-dev) installs its CMake find module,
# FindOpenVDB.cmake, under <libdir>/cmake/OpenVDB (Debian: /usr/lib/<multiarch>);
# it also wants boost-iostreams. An OpenVDB that installs a CMake config file
# is found through OpenVDB_DIR; otherwise SLICEMAP_OPENVDB_MODULE_DIR (found in
# the library folders of the prefixes CMake searches) points at the module.
# Keep OpenVDB's headers in vtkSlicemapOpenVDBGrids.cxx alone: they are heavy
# to compile.
if (NOT OpenVDB_FOUND)
  find_package(OpenVDB CONFIG QUIET)
endif ()
if (NOT OpenVDB_FOUND)
  set(slicemap_openvdb_suffixes)
  if (CMAKE_LIBRARY_ARCHITECTURE)
    list(APPEND slicemap_openvdb_suffixes "lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB")
  endif ()
  list(APPEND slicemap_openvdb_suffixes "${CMAKE_INSTALL_LIBDIR}/cmake/OpenVDB"
    lib/cmake/OpenVDB lib64/cmake/OpenVDB)
  find_path(SLICEMAP_OPENVDB_MODULE_DIR FindOpenVDB.cmake
    PATHS ${CMAKE_PREFIX_PATH} ${CMAKE_SYSTEM_PREFIX_PATH}
    PATH_SUFFIXES ${slicemap_openvdb_suffixes}
    NO_DEFAULT_PATH
    DOC "Folder of OpenVDB's FindOpenVDB.cmake (Debian package libopenvdb-dev)")
  if (SLICEMAP_OPENVDB_MODULE_DIR)
    list(APPEND CMAKE_MODULE_PATH "${SLICEMAP_OPENVDB_MODULE_DIR}")
  endif ()
  find_package(OpenVDB)
  if (NOT OpenVDB_FOUND)
    message(FATAL_ERROR "OpenVDB not found: install libopenvdb-dev and libboost-iostreams-dev "
      "(Debian), or set OpenVDB_DIR (a config-file install) or SLICEMAP_OPENVDB_MODULE_DIR "
      "(the folder of FindOpenVDB.cmake).")
  endif ()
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
