slicemap_add_python_tests(Slicemap::FiltersSlicemap
  TestSlicemapPython
  TestSlicemapCommandLine
  TestSlicemapEcosystem
  TestSlicemapBadFiles
  TestSlicemapReadme
  TestSlicemapFillRule
  TestSlicemapFormats)
