// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The adaptive (deformed) grid against the exact CGAL reference.
//
// 1. Column ranges: the GPU's near and far depths (float, column space)
//    against the exact reference's (double, from each crossing's plane): the
//    largest difference, in uniform slices, must stay below 64 float ulps of
//    the largest grid size (column-space coordinates run up to it): 3.8e-6
//    slices times max(dims); measured 1e-5 to 7e-4 (for 1100 slices).
// 2. Occupancy: the exact reference on the GPU's own column ranges against
//    the GPU, with the tie rule of TestSlicemapAgainstExact (1/100 voxel
//    across the columns, 1/100 of the column's own slice along them); every
//    other disagreement fails. The exact reference on its own ranges is
//    reported too (the float ranges move slices by ~1e-6 of a slice).
// 3. The structured grid (output 2): one point a voxel, at its column's depth,
//    with the same occupancy; the packed output carries the ranges.
// 4. Solid volume (GetSolidVolume: each column's solid slices times its
//    slice thickness): the GPU's equals the exact reference's on the same
//    ranges (relative 1e-9, no voxel differs), and, as a sanity check, within
//    1% of vtkMassProperties (the columns sample the cross-section: 0.56% on
//    the 50 x 37-column bunny, 0.34% on the 20 x 24-column sphere, at most
//    0.07% on the others; column "volume"); the uniform grid's
//    volume is the voxel count times the voxel volume.
// 5. Refused combinations give errors: conservative, FuseAxes, bad ranges.
#include "SlicemapTestUtilities.h"

#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapGPUVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkStructuredGrid.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
constexpr double TieFraction = 0.01;
constexpr double RangeUlps = 64.0 * 0x1p-24; // times the largest grid size, in uniform slices

struct Case
{
  std::string Mesh;
  vtkSmartPointer<vtkPolyData> Data;
  int Dims[3];
  int Axis;
  int Mode;
  int TileLimit = 0;
};

std::string ErrorOf(vtkSlicemapVoxelizerBase* filter)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->Update();
  filter->RemoveObservers(vtkCommand::ErrorEvent);
  filter->GetExecutive()->RemoveObservers(vtkCommand::ErrorEvent);
  return observer->GetErrorMessage();
}

// Every case of the table; empty when a CGAL mesh could not be read.
std::vector<Case> MakeCases(int argc, char* argv[])
{
  const auto bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  const auto armadillo = SlicemapTest::ReadCGALMesh(argc, argv, "armadillo");
  const auto elephant = SlicemapTest::ReadCGALMesh(argc, argv, "elephant");
  const auto sphere = SlicemapTest::MakeSphere(1.0, 40);
  const auto torus = SlicemapTest::RandomlyPlaced(SlicemapTest::MakeTorus(1.0, 0.35, 48), 11);
  if (bunny->GetNumberOfCells() == 0 || armadillo->GetNumberOfCells() == 0 ||
    elephant->GetNumberOfCells() == 0)
  {
    return {};
  }
  const int S = vtkSlicemapVoxelizer::SURFACE, V = vtkSlicemapVoxelizer::SOLID;
  return {
    { "bunny00", bunny, { 64, 64, 64 }, 2, V },
    { "bunny00", bunny, { 64, 64, 64 }, 2, S },
    { "bunny00", bunny, { 128, 96, 32 }, 0, V },
    { "armadillo", armadillo, { 80, 96, 72 }, 1, V },
    { "armadillo", armadillo, { 96, 96, 96 }, 2, S },
    { "elephant", elephant, { 128, 128, 16 }, 2, V },
    { "sphere", sphere, { 33, 47, 61 }, 0, V },
    { "sphere", sphere, { 33, 47, 5 }, 2, S },
    { "torus", torus, { 64, 64, 64 }, 1, V },
    { "torus", torus, { 64, 64, 1 }, 2, V },
    // more than 1024 slices a column: two passes
    { "sphere", sphere, { 20, 24, 1100 }, 2, V },
    { "torus", torus, { 1300, 20, 24 }, 0, S },
    // tiles of 16 x 16 pixels: each tile reads its part of the ranges
    { "bunny00", bunny, { 50, 37, 40 }, 2, V, 16 },
    { "torus", torus, { 45, 30, 29 }, 1, S, 16 },
  };
}

// The exact reference on the adaptive grid of `c` within `bounds`, in `mode`,
// on the given column ranges (or its own where they are null).
vtkSmartPointer<vtkSlicemapExactVoxelizer> ExactAdaptive(const Case& c, int mode,
  const double bounds[6], vtkDataArray* nearDepths = nullptr, vtkDataArray* farDepths = nullptr)
{
  auto exact = vtkSmartPointer<vtkSlicemapExactVoxelizer>::New();
  exact->SetFillRuleToParity();
  exact->SetInputData(c.Data);
  exact->SetDimensions(c.Dims[0], c.Dims[1], c.Dims[2]);
  exact->SetSlicingAxis(c.Axis);
  exact->SetMode(mode);
  exact->SetGridTypeToAdaptive();
  exact->CheckClosedOff();
  exact->SetModelBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  exact->SetColumnRanges(nearDepths, farDepths);
  exact->Update();
  return exact;
}

// 1. The largest difference of the GPU's column ranges from the exact ones,
// in uniform slices of `spacing`; -1 when either is missing or they differ in size.
double RangeError(vtkFieldData* gpuFields, vtkFieldData* exactFields, double spacing)
{
  vtkDataArray* gpuNear = gpuFields->GetArray("ColumnNear");
  vtkDataArray* gpuFar = gpuFields->GetArray("ColumnFar");
  vtkDataArray* exactNear = exactFields->GetArray("ColumnNear");
  vtkDataArray* exactFar = exactFields->GetArray("ColumnFar");
  if (!(gpuNear && gpuFar && exactNear && exactFar &&
        gpuNear->GetNumberOfTuples() == exactNear->GetNumberOfTuples()))
  {
    return -1;
  }
  double rangeError = 0;
  for (vtkIdType i = 0; i < gpuNear->GetNumberOfTuples(); ++i)
  {
    rangeError =
      std::max({ rangeError, std::abs(gpuNear->GetTuple1(i) - exactNear->GetTuple1(i)) / spacing,
        std::abs(gpuFar->GetTuple1(i) - exactFar->GetTuple1(i)) / spacing });
  }
  return rangeError;
}

// Voxels set in one volume and not the other; -1 when the sizes differ.
vtkIdType CountDiffering(
  const std::vector<unsigned char>& own, const std::vector<unsigned char>& mine)
{
  vtkIdType differ = own.size() == mine.size() ? 0 : -1;
  for (size_t i = 0; differ >= 0 && i < own.size(); ++i)
  {
    differ += (own[i] != 0) != (mine[i] != 0);
  }
  return differ;
}

// 3. The structured grid has one point and one scalar a voxel (`voxels`: the
// occupancy's size), the packed
// output carries the ranges, and a few voxels' points lie on their column's
// center line, at the center of their slice of [near, far].
bool CheckStructuredGrid(
  vtkSlicemapVoxelizer* gpu, const Case& c, const double bounds[6], vtkIdType voxels)
{
  vtkStructuredGrid* structured = gpu->GetAdaptiveOutput();
  if (structured->GetNumberOfPoints() != voxels || !structured->GetPointData()->GetScalars() ||
    structured->GetPointData()->GetScalars()->GetNumberOfTuples() != voxels ||
    !gpu->GetPackedOutput()->GetFieldData()->GetArray("ColumnNear"))
  {
    return false;
  }
  vtkDataArray* gpuNear = gpu->GetOutput()->GetFieldData()->GetArray("ColumnNear");
  vtkDataArray* gpuFar = gpu->GetOutput()->GetFieldData()->GetArray("ColumnFar");
  const int au = c.Axis == 0 ? 1 : 0, av = c.Axis == 2 ? 1 : 2;
  const int nu = c.Dims[au];
  bool gridOk = true;
  for (vtkIdType id = 0; id < voxels; id += 997)
  {
    const int index[3] = { static_cast<int>(id % c.Dims[0]),
      static_cast<int>((id / c.Dims[0]) % c.Dims[1]),
      static_cast<int>(id / (static_cast<vtkIdType>(c.Dims[0]) * c.Dims[1])) };
    const vtkIdType column = static_cast<vtkIdType>(index[av]) * nu + index[au];
    const double n = gpuNear->GetTuple1(column), f = gpuFar->GetTuple1(column);
    double x[3];
    structured->GetPoint(id, x);
    double expected[3];
    for (int a = 0; a < 3; ++a)
    {
      expected[a] =
        bounds[2 * a] + (index[a] + 0.5) * (bounds[2 * a + 1] - bounds[2 * a]) / c.Dims[a];
    }
    expected[c.Axis] = n + (index[c.Axis] + 0.5) * (f - n) / c.Dims[c.Axis];
    for (int a = 0; a < 3; ++a)
    {
      const double extent = bounds[2 * a + 1] - bounds[2 * a];
      gridOk = gridOk && std::abs(x[a] - expected[a]) <= 1e-5 * extent;
    }
  }
  return gridOk;
}

// 4. Solid volume: the GPU's against the exact reference's on the GPU's
// ranges, and against the mesh (`volumeError`, relative); surface mode has none.
bool CheckVolume(vtkSlicemapVoxelizer* gpu, const Case& c, const double bounds[6],
  const SlicemapTest::Comparison& r, double& volumeError)
{
  volumeError = 0.0;
  if (c.Mode != vtkSlicemapVoxelizer::SOLID)
  {
    return gpu->GetSolidVolume() == -1.0;
  }
  vtkFieldData* gpuFields = gpu->GetOutput()->GetFieldData();
  const auto same = ExactAdaptive(c, vtkSlicemapVoxelizer::SOLID, bounds,
    gpuFields->GetArray("ColumnNear"), gpuFields->GetArray("ColumnFar"));
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(c.Data);
  mass->Update();
  const double mine = gpu->GetSolidVolume(), theirs = same->GetSolidVolume();
  volumeError = (mine - mass->GetVolume()) / mass->GetVolume();
  const bool volumeOk = (r.Disagreements > 0 || std::abs(mine - theirs) <= 1e-9 * theirs) &&
    std::abs(mine - mass->GetVolume()) <= 0.01 * mass->GetVolume();
  if (!volumeOk)
  {
    std::printf("volume: gpu %.9g, exact %.9g, mesh %.9g\n", mine, theirs, mass->GetVolume());
  }
  return volumeOk;
}

// One row of the table (checks 1 to 4); returns whether the case failed.
bool RunCase(vtkSlicemapVoxelizer* gpu, const Case& c)
{
  gpu->SetDimensions(c.Dims[0], c.Dims[1], c.Dims[2]);
  gpu->SetSlicingAxis(c.Axis);
  gpu->SetMode(c.Mode);
  gpu->GetGPUVoxelizer()->SetTileSizeLimit(c.TileLimit);
  const SlicemapTest::Comparison r = SlicemapTest::CompareWithExact(gpu, c.Data, TieFraction);
  double bounds[6];
  gpu->GetGridBounds(bounds);
  const double spacing = (bounds[2 * c.Axis + 1] - bounds[2 * c.Axis]) / c.Dims[c.Axis];
  const auto exact = ExactAdaptive(c, c.Mode, bounds);
  const double rangeError =
    RangeError(gpu->GetOutput()->GetFieldData(), exact->GetOutput()->GetFieldData(), spacing);
  const std::vector<unsigned char> mine = SlicemapTest::Occupancy(gpu->GetOutput());
  const vtkIdType ownDiffer = CountDiffering(SlicemapTest::Occupancy(exact->GetOutput()), mine);
  const bool gridOk = CheckStructuredGrid(gpu, c, bounds, static_cast<vtkIdType>(mine.size()));
  double volumeError = 0.0;
  const bool volumeOk = CheckVolume(gpu, c, bounds, r, volumeError);
  char dims[32];
  std::snprintf(dims, sizeof(dims), "%dx%dx%d", c.Dims[0], c.Dims[1], c.Dims[2]);
  const bool bad = !volumeOk || r.Disagreements < 0 || r.NonTies() != 0 || r.ExactOccupied == 0 ||
    rangeError < 0 || rangeError > RangeUlps * *std::max_element(c.Dims, c.Dims + 3) ||
    ownDiffer < 0 || !gridOk;
  const bool solid = c.Mode == vtkSlicemapVoxelizer::SOLID;
  std::printf("%-10s %-14s %-4c %-8s %12.3g %10lld %10lld %8lld %6lld %10lld %8.3f%%%s\n",
    c.Mesh.c_str(), dims, "xyz"[c.Axis], solid ? "solid" : "surface", rangeError,
    static_cast<long long>(r.ExactOccupied), static_cast<long long>(r.GPUOccupied),
    static_cast<long long>(r.Disagreements), static_cast<long long>(r.Ties),
    static_cast<long long>(ownDiffer), 100.0 * volumeError,
    bad ? (gridOk ? "  <-- FAIL" : "  <-- FAIL (grid)") : "");
  return bad;
}

// 5. Refused combinations on the sphere at 16^3, then the sphere with no
// refused option (its error text in `fine`). Returns the number of failures.
int CheckRefusals(vtkSlicemapVoxelizer* gpu, vtkPolyData* sphere, std::string& fine)
{
  gpu->SetInputData(sphere);
  gpu->SetDimensions(16, 16, 16);
  gpu->SetModeToConservative();
  const std::string conservative = ErrorOf(gpu);
  gpu->SetModeToSolid();
  gpu->FuseAxesOn();
  const std::string fused = ErrorOf(gpu);
  gpu->FuseAxesOff();
  vtkNew<vtkDoubleArray> shortNear, shortFar;
  shortNear->SetNumberOfValues(10);
  shortFar->SetNumberOfValues(10);
  gpu->SetColumnRanges(shortNear, shortFar);
  const std::string wrongSize = ErrorOf(gpu);
  vtkNew<vtkDoubleArray> inverted, zeros;
  inverted->SetNumberOfValues(256);
  zeros->SetNumberOfValues(256);
  inverted->Fill(1.0);
  zeros->Fill(0.0);
  gpu->SetColumnRanges(inverted, zeros);
  const std::string nearAboveFar = ErrorOf(gpu);
  gpu->SetColumnRanges(nullptr, zeros);
  const std::string oneSided = ErrorOf(gpu);
  gpu->SetColumnRanges(nullptr, nullptr);
  fine = ErrorOf(gpu);
  const struct
  {
    const std::string& Text;
    const char* Expected;
  } refusals[] = { { conservative, "conservative mode needs the uniform grid" },
    { fused, "FuseAxes needs the uniform grid" }, { wrongSize, "one value per column" },
    { nearAboveFar, "near <= far" }, { oneSided, "both the near and the far" } };
  int failures = 0;
  for (const auto& refusal : refusals)
  {
    if (refusal.Text.find(refusal.Expected) == std::string::npos)
    {
      std::printf(
        "expected an error containing '%s', got '%s'\n", refusal.Expected, refusal.Text.c_str());
      ++failures;
    }
  }
  return failures;
}

// The uniform grid's solid volume: voxels times the voxel volume (16^3 grid).
int CheckUniformVolume(vtkSlicemapVoxelizer* gpu)
{
  gpu->SetGridTypeToUniform();
  gpu->Update();
  double uniformBounds[6];
  gpu->GetGridBounds(uniformBounds);
  const double voxel = (uniformBounds[1] - uniformBounds[0]) *
    (uniformBounds[3] - uniformBounds[2]) * (uniformBounds[5] - uniformBounds[4]) /
    (16.0 * 16 * 16);
  if (std::abs(gpu->GetSolidVolume() - voxel * gpu->GetNumberOfOccupiedVoxels()) >
    1e-12 * gpu->GetSolidVolume())
  {
    std::printf("uniform solid volume %.9g, expected %.9g\n", gpu->GetSolidVolume(),
      voxel * gpu->GetNumberOfOccupiedVoxels());
    return 1;
  }
  return 0;
}
}

int TestSlicemapAdaptive(int argc, char* argv[])
{
  const std::vector<Case> cases = MakeCases(argc, argv);
  if (cases.empty())
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkSlicemapVoxelizer> gpu;
  gpu->SetFillRuleToParity();
  gpu->SetGridTypeToAdaptive();
  gpu->CheckClosedOff();
  gpu->GeneratePackedSlicemapOn();
  int failures = 0;
  std::printf("%-10s %-14s %-4s %-8s %12s %10s %10s %8s %6s %10s %9s\n", "mesh", "dims", "axis",
    "mode", "range err", "exact", "gpu", "differ", "ties", "own-ranges", "volume");
  for (const Case& c : cases)
  {
    failures += RunCase(gpu, c);
  }
  gpu->GetGPUVoxelizer()->SetTileSizeLimit(0);
  const auto sphere = SlicemapTest::MakeSphere(1.0, 40); // as in the cases
  std::string fine;
  failures += CheckRefusals(gpu, sphere, fine);
  failures += CheckUniformVolume(gpu);
  if (!fine.empty() || SlicemapTest::CountOccupied(gpu->GetOutput()) == 0)
  {
    std::printf("the sphere after the refusals: '%s'\n", fine.c_str());
    ++failures;
  }
  if (failures)
  {
    std::printf("%d adaptive check(s) failed\n", failures);
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
