# Real test meshes: CGAL's data set (data/meshes/*.off inside data.tar.gz),
# shipped by Debian's libcgal-demo (under /usr/share/doc/libcgal-dev). Found in
# the usual doc folders of the prefixes CMake searches; set SLICEMAP_CGAL_DATA
# for another place. Only a test build (BUILD_TESTING) looks for it. Most tests
# voxelize these meshes, so a test build without them stops here rather than
# quietly running a fraction of the suite.
find_file(SLICEMAP_CGAL_DATA data.tar.gz
  PATHS ${CMAKE_PREFIX_PATH} ${CMAKE_SYSTEM_PREFIX_PATH}
  PATH_SUFFIXES share/doc/libcgal-dev share/doc/libcgal-demo share/doc/cgal share/cgal
  NO_DEFAULT_PATH
  DOC "CGAL's data archive, data.tar.gz, with the test meshes (Debian package libcgal-demo)")
set(slicemap_meshes lion bunny00 armadillo ChineseDragon-10kv holes elephant camel)
set(slicemap_mesh_dir "${CMAKE_BINARY_DIR}/Data/meshes")
if (NOT EXISTS "${SLICEMAP_CGAL_DATA}")
  message(FATAL_ERROR "The tests need CGAL's test meshes, data.tar.gz of the package "
    "libcgal-demo (Debian: apt-get install libcgal-demo). Install it, or set "
    "SLICEMAP_CGAL_DATA to that archive, or configure with -DBUILD_TESTING=OFF "
    "(SLICEMAP_CGAL_DATA is now '${SLICEMAP_CGAL_DATA}').")
endif ()
# the meshes not extracted yet (all of them in a new build folder)
set(slicemap_members)
foreach (mesh IN LISTS slicemap_meshes)
  if (NOT EXISTS "${slicemap_mesh_dir}/${mesh}.off")
    list(APPEND slicemap_members "data/meshes/${mesh}.off")
  endif ()
endforeach ()
if (slicemap_members)
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Data/cgal")
  execute_process(
    COMMAND tar xzf "${SLICEMAP_CGAL_DATA}" -C "${CMAKE_BINARY_DIR}/Data/cgal" ${slicemap_members}
    RESULT_VARIABLE slicemap_tar_result)
  if (NOT slicemap_tar_result EQUAL 0)
    message(FATAL_ERROR "Could not extract CGAL's meshes from ${SLICEMAP_CGAL_DATA}")
  endif ()
  file(COPY "${CMAKE_BINARY_DIR}/Data/cgal/data/meshes/" DESTINATION "${slicemap_mesh_dir}")
  file(REMOVE_RECURSE "${CMAKE_BINARY_DIR}/Data/cgal")
endif ()

# Benchmark harnesses built on request only (EXCLUDE_FROM_ALL).
add_subdirectory(Benchmarks)
