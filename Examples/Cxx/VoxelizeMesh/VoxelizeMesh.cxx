// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Voxelize a mesh (.off) solid on the GPU and with the exact CGAL reference,
// write the GPU volume as OpenVDB, and print both voxel counts:
//   VoxelizeMesh MESH.off NX NY NZ [OUTPUT.vdb]
// Exit status 0 when the two agree, 1 when they do not, 2 on bad input.
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapOFFReader.h"
#include "vtkSlicemapOpenVDBWriter.h"
#include "vtkSlicemapVoxelizer.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 5)
  {
    std::cerr << "usage: " << argv[0] << " MESH.off NX NY NZ [OUTPUT.vdb]\n";
    return 2;
  }
  vtkNew<vtkSlicemapOFFReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  if (reader->GetOutput()->GetNumberOfCells() == 0)
  {
    std::cerr << argv[1] << ": no mesh read\n";
    return 2;
  }
  const int dims[3] = { std::atoi(argv[2]), std::atoi(argv[3]), std::atoi(argv[4]) };

  vtkNew<vtkSlicemapVoxelizer> gpu; // GPU slicemap; a headless EGL context of its own
  gpu->SetInputConnection(reader->GetOutputPort());
  gpu->SetDimensions(dims);
  gpu->SetModeToSolid();
  gpu->SetSlicingAxisToY();
  gpu->Update();

  vtkNew<vtkSlicemapExactVoxelizer> exact; // same grid, exact predicates
  exact->SetInputConnection(reader->GetOutputPort());
  exact->SetDimensions(dims);
  exact->SetModeToSolid();
  exact->SetSlicingAxisToY();
  exact->Update();

  if (argc > 5)
  {
    vtkNew<vtkSlicemapOpenVDBWriter> writer;
    writer->SetInputConnection(gpu->GetOutputPort());
    writer->SetFileName(argv[5]);
    if (!writer->Write())
    {
      return 2;
    }
  }
  std::cout << "triangles " << gpu->GetNumberOfTriangles() << " gpu "
            << gpu->GetNumberOfOccupiedVoxels() << " exact " << exact->GetNumberOfOccupiedVoxels()
            << " seconds " << gpu->GetStageSeconds("voxelize") << "\n";
  return gpu->GetNumberOfOccupiedVoxels() == exact->GetNumberOfOccupiedVoxels() ? 0 : 1;
}
