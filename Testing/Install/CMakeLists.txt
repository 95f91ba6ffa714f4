# `cmake --install` into a temporary prefix, then a project outside the tree
# (Examples/Cxx/VoxelizeMesh) finds it with find_package, builds and runs; the
# installed Python package and `slicemap` command run from the prefix too.
add_test(NAME Slicemap::Install-FindPackageConsumer
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary/install-test"
    "-DEXAMPLE_DIR=${Slicemap_SOURCE_DIR}/Examples/Cxx/VoxelizeMesh"
    "-DMESH=${CMAKE_BINARY_DIR}/Data/meshes/bunny00.off"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
    "-DPYTHON=${Python3_EXECUTABLE}"
    "-DPYTHON_DESTINATION=${SLICEMAP_PYTHON_DESTINATION}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/TestInstall.cmake")
set_tests_properties(Slicemap::Install-FindPackageConsumer PROPERTIES
  LABELS "Slicemap::Install" TIMEOUT 300)
