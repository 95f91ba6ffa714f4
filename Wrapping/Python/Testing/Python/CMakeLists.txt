slicemap_add_python_tests(Slicemap::FiltersSlicemap
  TestSlicemapPython
  TestSlicemapCommandLine
  TestSlicemapEcosystem
  TestSlicemapBadFiles
  TestSlicemapReadme
  TestSlicemapFillRule
  TestSlicemapWinding
  TestSlicemapPyVista
  TestSlicemapFormats
  TestSlicemapLabels
  TestSlicemapLabelProperties
  TestSlicemapLabelCommandLine
  TestSlicemapAttributes
  TestSlicemapDistance
  TestSlicemapVolumeFraction)

# TestSlicemapPyVista runs in a venv with PyVista 0.43.10 over Debian's VTK
# (scripts/pyvista-venv.sh), made once under the build folder by this fixture;
# without PyPI the fixture says so and the test skips with that reason.
set(slicemap_pyvista_venv "${CMAKE_BINARY_DIR}/pyvista-venv")
add_test(NAME Slicemap::PyVistaVenv
  COMMAND sh "${PROJECT_SOURCE_DIR}/scripts/pyvista-venv.sh" "${slicemap_pyvista_venv}")
set_tests_properties(Slicemap::PyVistaVenv PROPERTIES
  FIXTURES_SETUP slicemap_pyvista
  ENVIRONMENT "PYTHON=${Python3_EXECUTABLE}")
set_property(TEST Slicemap::FiltersSlicemapPython-TestSlicemapPyVista APPEND PROPERTY
  ENVIRONMENT "SLICEMAP_PYVISTA_VENV=${slicemap_pyvista_venv}")
set_tests_properties(Slicemap::FiltersSlicemapPython-TestSlicemapPyVista PROPERTIES
  FIXTURES_REQUIRED slicemap_pyvista)

# nibabel and SimpleITK from PyPI in a venv of the test's own (made once in
# Testing/Temporary): skipped (77) only when PyPI cannot be reached.
slicemap_add_python_tests(Slicemap::FiltersSlicemap TestSlicemapIndependentReaders)
set_tests_properties(Slicemap::FiltersSlicemapPython-TestSlicemapIndependentReaders PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 600)

# TestSlicemapWinding compares with PyPI's libigl in the venv of
# scripts/igl-venv.sh (scripts/setup.sh makes it; this fixture when it is
# missing); without PyPI the test skips with the reason.
set(slicemap_igl_venv "${CMAKE_BINARY_DIR}/igl-venv")
add_test(NAME Slicemap::IglVenv
  COMMAND sh "${PROJECT_SOURCE_DIR}/scripts/igl-venv.sh" "${slicemap_igl_venv}")
set_tests_properties(Slicemap::IglVenv PROPERTIES
  FIXTURES_SETUP slicemap_igl
  ENVIRONMENT "PYTHON=${Python3_EXECUTABLE}")
set_property(TEST Slicemap::FiltersSlicemapPython-TestSlicemapWinding APPEND PROPERTY
  ENVIRONMENT "SLICEMAP_IGL_VENV=${slicemap_igl_venv}")
set_tests_properties(Slicemap::FiltersSlicemapPython-TestSlicemapWinding PROPERTIES
  FIXTURES_REQUIRED slicemap_igl)

# TestSlicemapLabelFiles reads the label volumes back with PyPI's nibabel and
# SimpleITK in the venv of scripts/readers-venv.sh, made by this fixture;
# without PyPI those checks skip with the reason.
set(slicemap_readers_venv "${CMAKE_BINARY_DIR}/readers-venv")
slicemap_add_python_tests(Slicemap::FiltersSlicemap TestSlicemapLabelFiles)
add_test(NAME Slicemap::ReadersVenv
  COMMAND sh "${PROJECT_SOURCE_DIR}/scripts/readers-venv.sh" "${slicemap_readers_venv}")
set_tests_properties(Slicemap::ReadersVenv PROPERTIES
  FIXTURES_SETUP slicemap_readers
  ENVIRONMENT "PYTHON=${Python3_EXECUTABLE}")
set_property(TEST Slicemap::FiltersSlicemapPython-TestSlicemapLabelFiles APPEND PROPERTY
  ENVIRONMENT "SLICEMAP_READERS_VENV=${slicemap_readers_venv}")
set_tests_properties(Slicemap::FiltersSlicemapPython-TestSlicemapLabelFiles PROPERTIES
  FIXTURES_REQUIRED slicemap_readers SKIP_RETURN_CODE 77)
