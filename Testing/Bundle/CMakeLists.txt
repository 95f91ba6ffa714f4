# scripts/device-bundle.sh's bundle, run in a clean environment (env -i) on
# Mesa's EGL: libraries from the bundle only, the same voxels as the build tree.
add_test(NAME Slicemap::Bundle-DeviceBundle
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDeviceBundle.py"
    "${Slicemap_SOURCE_DIR}" "${CMAKE_BINARY_DIR}")
set_tests_properties(Slicemap::Bundle-DeviceBundle PROPERTIES
  LABELS "Slicemap::Bundle" TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SLICEMAP_PYTHON_DESTINATION}")
