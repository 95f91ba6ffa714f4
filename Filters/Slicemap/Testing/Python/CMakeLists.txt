slicemap_add_python_tests(Slicemap::FiltersSlicemap
  TestSlicemapPython
  TestSlicemapCommandLine
  TestSlicemapEcosystem
  TestSlicemapBadFiles
  TestSlicemapReadme
  TestSlicemapFillRule
  TestSlicemapFormats)

# nibabel and SimpleITK from PyPI in a venv of the test's own (made once in
# Testing/Temporary): skipped (77) only when PyPI cannot be reached.
slicemap_add_python_tests(Slicemap::FiltersSlicemap TestSlicemapIndependentReaders)
set_tests_properties(Slicemap::FiltersSlicemapPython-TestSlicemapIndependentReaders PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 600)
