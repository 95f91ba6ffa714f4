// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Conservative mode against the exact triangle-box reference (CGAL::do_intersect
// of each triangle with each voxel's closed Iso_cuboid_3), on CGAL's meshes and
// generated shapes, all three axes, several passes and tiles.
//
// Documented behaviour: the GPU dilates every voxel box by about 1e-3 voxel so
// that float rounding never drops a touching triangle. Zero false negatives
// are required; false positives (voxels within the margin of a triangle) are
// reported and must stay under 1% of the exact count. The exact reference is
// also checked for consistency: every exact surface voxel (any axis) is a
// conservative voxel.
#include "SlicemapTestUtilities.h"

#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapGPUVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkTriangleFilter.h"

#include <cstdio>
#include <string>
#include <vector>

namespace
{
struct Case
{
  std::string Mesh;
  vtkSmartPointer<vtkPolyData> Data;
  int Dims[3];
  int Axis;
  int TileLimit = 0;
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
};

// Every case of the table; empty when a CGAL mesh could not be read.
std::vector<Case> MakeCases(int argc, char* argv[])
{
  const auto bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  const auto armadillo = SlicemapTest::ReadCGALMesh(argc, argv, "armadillo");
  const auto lion = SlicemapTest::ReadCGALMesh(argc, argv, "lion");
  const auto dragon = SlicemapTest::ReadCGALMesh(argc, argv, "ChineseDragon-10kv");
  const auto elephant = SlicemapTest::ReadCGALMesh(argc, argv, "elephant");
  const auto holes = SlicemapTest::ReadCGALMesh(argc, argv, "holes");
  if (bunny->GetNumberOfCells() == 0 || armadillo->GetNumberOfCells() == 0 ||
    lion->GetNumberOfCells() == 0 || dragon->GetNumberOfCells() == 0 ||
    elephant->GetNumberOfCells() == 0 || holes->GetNumberOfCells() == 0)
  {
    return {};
  }
  const auto sphere = SlicemapTest::MakeSphere(1.0, 40);
  const auto torus = SlicemapTest::RandomlyPlaced(SlicemapTest::MakeTorus(1.0, 0.35, 48), 11);
  // A box whose faces lie exactly on voxel faces (x, y) and centers (z) of
  // the grid below: every face touches two layers of closed boxes.
  vtkNew<vtkCubeSource> cubeSource;
  cubeSource->SetBounds(-0.5, 0.5, -0.25, 0.75, -0.3125, 0.3125);
  vtkNew<vtkTriangleFilter> cubeTriangles;
  cubeTriangles->SetInputConnection(cubeSource->GetOutputPort());
  cubeTriangles->Update();
  vtkSmartPointer<vtkPolyData> cube = cubeTriangles->GetOutput();
  return {
    { "bunny00", bunny, { 128, 128, 128 }, 2 },
    { "bunny00", bunny, { 97, 64, 80 }, 0 },
    { "armadillo", armadillo, { 96, 80, 72 }, 1 },
    { "lion", lion, { 128, 128, 128 }, 0 },
    { "ChineseDragon-10kv", dragon, { 100, 70, 50 }, 2 },
    { "elephant", elephant, { 64, 64, 64 }, 1 },
    { "holes", holes, { 64, 64, 64 }, 2 },
    { "sphere", sphere, { 33, 47, 61 }, 0 },
    { "torus", torus, { 64, 64, 64 }, 1 },
    // two passes (the second partial), and 16 x 16 tiles
    { "bunny00", bunny, { 24, 20, 1100 }, 2 },
    { "torus", torus, { 45, 30, 29 }, 1, 16 },
    { "grid-aligned box", cube, { 16, 16, 16 }, 2, 0, { -1, 1, -1, 1, -1, 1 } },
    { "grid-aligned box", cube, { 16, 16, 16 }, 0, 0, { -1, 1, -1, 1, -1, 1 } },
  };
}

// The exact surface (one axis) of `c` on the grid `bounds`.
std::vector<unsigned char> ExactSurface(const Case& c, const double bounds[6])
{
  vtkNew<vtkSlicemapExactVoxelizer> exactSurface;
  exactSurface->SetFillRuleToParity();
  exactSurface->SetModeToSurface();
  exactSurface->SetInputData(c.Data);
  exactSurface->SetDimensions(c.Dims[0], c.Dims[1], c.Dims[2]);
  exactSurface->SetSlicingAxis(c.Axis);
  exactSurface->SetModelBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  exactSurface->Update();
  return SlicemapTest::Occupancy(exactSurface->GetOutput());
}

// One row of the table; returns whether the case failed.
bool RunCase(vtkSlicemapVoxelizer* gpu, const Case& c)
{
  gpu->SetDimensions(c.Dims[0], c.Dims[1], c.Dims[2]);
  gpu->SetSlicingAxis(c.Axis);
  gpu->SetModelBounds(c.Bounds[0], c.Bounds[1], c.Bounds[2], c.Bounds[3], c.Bounds[4], c.Bounds[5]);
  gpu->GetGPUVoxelizer()->SetTileSizeLimit(c.TileLimit);
  gpu->SetInputData(c.Data);
  gpu->Update();
  const std::vector<unsigned char> mine = SlicemapTest::Occupancy(gpu->GetOutput());
  double bounds[6];
  gpu->GetGridBounds(bounds);
  const std::vector<unsigned char> exact = SlicemapTest::Exact(c.Data, gpu, bounds);
  const std::vector<unsigned char> surface = ExactSurface(c, bounds);
  if (mine.empty() || mine.size() != exact.size() || surface.size() != exact.size())
  {
    std::printf("%s: no output or a size mismatch\n", c.Mesh.c_str());
    return true;
  }
  long long exactCount = 0, mineCount = 0, fn = 0, fp = 0, surfaceIn = 0, surfaceOut = 0;
  for (size_t i = 0; i < exact.size(); ++i)
  {
    exactCount += exact[i] != 0;
    mineCount += mine[i] != 0;
    fn += exact[i] && !mine[i];
    fp += mine[i] && !exact[i];
    surfaceIn += surface[i] && exact[i];
    surfaceOut += surface[i] && !exact[i];
  }
  char dims[32];
  std::snprintf(dims, sizeof(dims), "%dx%dx%d", c.Dims[0], c.Dims[1], c.Dims[2]);
  const bool bad = fn != 0 || fp > exactCount / 100 || exactCount == 0 || surfaceOut != 0;
  std::printf("%-20s %-14s %-4c %9lld %9lld %6lld %6lld %8.1f%%%s\n", c.Mesh.c_str(), dims,
    "xyz"[c.Axis], exactCount, mineCount, fn, fp, exactCount ? 100.0 * surfaceIn / exactCount : 0.0,
    bad ? "  <-- FAIL" : "");
  if (surfaceOut != 0)
  {
    std::printf("  %lld exact surface voxels are not conservative voxels\n", surfaceOut);
  }
  return bad;
}
}

int TestSlicemapConservative(int argc, char* argv[])
{
  const std::vector<Case> cases = MakeCases(argc, argv);
  if (cases.empty())
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkSlicemapVoxelizer> gpu;
  gpu->SetFillRuleToParity();
  gpu->SetModeToConservative();
  int failures = 0;
  std::printf("%-20s %-14s %-4s %9s %9s %6s %6s %9s %s\n", "mesh", "dims", "axis", "exact", "gpu",
    "FN", "FP", "surface%", "(of the conservative shell a 1-axis surface covers)");
  for (const Case& c : cases)
  {
    failures += RunCase(gpu, c);
  }
  if (failures)
  {
    std::printf("%d case(s) failed\n", failures);
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
