# docs/architecture.md quotes only names the tree has (classes, functions,
# files, modules): TestSlicemapDocumentedNames.py says which it does not.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Slicemap::Documentation-ArchitectureNames
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSlicemapDocumentedNames.py")
set_tests_properties(Slicemap::Documentation-ArchitectureNames PROPERTIES
  LABELS "Slicemap::Documentation"
  ENVIRONMENT "SLICEMAP_SOURCE_DIR=${Slicemap_SOURCE_DIR}")
