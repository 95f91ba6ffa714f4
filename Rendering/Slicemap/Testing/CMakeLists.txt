add_subdirectory(Cxx)
if (SLICEMAP_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
