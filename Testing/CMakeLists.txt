# Real test meshes: CGAL's data set, shipped by Debian's libcgal-demo.
set(SLICEMAP_CGAL_DATA "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
  "CGAL's data archive (Debian package libcgal-demo)")
set(slicemap_meshes lion bunny00 armadillo ChineseDragon-10kv holes elephant)
set(slicemap_mesh_dir "${CMAKE_BINARY_DIR}/Data/meshes")
if (NOT EXISTS "${SLICEMAP_CGAL_DATA}")
  message(FATAL_ERROR "Tests need CGAL's meshes from ${SLICEMAP_CGAL_DATA}: install libcgal-demo.")
endif ()
set(slicemap_members)
foreach (mesh IN LISTS slicemap_meshes)
  list(APPEND slicemap_members "data/meshes/${mesh}.off")
endforeach ()
if (NOT EXISTS "${slicemap_mesh_dir}/bunny00.off")
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Data/cgal")
  execute_process(
    COMMAND tar xzf "${SLICEMAP_CGAL_DATA}" -C "${CMAKE_BINARY_DIR}/Data/cgal" ${slicemap_members}
    RESULT_VARIABLE slicemap_tar_result)
  if (NOT slicemap_tar_result EQUAL 0)
    message(FATAL_ERROR "Could not extract CGAL's meshes from ${SLICEMAP_CGAL_DATA}")
  endif ()
  file(RENAME "${CMAKE_BINARY_DIR}/Data/cgal/data/meshes" "${slicemap_mesh_dir}")
  file(REMOVE_RECURSE "${CMAKE_BINARY_DIR}/Data/cgal")
endif ()

# Benchmark harnesses built on request only (EXCLUDE_FROM_ALL).
add_subdirectory(Benchmarks)
