cmake_minimum_required(VERSION 3.13)
project(Slicemap VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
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
  IOGeometry IOPLY IOXML IOImage IOLegacy
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2
  InteractionStyle TestingRendering
  OPTIONAL_COMPONENTS WrappingPythonCore Python)

if (BUILD_TESTING)
  include(CTest)
  include(ExternalData)
  # Baselines are ordinary files in the tree; nothing is downloaded.
  set(ExternalData_URL_TEMPLATES "file:///nonexistent/%(algo)/%(hash)")
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()

vtk_module_find_modules(slicemap_module_files "${CMAKE_CURRENT_SOURCE_DIR}")
vtk_module_scan(
  MODULE_FILES      ${slicemap_module_files}
  REQUEST_MODULES   Slicemap::RenderingSlicemap Slicemap::FiltersSlicemap Slicemap::IOSlicemapGeometry
  PROVIDES_MODULES  slicemap_modules
  ENABLE_TESTS      "${BUILD_TESTING}")

if (SLICEMAP_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  vtk_module_python_default_destination(slicemap_python_destination)
  set(SLICEMAP_PYTHON_DESTINATION "${slicemap_python_destination}" CACHE STRING
    "Where the slicemap Python package is installed, relative to the prefix")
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

if (BUILD_TESTING)
  ExternalData_add_target(SlicemapData)
endif ()
