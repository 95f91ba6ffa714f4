# The pure-Python layer of the slicemap package, next to the wrapped modules.
set(slicemap_python_files
  slicemap/__init__.py
  slicemap/__main__.py
  slicemap/arrays.py
  slicemap/cli.py
  slicemap/forest.py
  slicemap/formats.py
  slicemap/meshcheck.py
  slicemap/picture.py
  slicemap/pipeline.py
  slicemap/progress.py
  slicemap/pyvista.py
  slicemap/scenes.py
  slicemap/simple.py
  slicemap/volume.py
  slicemap/effects.py)
foreach (file IN LISTS slicemap_python_files)
  configure_file("${file}" "${CMAKE_BINARY_DIR}/${SLICEMAP_PYTHON_DESTINATION}/${file}" COPYONLY)
endforeach ()
install(FILES ${slicemap_python_files} DESTINATION "${SLICEMAP_PYTHON_DESTINATION}/slicemap")
if (NOT SKBUILD) # pip makes the `slicemap` command from pyproject.toml's entry point
  # the command finds the package relative to itself (an absolute destination stays absolute)
  file(RELATIVE_PATH slicemap_command_to_python "/prefix/${CMAKE_INSTALL_BINDIR}"
    "/prefix/${SLICEMAP_PYTHON_DESTINATION}")
  if (IS_ABSOLUTE "${SLICEMAP_PYTHON_DESTINATION}")
    set(slicemap_command_to_python "${SLICEMAP_PYTHON_DESTINATION}")
  endif ()
  configure_file(slicemap-command "${CMAKE_CURRENT_BINARY_DIR}/slicemap-command" @ONLY)
  install(PROGRAMS "${CMAKE_CURRENT_BINARY_DIR}/slicemap-command"
    DESTINATION "${CMAKE_INSTALL_BINDIR}" RENAME slicemap)
endif ()

# The Python layer's tests (the package, the command, the formats, PyVista).
if (BUILD_TESTING)
  add_subdirectory(Testing/Python)
endif ()
