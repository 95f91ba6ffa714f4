# A project outside Slicemap's tree that uses an installed Slicemap:
#   cmake -S Examples/Cxx/VoxelizeMesh -B build-example -DCMAKE_PREFIX_PATH=/usr/local
#   cmake --build build-example && build-example/VoxelizeMesh mesh.off 128 128 128
cmake_minimum_required(VERSION 3.13)
project(VoxelizeMesh LANGUAGES CXX)

find_package(Slicemap REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel RenderingOpenGL2)

add_executable(VoxelizeMesh VoxelizeMesh.cxx)
target_link_libraries(VoxelizeMesh PRIVATE
  Slicemap::FiltersSlicemap Slicemap::FiltersSlicemapExact Slicemap::IOSlicemapGeometry
  Slicemap::IOSlicemapOpenVDB
  VTK::CommonCore VTK::CommonDataModel)
target_compile_features(VoxelizeMesh PRIVATE cxx_std_17)
vtk_module_autoinit(TARGETS VoxelizeMesh MODULES VTK::RenderingOpenGL2 Slicemap::FiltersSlicemap)
