# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# Run by ctest: see CMakeLists.txt next to this file.
function (run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT code EQUAL 0)
    message(FATAL_ERROR "${what} failed (${code}):\n${out}\n${err}")
  endif ()
  set(output "${out}" PARENT_SCOPE)
endfunction ()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
run("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
foreach (file
    lib/cmake/Slicemap/SlicemapConfig.cmake lib/cmake/Slicemap/SlicemapConfigVersion.cmake
    lib/cmake/Slicemap/Slicemap-targets.cmake include/slicemap/vtkSlicemapVoxelizer.h
    include/slicemap/vtkSlicemapOpenVDBWriter.h bin/slicemap
    "${PYTHON_DESTINATION}/slicemap/__init__.py" "${PYTHON_DESTINATION}/slicemap/simple.py")
  if (NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif ()
endforeach ()

# The consumer: find_package(Slicemap), build, run (GPU equals the exact
# reference on this grid: its exit status says so).
run("configuring the example" "${CMAKE_COMMAND}" -S "${EXAMPLE_DIR}" -B "${WORK_DIR}/example"
  -G "${GENERATOR}" "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}" "-DCMAKE_PREFIX_PATH=${prefix}"
  -DCMAKE_BUILD_TYPE=Release)
run("building the example" "${CMAKE_COMMAND}" --build "${WORK_DIR}/example" -j 2)
run("running the example" "${WORK_DIR}/example/VoxelizeMesh" "${MESH}" 97 64 80
  "${WORK_DIR}/bunny.vdb")
message(STATUS "example: ${output}")
if (NOT output MATCHES "triangles 75408 gpu ([0-9]+) exact ([0-9]+)" OR
    NOT CMAKE_MATCH_1 EQUAL CMAKE_MATCH_2 OR CMAKE_MATCH_1 LESS 100000)
  message(FATAL_ERROR "unexpected example output: ${output}")
endif ()
if (NOT EXISTS "${WORK_DIR}/bunny.vdb")
  message(FATAL_ERROR "the example wrote no .vdb")
endif ()

# The installed Python package, from the prefix alone (not the build tree).
set(python_path "${prefix}/${PYTHON_DESTINATION}")
run("importing the installed package" "${CMAKE_COMMAND}" -E env "PYTHONPATH=${python_path}"
  "${PYTHON}" -c "import slicemap.simple\nprint(slicemap.__file__)")
string(FIND "${output}" "${prefix}" at)
if (NOT at EQUAL 0)
  message(FATAL_ERROR "slicemap was imported from ${output}, not from ${prefix}")
endif ()
# The command imports the package installed with it, whatever else is on
# sys.path: a decoy slicemap package first on PYTHONPATH must not be seen.
file(WRITE "${WORK_DIR}/decoy/slicemap/__init__.py"
  "raise ImportError('the decoy slicemap package was imported')\n")
run("the installed slicemap command" "${CMAKE_COMMAND}" -E env "PYTHONPATH=${WORK_DIR}/decoy"
  "${prefix}/bin/slicemap" voxelize "${MESH}" -o "${WORK_DIR}/bunny-cli.vdb" --dims 97 64 80
  --mode solid --axis y --stats)
if (NOT output MATCHES "\"occupied_voxels\": ${CMAKE_MATCH_1},")
  message(FATAL_ERROR "the command's count differs from the example's ${CMAKE_MATCH_1}: ${output}")
endif ()
file(REMOVE_RECURSE "${WORK_DIR}")
