// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Solid volumes against vtkMassProperties within the discretization bound:
// the voxelized solid differs from the true one only in voxels the surface
// passes through, all within half a voxel diagonal of the surface, so
// |V_voxels - V| <= area * diagonal / 2 at every resolution.
#include "SlicemapTestUtilities.h"

#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSlicemapVoxelizer.h"

#include <cmath>
#include <cstdio>

int TestSlicemapMassProperties(int argc, char* argv[])
{
  struct Mesh
  {
    const char* Name;
    vtkSmartPointer<vtkPolyData> Data;
  };
  Mesh meshes[] = {
    { "bunny00", SlicemapTest::ReadCGALMesh(argc, argv, "bunny00") },
    { "armadillo", SlicemapTest::ReadCGALMesh(argc, argv, "armadillo") },
    { "torus", SlicemapTest::MakeTorus(1.0, 0.3, 64) },
  };
  vtkNew<vtkSlicemapVoxelizer> gpu;
  gpu->SetFillRuleToParity();
  gpu->SetModeToSolid();
  int failures = 0;
  std::printf("%-10s %6s %14s %14s %10s %10s\n", "mesh", "n", "volume", "voxels", "error", "bound");
  for (const Mesh& m : meshes)
  {
    vtkNew<vtkMassProperties> mass;
    mass->SetInputData(m.Data);
    mass->Update();
    const double volume = mass->GetVolume();
    const double area = mass->GetSurfaceArea();
    for (int n : { 32, 64, 128, 256 })
    {
      gpu->SetInputData(m.Data);
      gpu->SetDimensions(n, n, n);
      gpu->Update();
      double bounds[6];
      gpu->GetGridBounds(bounds);
      double voxel = 1.0, diagonal = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        const double s = (bounds[2 * a + 1] - bounds[2 * a]) / n;
        voxel *= s;
        diagonal += s * s;
      }
      diagonal = std::sqrt(diagonal);
      const double estimate = gpu->GetNumberOfOccupiedVoxels() * voxel;
      const double error = std::fabs(estimate - volume);
      const double bound = 0.5 * area * diagonal;
      std::printf(
        "%-10s %6d %14.6g %14.6g %10.3g %10.3g\n", m.Name, n, volume, estimate, error, bound);
      if (!(error <= bound))
      {
        std::printf("  FAILED\n");
        ++failures;
      }
    }
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
