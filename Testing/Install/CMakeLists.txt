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

# `pip install .` (pyproject.toml, scikit-build-core) into a venv made with
# --system-site-packages. The CMake build folder is kept under
# Testing/pip-build, so only the first run compiles everything.
add_test(NAME Slicemap::Install-PipInstall
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPipInstall.py"
    "${Slicemap_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/Testing/Temporary"
    "${CMAKE_BINARY_DIR}/Testing/pip-build" "${CMAKE_BINARY_DIR}/Data/meshes/bunny00.off")
set_tests_properties(Slicemap::Install-PipInstall PROPERTIES
  LABELS "Slicemap::Install" TIMEOUT 1200 SKIP_RETURN_CODE 77
  ENVIRONMENT "PYTHONPATH=${Slicemap_SOURCE_DIR}/Testing/Python") # its helpers
