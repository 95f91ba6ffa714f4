# Python tests run with Debian's interpreter (vtk_add_test_python assumes
# vtkpython) against the build tree's slicemap package.
set(slicemap_python_tests
  TestSlicemapPython
  TestSlicemapCommandLine
  TestSlicemapEcosystem
  TestSlicemapRenderPassesPython
  TestSlicemapBadFiles)
foreach (test IN LISTS slicemap_python_tests)
  add_test(NAME "Slicemap::FiltersSlicemapPython-${test}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
  set_tests_properties("Slicemap::FiltersSlicemapPython-${test}" PROPERTIES
    LABELS "Slicemap::FiltersSlicemap"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SLICEMAP_PYTHON_DESTINATION};SLICEMAP_TEST_DATA=${CMAKE_BINARY_DIR}/Data;SLICEMAP_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary"
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;instance(s)? still around")
endforeach ()
