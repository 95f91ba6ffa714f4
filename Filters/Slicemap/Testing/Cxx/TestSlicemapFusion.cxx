// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Multi-axis fusion and the open-mesh check.
//
// 1. GPU FuseAxes (OR for surface, 2-of-3 vote for solid) against the exact
//    reference fused the same way: no disagreement outside ties (1/100 voxel).
// 2. CheckClosed counts open edges (odd number of triangles) and non-manifold
//    ones: 0 on CGAL's closed meshes and on vtkCubeSource's unwelded box, > 0
//    on holes.off and lion.
// 3. Robustness: bunny00 with 100 triangles removed (fixed seed) against the
//    intact bunny's exact solid: the vote must cut the single-axis error by at
//    least 10x. On holes.off (304 open edges) the three axes disagree by tens
//    of thousands of voxels; the table shows how far each is from the vote.
#include "SlicemapTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkTriangleFilter.h"

#include <cstdio>
#include <set>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Punctured(vtkPolyData* mesh, int holes, unsigned int seed)
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(seed);
  std::set<vtkIdType> drop;
  const vtkIdType n = mesh->GetNumberOfCells();
  while (static_cast<int>(drop.size()) < holes)
  {
    random->Next();
    drop.insert(static_cast<vtkIdType>(random->GetValue() * n) % n);
  }
  vtkNew<vtkCellArray> cells;
  vtkCellArray* polys = mesh->GetPolys();
  for (vtkIdType c = 0; c < n; ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    polys->GetCellAtId(c, npts, ids);
    if (!drop.count(c))
    {
      cells->InsertNextCell(npts, ids);
    }
  }
  vtkNew<vtkPolyData> out;
  out->SetPoints(mesh->GetPoints());
  out->SetPolys(cells);
  return out;
}

std::vector<unsigned char> ExactSolid(
  vtkPolyData* mesh, int axis, bool fuse, const double bounds[6])
{
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  exact->SetFillRuleToParity();
  exact->SetInputData(mesh);
  exact->SetDimensions(64, 64, 64);
  exact->SetModeToSolid();
  exact->SetSlicingAxis(axis);
  exact->SetFuseAxes(fuse);
  exact->SetModelBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  exact->Update();
  return SlicemapTest::Occupancy(exact->GetOutput());
}

long long Differ(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  long long n = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    n += (a[i] != 0) != (b[i] != 0);
  }
  return a.size() == b.size() ? n : -1;
}

// 1. GPU against exact, fused. Returns the number of failed cases.
int CompareFusedWithExact(vtkSlicemapVoxelizer* gpu, vtkPolyData* bunny, vtkPolyData* armadillo,
  vtkPolyData* lion, vtkPolyData* sphere, vtkPolyData* torus)
{
  struct Case
  {
    const char* Name;
    vtkPolyData* Mesh;
    int Dims[3];
    int Mode;
  };
  const int S = vtkSlicemapVoxelizer::SURFACE, V = vtkSlicemapVoxelizer::SOLID;
  const Case cases[] = {
    { "bunny00", bunny, { 96, 96, 96 }, S },
    { "bunny00", bunny, { 96, 80, 64 }, V },
    { "armadillo", armadillo, { 64, 72, 80 }, V },
    { "lion", lion, { 80, 80, 80 }, S },
    { "sphere", sphere, { 33, 47, 61 }, V },
    { "torus", torus, { 64, 64, 64 }, S },
  };
  int failures = 0;
  std::printf(
    "%-10s %-10s %-8s %9s %9s %7s %5s\n", "mesh", "dims", "mode", "exact", "gpu", "differ", "ties");
  for (const Case& c : cases)
  {
    gpu->SetDimensions(c.Dims[0], c.Dims[1], c.Dims[2]);
    gpu->SetMode(c.Mode);
    const SlicemapTest::Comparison r = SlicemapTest::CompareWithExact(gpu, c.Mesh, 0.01);
    const bool bad = r.Disagreements < 0 || r.NonTies() != 0 || r.ExactOccupied == 0;
    char dims[32];
    std::snprintf(dims, sizeof(dims), "%dx%dx%d", c.Dims[0], c.Dims[1], c.Dims[2]);
    std::printf("%-10s %-10s %-8s %9lld %9lld %7lld %5lld%s\n", c.Name, dims,
      c.Mode == V ? "solid" : "surface", static_cast<long long>(r.ExactOccupied),
      static_cast<long long>(r.GPUOccupied), static_cast<long long>(r.Disagreements),
      static_cast<long long>(r.Ties), bad ? "  <-- FAIL" : "");
    failures += bad;
  }
  return failures;
}

// 2. Open and non-manifold edges. Returns the number of failed meshes.
int CheckOpenEdges(vtkPolyData* bunny, vtkPolyData* armadillo, vtkPolyData* sphere,
  vtkPolyData* holes, vtkPolyData* lion)
{
  vtkNew<vtkCubeSource> cubeSource; // 24 points: faces do not share points
  vtkNew<vtkTriangleFilter> cube;
  cube->SetInputConnection(cubeSource->GetOutputPort());
  cube->Update();
  struct Closed
  {
    const char* Name;
    vtkPolyData* Mesh;
    bool Open;
  };
  const Closed checks[] = { { "bunny00", bunny, false }, { "armadillo", armadillo, false },
    { "sphere", sphere, false }, { "vtkCubeSource", cube->GetOutput(), false },
    { "holes", holes, true }, { "lion", lion, true } };
  vtkNew<vtkSlicemapExactVoxelizer> check;
  check->SetFillRuleToParity();
  check->SetModeToSolid();
  check->SetDimensions(8, 8, 8);
  int failures = 0;
  std::printf("\n%-14s %10s %12s\n", "mesh", "open edges", "non-manifold");
  for (const Closed& c : checks)
  {
    check->SetInputData(c.Mesh);
    check->GlobalWarningDisplayOff(); // the open meshes warn, as they should
    check->Update();
    check->GlobalWarningDisplayOn();
    const vtkIdType open = check->GetNumberOfOpenEdges();
    const bool bad = c.Open ? open <= 0 : (open != 0 || check->GetNumberOfNonManifoldEdges() != 0);
    std::printf("%-14s %10lld %12lld%s\n", c.Name, static_cast<long long>(open),
      static_cast<long long>(check->GetNumberOfNonManifoldEdges()), bad ? "  <-- FAIL" : "");
    failures += bad;
  }
  return failures;
}

// The bounds of the exact voxelizer's 64^3 grid on `mesh`.
void GridBounds64(vtkPolyData* mesh, double bounds[6])
{
  vtkNew<vtkSlicemapExactVoxelizer> grid;
  grid->SetModeToSurface();
  grid->SetFillRuleToParity();
  grid->SetInputData(mesh);
  grid->SetDimensions(64, 64, 64);
  grid->Update();
  grid->GetGridBounds(bounds);
}

// 3. Robustness of the vote on the punctured bunny (checked) and on holes.off
// (printed). Returns the number of failed checks.
int CheckVoteRobustness(vtkSlicemapVoxelizer* gpu, vtkPolyData* bunny, vtkPolyData* holes)
{
  vtkObject::GlobalWarningDisplayOff();
  double bounds[6];
  GridBounds64(bunny, bounds);
  const std::vector<unsigned char> intact = ExactSolid(bunny, 2, false, bounds);
  const auto punctured = Punctured(bunny, 100, 3);
  long long single = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    single += Differ(ExactSolid(punctured, axis, false, bounds), intact);
  }
  const long long voted = Differ(ExactSolid(punctured, 2, true, bounds), intact);
  gpu->SetDimensions(64, 64, 64);
  gpu->SetModeToSolid();
  gpu->SetModelBounds(bounds);
  gpu->SetInputData(punctured);
  gpu->Update();
  const long long gpuVoted = Differ(SlicemapTest::Occupancy(gpu->GetOutput()), intact);
  std::printf("\nbunny00 minus 100 triangles, 64^3 solid, voxels unlike the intact bunny: "
              "single axis %.1f (mean of x, y, z), vote %lld (exact), %lld (GPU)\n",
    single / 3.0, voted, gpuVoted);
  int failures = 0;
  if (!(voted * 10 <= single / 3) || single == 0 || gpuVoted < 0 || gpuVoted > voted + 10)
  {
    std::printf("  <-- FAIL: the vote is not robust\n");
    ++failures;
  }
  GridBounds64(holes, bounds);
  const std::vector<unsigned char> vote = ExactSolid(holes, 2, true, bounds);
  std::printf("holes.off 64^3 solid: vote sets %lld voxels; voxels unlike the vote:",
    static_cast<long long>(Differ(vote, std::vector<unsigned char>(vote.size(), 0))));
  for (int axis = 0; axis < 3; ++axis)
  {
    std::printf(" %c %lld", "xyz"[axis], Differ(ExactSolid(holes, axis, false, bounds), vote));
  }
  std::printf("\n");
  vtkObject::GlobalWarningDisplayOn();
  return failures;
}
}

int TestSlicemapFusion(int argc, char* argv[])
{
  const auto bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  const auto armadillo = SlicemapTest::ReadCGALMesh(argc, argv, "armadillo");
  const auto lion = SlicemapTest::ReadCGALMesh(argc, argv, "lion");
  const auto holes = SlicemapTest::ReadCGALMesh(argc, argv, "holes");
  if (bunny->GetNumberOfCells() == 0 || armadillo->GetNumberOfCells() == 0 ||
    lion->GetNumberOfCells() == 0 || holes->GetNumberOfCells() == 0)
  {
    return EXIT_FAILURE;
  }
  const auto sphere = SlicemapTest::MakeSphere(1.0, 40);
  const auto torus = SlicemapTest::RandomlyPlaced(SlicemapTest::MakeTorus(1.0, 0.35, 48), 5);
  vtkNew<vtkSlicemapVoxelizer> gpu;
  gpu->SetDimensions(128, 128, 128);
  gpu->SetModeToSurface();
  gpu->SetFillRuleToParity();
  gpu->FuseAxesOn();
  int failures = CompareFusedWithExact(gpu, bunny, armadillo, lion, sphere, torus);
  failures += CheckOpenEdges(bunny, armadillo, sphere, holes, lion);
  failures += CheckVoteRobustness(gpu, bunny, holes);
  if (failures)
  {
    std::printf("%d check(s) failed\n", failures);
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
