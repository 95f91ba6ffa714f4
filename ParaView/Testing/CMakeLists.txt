# The ParaView flavour's tests, run with this build's wrappers (bin/) and,
# for the comparisons, with Debian's python3 and the VTK 9.1 build's slicemap
# package (SLICEMAP_VTK_BUILD_DIR, built by scripts/setup.sh).
set(SLICEMAP_VTK_BUILD_DIR "${CMAKE_SOURCE_DIR}/../build" CACHE PATH
  "The VTK 9.1 build of Slicemap: its test meshes (Data/meshes) and its Python package")
find_program(SLICEMAP_MPIEXEC NAMES mpiexec mpirun DOC "MPI's launcher (openmpi-bin)")
set(slicemap_vtk_python /usr/bin/python3)
# That build's package, where its own cache says it is (setup.sh: lib/python3.X/dist-packages):
# never the copy installed in /usr/local, which may be older.
load_cache("${SLICEMAP_VTK_BUILD_DIR}" READ_WITH_PREFIX slicemap_vtk_ SLICEMAP_PYTHON_DESTINATION)
if (NOT slicemap_vtk_SLICEMAP_PYTHON_DESTINATION)
  message(FATAL_ERROR "${SLICEMAP_VTK_BUILD_DIR} is not a VTK 9.1 build of Slicemap "
    "(no SLICEMAP_PYTHON_DESTINATION in its CMakeCache.txt): run scripts/setup.sh first")
endif ()
set(slicemap_vtk_pythonpath
  "${SLICEMAP_VTK_BUILD_DIR}/${slicemap_vtk_SLICEMAP_PYTHON_DESTINATION}")
set(slicemap_mesh "${SLICEMAP_VTK_BUILD_DIR}/Data/meshes/bunny00.off")
set(slicemap_output "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(slicemap_scripts "${CMAKE_CURRENT_SOURCE_DIR}/Python")
set(slicemap_bin "${CMAKE_BINARY_DIR}/bin")
file(MAKE_DIRECTORY "${slicemap_output}")

# slicemap_paraview_test(<name> [FIXTURES_SETUP|FIXTURES_REQUIRED <fixture>]
#   COMMAND <command>...)
function (slicemap_paraview_test name)
  cmake_parse_arguments(PARSE_ARGV 1 test "" "FIXTURES_SETUP;FIXTURES_REQUIRED" "COMMAND")
  # with_display.py: a connection held for the whole test (xvfb-run's server
  # resets when its last client leaves, refusing the next rank's window).
  add_test(NAME "SlicemapParaView::${name}" COMMAND
    "${slicemap_vtk_python}" "${slicemap_scripts}/with_display.py" ${test_COMMAND})
  set_tests_properties("SlicemapParaView::${name}" PROPERTIES
    LABELS "SlicemapParaView"
    FIXTURES_SETUP "${test_FIXTURES_SETUP}"
    FIXTURES_REQUIRED "${test_FIXTURES_REQUIRED}"
    SKIP_RETURN_CODE 77
    # OpenMPI refuses root (a CI container) unless told.
    ENVIRONMENT "PYTHONPATH=${slicemap_vtk_pythonpath};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    # VTK errors: "ERROR: " from Debian's VTK, "ERR|" from ParaView's log.
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: |ERR\\||Traceback")
endfunction ()

# pvpython and the VTK 9.1 build give the same voxels on bunny00.
slicemap_paraview_test(Voxelize FIXTURES_SETUP SlicemapParaViewVolumes COMMAND
  "${slicemap_bin}/pvpython" "${slicemap_scripts}/TestParaViewVoxelize.py"
  "${SLICEMAP_PARAVIEW_PLUGIN}" "${slicemap_mesh}" "${slicemap_output}")
slicemap_paraview_test(MatchesVTK FIXTURES_REQUIRED SlicemapParaViewVolumes COMMAND
  "${slicemap_vtk_python}" "${slicemap_scripts}/TestParaViewMatchesVTK.py"
  "${slicemap_mesh}" "${slicemap_output}")

# The image baseline of a pvpython render of the voxelized volume.
slicemap_paraview_test(Render COMMAND
  "${slicemap_bin}/pvpython" "${slicemap_scripts}/TestParaViewRender.py"
  "${SLICEMAP_PARAVIEW_PLUGIN}" "${slicemap_mesh}" "${slicemap_output}")

# Transmittance shadows in pvpython: the render pass from slicemap_paraview
# (the modules wrapped against ParaView's VTK) against its baseline image.
slicemap_paraview_test(RenderPass COMMAND
  "${slicemap_bin}/pvpython" "${slicemap_scripts}/TestParaViewRenderPass.py" "${slicemap_output}")

# pvbatch under MPI: one rank, then two, and the two .pvti compared.
set(slicemap_distributed "${CMAKE_SOURCE_DIR}/../Examples/ParaView/voxelize_distributed.py")
foreach (ranks IN ITEMS 1 2)
  slicemap_paraview_test(pvbatch-${ranks} FIXTURES_SETUP SlicemapParaViewPieces COMMAND
    "${SLICEMAP_MPIEXEC}" -n ${ranks} --oversubscribe "${slicemap_bin}/pvbatch"
    "${slicemap_distributed}" "${slicemap_mesh}" "${slicemap_output}/pieces-${ranks}.pvti"
    --dimensions 64 64 64 --mode Solid --plugin "${SLICEMAP_PARAVIEW_PLUGIN}")
endforeach ()
slicemap_paraview_test(Pieces FIXTURES_REQUIRED SlicemapParaViewPieces COMMAND
  "${slicemap_vtk_python}" "${slicemap_scripts}/TestParaViewPieces.py"
  "${slicemap_output}/pieces-1.pvti" "${slicemap_output}/pieces-2.pvti" 2)

# The "Render View (Slicemap)": its effects against baselines (and shadows
# off or a wrong colour failing them), selection, bad input, a state file
# saved, then loaded back by a fresh pvpython.
set(slicemap_view_test "${slicemap_scripts}/TestParaViewSlicemapView.py")
slicemap_paraview_test(SlicemapView FIXTURES_SETUP SlicemapParaViewState COMMAND
  "${slicemap_bin}/pvpython" "${slicemap_view_test}" "${SLICEMAP_PARAVIEW_PLUGIN}" "${slicemap_output}")
slicemap_paraview_test(SlicemapViewState FIXTURES_REQUIRED SlicemapParaViewState COMMAND
  "${slicemap_bin}/pvpython" "${slicemap_view_test}" "${SLICEMAP_PARAVIEW_PLUGIN}" "${slicemap_output}"
  load-state)
# The view in client-server: pvpython connected to a pvserver, rendered by the
# client and by the server.
slicemap_paraview_test(SlicemapView-client-server COMMAND
  "${slicemap_vtk_python}" "${slicemap_scripts}/TestParaViewSlicemapViewClientServer.py"
  "${slicemap_bin}/pvserver" "${slicemap_bin}/pvpython" "${SLICEMAP_PARAVIEW_PLUGIN}"
  "${slicemap_output}")
# The view under pvbatch with IceT: one rank and two give the baseline.
foreach (ranks IN ITEMS 1 2)
  slicemap_paraview_test(SlicemapView-pvbatch-${ranks} COMMAND
    "${SLICEMAP_MPIEXEC}" -n ${ranks} --oversubscribe "${slicemap_bin}/pvbatch"
    "${slicemap_scripts}/TestParaViewSlicemapViewParallel.py" "${SLICEMAP_PARAVIEW_PLUGIN}"
    "${slicemap_output}")
endforeach ()
