// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// GPU slicemap against the exact CGAL reference on the same grid: real CGAL
// meshes and generated shapes, cubic and non-cubic grids, more than 1024
// slices (several passes), tiled images, both modes, all three axes.
//
// Tie tolerance: a disagreeing voxel is excused only when the exact answer on
// the grid moved by 1/100 voxel along x, y or z is the GPU's (llvmpipe snaps
// vertices to 1/256 pixel). Every other disagreement fails the test.
#include "SlicemapTestUtilities.h"

#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSlicemapGPUVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
constexpr double TieFraction = 0.01;

struct Case
{
  std::string Mesh;
  vtkSmartPointer<vtkPolyData> Data;
  int Dims[3];
  int Axis;
  int Mode;
  int TileLimit = 0;
  double Padding = 1.0; // BoundsPadding: 0 = the input's tight bounds
};

// Every case of the table; empty when a CGAL mesh could not be read.
std::vector<Case> MakeCases(int argc, char* argv[])
{
  const auto bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  const auto armadillo = SlicemapTest::ReadCGALMesh(argc, argv, "armadillo");
  const auto lion = SlicemapTest::ReadCGALMesh(argc, argv, "lion");
  const auto dragon = SlicemapTest::ReadCGALMesh(argc, argv, "ChineseDragon-10kv");
  const auto sphere = SlicemapTest::MakeSphere(1.0, 40);
  const auto torus = SlicemapTest::RandomlyPlaced(SlicemapTest::MakeTorus(1.0, 0.35, 48), 7);
  vtkNew<vtkLoopSubdivisionFilter> subdivide; // 1.2 million triangles
  subdivide->SetInputData(bunny);
  subdivide->SetNumberOfSubdivisions(2);
  subdivide->Update();
  vtkSmartPointer<vtkPolyData> denseBunny = subdivide->GetOutput();
  if (bunny->GetNumberOfCells() == 0 || armadillo->GetNumberOfCells() == 0 ||
    lion->GetNumberOfCells() == 0 || dragon->GetNumberOfCells() == 0)
  {
    return {};
  }
  const int S = vtkSlicemapVoxelizer::SURFACE, V = vtkSlicemapVoxelizer::SOLID;
  // lion and the dragon have boundary edges: surface mode only.
  return {
    { "bunny00", bunny, { 64, 64, 64 }, 2, V },
    { "bunny00", bunny, { 64, 64, 64 }, 2, S },
    { "bunny00", bunny, { 97, 64, 300 }, 0, V },
    { "bunny00", bunny, { 97, 64, 300 }, 1, S },
    { "armadillo", armadillo, { 80, 96, 72 }, 1, V },
    { "armadillo", armadillo, { 128, 128, 128 }, 2, S },
    { "lion", lion, { 96, 96, 96 }, 0, S },
    { "lion", lion, { 64, 128, 48 }, 2, S },
    { "ChineseDragon-10kv", dragon, { 100, 70, 50 }, 1, S },
    { "ChineseDragon-10kv", dragon, { 128, 128, 128 }, 2, S },
    { "sphere", sphere, { 33, 47, 61 }, 0, V },
    { "sphere", sphere, { 33, 47, 61 }, 1, V },
    { "sphere", sphere, { 33, 47, 61 }, 2, S },
    { "torus", torus, { 64, 64, 64 }, 2, V },
    { "torus", torus, { 64, 64, 64 }, 0, S },
    { "bunny00", bunny, { 512, 512, 512 }, 2, V },
    { "bunny00", bunny, { 384, 300, 256 }, 1, S },
    { "bunny00 x16", denseBunny, { 256, 256, 256 }, 0, V },
    { "bunny00 x16", denseBunny, { 200, 256, 180 }, 2, S },
    // more than 1024 slices: two passes, the second partial
    { "sphere", sphere, { 24, 20, 1100 }, 2, V },
    { "bunny00", bunny, { 1500, 24, 20 }, 0, V },
    { "torus", torus, { 20, 1300, 24 }, 1, S },
    // tiles of 16 x 16 pixels, unaligned with the image
    { "bunny00", bunny, { 50, 37, 40 }, 2, V, 16 },
    { "torus", torus, { 45, 30, 29 }, 1, S, 16 },
    // tight bounds: the grid is the input's bounding box
    { "bunny00", bunny, { 64, 64, 64 }, 2, V, 0, 0.0 },
    { "torus", torus, { 40, 50, 30 }, 0, S, 0, 0.0 },
  };
}

// BoundsPadding 0: the grid bounds are the input's, to 1e-12 of its extent.
// Returns the number of bounds that are not.
int CheckTightBounds(vtkSlicemapVoxelizer* gpu, const Case& c)
{
  int failures = 0;
  double grid[6], input[6];
  gpu->GetGridBounds(grid);
  c.Data->GetBounds(input);
  for (int i = 0; i < 6; ++i)
  {
    if (std::abs(grid[i] - input[i]) > 1e-12 * (input[2 * (i / 2) + 1] - input[2 * (i / 2)]))
    {
      std::printf(
        "tight bounds: grid bound %d is %.17g, the input's %.17g\n", i, grid[i], input[i]);
      ++failures;
    }
  }
  return failures;
}

// One row of the table; returns the number of failed checks of the case.
int RunCase(vtkSlicemapVoxelizer* gpu, const Case& c)
{
  const int V = vtkSlicemapVoxelizer::SOLID;
  gpu->SetDimensions(c.Dims[0], c.Dims[1], c.Dims[2]);
  gpu->SetSlicingAxis(c.Axis);
  gpu->SetMode(c.Mode);
  gpu->GetGPUVoxelizer()->SetTileSizeLimit(c.TileLimit);
  gpu->SetBoundsPadding(c.Padding);
  const SlicemapTest::Comparison r = SlicemapTest::CompareWithExact(gpu, c.Data, TieFraction);
  int failures = c.Padding == 0.0 ? CheckTightBounds(gpu, c) : 0;
  char dims[32];
  std::snprintf(dims, sizeof(dims), "%dx%dx%d", c.Dims[0], c.Dims[1], c.Dims[2]);
  std::printf("%-20s %-16s %-4c %-8s %10lld %10lld %8lld %6lld%s\n", c.Mesh.c_str(), dims,
    "xyz"[c.Axis], c.Mode == V ? "solid" : "surface", static_cast<long long>(r.ExactOccupied),
    static_cast<long long>(r.GPUOccupied), static_cast<long long>(r.Disagreements),
    static_cast<long long>(r.Ties), r.NonTies() != 0 ? "  <-- FAIL" : "");
  if (r.Disagreements < 0 || r.NonTies() != 0 || r.ExactOccupied == 0)
  {
    ++failures;
  }
  return failures;
}
}

int TestSlicemapAgainstExact(int argc, char* argv[])
{
  const std::vector<Case> cases = MakeCases(argc, argv);
  if (cases.empty())
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkSlicemapVoxelizer> gpu;
  gpu->SetFillRuleToParity(); // one context for every case
  int failures = 0;
  std::printf("%-20s %-16s %-4s %-8s %10s %10s %8s %6s\n", "mesh", "dims", "axis", "mode", "exact",
    "gpu", "differ", "ties");
  for (const Case& c : cases)
  {
    failures += RunCase(gpu, c);
  }
  if (failures)
  {
    std::printf("%d case(s) disagree with the exact reference outside ties\n", failures);
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
