# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# slicemap_add_python_tests(<module> <test>...): each <test>.py of the calling
# folder as the ctest test "<module>Python-<test>", run by Debian's interpreter
# (vtk_add_test_python assumes vtkpython) against the build tree's slicemap
# package and the shared test helpers (Testing/Python), with the test meshes and
# the output folder in the environment.
function (slicemap_add_python_tests module)
  foreach (test IN LISTS ARGN)
    set(name "${module}Python-${test}")
    add_test(NAME "${name}"
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
    set_tests_properties("${name}" PROPERTIES
      LABELS "${module}"
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SLICEMAP_PYTHON_DESTINATION}:${Slicemap_SOURCE_DIR}/Testing/Python;SLICEMAP_TEST_DATA=${CMAKE_BINARY_DIR}/Data;SLICEMAP_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary"
      FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;instance(s)? still around")
  endforeach ()
endfunction ()

# slicemap_link_cxx_tests(<target>): a module's C++ test executable links the
# shared test helpers (Testing/Cxx) and GL itself, for the resource tests'
# probes of GL object names.
function (slicemap_link_cxx_tests target)
  find_package(OpenGL REQUIRED)
  if (TARGET OpenGL::OpenGL)
    set(gl OpenGL::OpenGL)
  else ()
    set(gl OpenGL::GL)
  endif ()
  target_link_libraries("${target}" PRIVATE SlicemapTestHelpers ${gl})
endfunction ()
