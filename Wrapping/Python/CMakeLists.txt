# The pure-Python layer of the slicemap package, next to the wrapped modules.
set(slicemap_python_files
  slicemap/__init__.py
  slicemap/__main__.py
  slicemap/arrays.py
  slicemap/cli.py
  slicemap/formats.py
  slicemap/meshcheck.py
  slicemap/picture.py
  slicemap/pipeline.py
  slicemap/scenes.py
  slicemap/simple.py
  slicemap/effects.py)
foreach (file IN LISTS slicemap_python_files)
  configure_file("${file}" "${CMAKE_BINARY_DIR}/${SLICEMAP_PYTHON_DESTINATION}/${file}" COPYONLY)
endforeach ()
install(FILES ${slicemap_python_files} DESTINATION "${SLICEMAP_PYTHON_DESTINATION}/slicemap")
if (NOT SKBUILD) # pip makes the `slicemap` command from pyproject.toml's entry point
  install(PROGRAMS slicemap-command DESTINATION "${CMAKE_INSTALL_BINDIR}" RENAME slicemap)
endif ()
