# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.13)
project(Slicemap VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
# Installed libraries and Python modules find each other relative to
# themselves, so any prefix works (a temporary one, a virtual environment).
set(CMAKE_INSTALL_RPATH "$ORIGIN")
option(BUILD_TESTING "Build Slicemap's tests" ON)
option(BUILD_SHARED_LIBS "Build shared libraries (the Python modules need them)" ON)
option(SLICEMAP_WRAP_PYTHON "Wrap Slicemap for Python" ON)
option(SLICEMAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (C++ tests only: see scripts/run-sanitizers.sh)" OFF)
if (SLICEMAP_SANITIZE)
  if (SLICEMAP_WRAP_PYTHON)
    message(FATAL_ERROR "SLICEMAP_SANITIZE needs SLICEMAP_WRAP_PYTHON=OFF: Debian's Python cannot load sanitized modules.")
  endif ()
  set(slicemap_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_compile_options(${slicemap_sanitize_flags})
  add_link_options(${slicemap_sanitize_flags})
endif ()

# VTK 9.1 is the floor; newer releases work through the same module API.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonSystem CommonTransforms
  FiltersCore FiltersGeneral FiltersSources FiltersModeling ImagingStencil
  IOCore IOGeometry IOPLY IOXML IOImage IOLegacy
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2
  InteractionStyle TestingRendering
  OPTIONAL_COMPONENTS WrappingPythonCore Python)

if (BUILD_TESTING)
  include(CTest)
  include(ExternalData)
  # Baselines are ordinary files in the tree; nothing is downloaded.
  set(ExternalData_URL_TEMPLATES "file:///nonexistent/%(algo)/%(hash)")
  include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/SlicemapTesting.cmake")
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()

vtk_module_find_modules(slicemap_module_files "${CMAKE_CURRENT_SOURCE_DIR}")
vtk_module_scan(
  MODULE_FILES      ${slicemap_module_files}
  REQUEST_MODULES   Slicemap::CommonSlicemap Slicemap::RenderingSlicemapCore Slicemap::RenderingSlicemap
                    Slicemap::FiltersSlicemapCore
                    Slicemap::FiltersSlicemap Slicemap::FiltersSlicemapExact Slicemap::FiltersSlicemapAuto
                    Slicemap::IOSlicemapGeometry Slicemap::IOSlicemapOpenVDB
  PROVIDES_MODULES  slicemap_modules
  ENABLE_TESTS      "${BUILD_TESTING}")

if (SLICEMAP_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  vtk_module_python_default_destination(slicemap_python_destination)
  set(SLICEMAP_PYTHON_DESTINATION "${slicemap_python_destination}" CACHE STRING
    "Where the slicemap Python package is installed, relative to the prefix")
  file(RELATIVE_PATH slicemap_python_to_lib "/prefix/${SLICEMAP_PYTHON_DESTINATION}/slicemap"
    "/prefix/${CMAKE_INSTALL_LIBDIR}")
  list(APPEND CMAKE_INSTALL_RPATH "$ORIGIN/${slicemap_python_to_lib}")
endif ()

set(slicemap_test_output "${CMAKE_BINARY_DIR}/Testing/Temporary")
vtk_module_build(
  MODULES             ${slicemap_modules}
  INSTALL_EXPORT      Slicemap
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/slicemap"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/Slicemap"
  LIBRARY_NAME_SUFFIX ""
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "0"
  TEST_DIRECTORY_NAME "Testing"
  TEST_DATA_TARGET    SlicemapData
  TEST_OUTPUT_DIRECTORY "${slicemap_test_output}")

# The CMake package: find_package(Slicemap) after `cmake --install`.
include(CMakePackageConfigHelpers)
set(slicemap_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/Slicemap")
file(RELATIVE_PATH slicemap_config_to_prefix "/prefix/${slicemap_cmake_destination}" "/prefix")
if (NOT SLICEMAP_PYTHON_DESTINATION)
  set(SLICEMAP_PYTHON_DESTINATION "")
endif ()
configure_file(CMake/SlicemapConfig.cmake.in
  "${CMAKE_BINARY_DIR}/CMakeFiles/SlicemapConfig.cmake" @ONLY)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/CMakeFiles/SlicemapConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/CMakeFiles/SlicemapConfig.cmake"
  "${CMAKE_BINARY_DIR}/CMakeFiles/SlicemapConfigVersion.cmake"
  DESTINATION "${slicemap_cmake_destination}")

if (SLICEMAP_WRAP_PYTHON)
  if (NOT TARGET VTK::WrappingPythonCore)
    message(FATAL_ERROR "SLICEMAP_WRAP_PYTHON needs VTK built with Python (python3-vtk9).")
  endif ()
  vtk_module_wrap_python(
    MODULES               ${slicemap_modules}
    TARGET                Slicemap::Python
    INSTALL_EXPORT        SlicemapPython
    PYTHON_PACKAGE        "slicemap"
    MODULE_DESTINATION    "${SLICEMAP_PYTHON_DESTINATION}"
    CMAKE_DESTINATION     "${CMAKE_INSTALL_LIBDIR}/cmake/Slicemap"
    LIBRARY_DESTINATION   "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC          OFF)
  add_subdirectory(Wrapping/Python)
endif ()

# API documentation from the headers: `cmake --build build --target doc`.
find_program(SLICEMAP_DOXYGEN doxygen)
if (SLICEMAP_DOXYGEN)
  set(SLICEMAP_DOC_OUTPUT "${CMAKE_BINARY_DIR}/docs")
  configure_file(docs/Doxyfile.in "${CMAKE_BINARY_DIR}/docs/Doxyfile" @ONLY)
  file(GLOB slicemap_doc_pictures "${CMAKE_SOURCE_DIR}/docs/*.png")
  add_custom_target(doc
    COMMAND "${SLICEMAP_DOXYGEN}" "${CMAKE_BINARY_DIR}/docs/Doxyfile"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${SLICEMAP_DOC_OUTPUT}/html/docs"
    COMMAND "${CMAKE_COMMAND}" -E copy ${slicemap_doc_pictures} "${SLICEMAP_DOC_OUTPUT}/html/docs"
    COMMAND "${CMAKE_COMMAND}" -E echo "API documentation: ${SLICEMAP_DOC_OUTPUT}/html/index.html"
    WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}"
    COMMENT "Doxygen: API documentation from the headers"
    VERBATIM)
  if (BUILD_TESTING)
    # The one command works, the pages document the options (macros expanded),
    # and Doxygen warned of nothing (unresolved links included).
    add_test(NAME Slicemap::Documentation-Doxygen
      COMMAND /bin/sh -c "\"$0\" --build \"$1\" --target doc && grep -q SetGridTypeToFog \"$2/classvtkSlicemapOpenVDBWriter.html\" && grep -q SetDimensions \"$2/classvtkSlicemapVoxelizerBase.html\" && grep -q slicemap-demo.png \"$2/index.html\" && test -f \"$2/docs/slicemap-demo.png\" && { ! test -s \"$3\" || { cat \"$3\"; false; }; }"
        "${CMAKE_COMMAND}" "${CMAKE_BINARY_DIR}" "${SLICEMAP_DOC_OUTPUT}/html"
        "${SLICEMAP_DOC_OUTPUT}/doxygen-warnings.txt")
    set_tests_properties(Slicemap::Documentation-Doxygen PROPERTIES
      LABELS "Slicemap::Documentation")
  endif ()
endif ()

if (BUILD_TESTING)
  ExternalData_add_target(SlicemapData)
  # The C++ helpers the modules' tests link (SlicemapTestHelpers).
  add_subdirectory(Testing/Cxx)
  add_subdirectory(Testing/Install)
  add_subdirectory(Testing/Documentation)
  if (SLICEMAP_WRAP_PYTHON)
    add_subdirectory(Testing/Bundle)
  endif ()
endif ()
