// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Numerical stability at the extremes, every case against the exact CGAL
// reference in surface, solid and conservative mode:
//  - far from the origin (offsets 1e6 and 1e8, small extents, double points);
//  - overall scales 1e-6 .. 1e6;
//  - one-voxel and sub-voxel (0.3 voxel) thin sheets;
//  - faces exactly on voxel centers (columns through them) and on slice faces;
//  - zero-area, duplicated and coincident triangles;
//  - grids 1x1x1, 1x1xN (several passes), Nx1x1 wider than a texture (tiles),
//    strongly anisotropic ones.
// Surface and solid: no disagreement outside ties (the exact value changes
// when the grid moves by 1/100 voxel along an axis). Conservative: no false
// negatives, and every false positive (the GPU dilates boxes by about 1e-3
// voxel) is a voxel whose exact value changes when the grid moves by 1/200.
// The adaptive grid (surface and solid, "a-surf" and "a-solid") runs every
// case too: no disagreement outside ties against the exact reference on the
// GPU's column ranges, and the GPU's ranges within 64 float ulps of the
// largest grid size of the exact ones, or within 16 double ulps of the
// coordinates where those are larger: far from the origin the world
// coordinates of the ranges are themselves rounded (torus 1e-3 at 1e8:
// 2e-3 slices). Column "FP" then holds the largest range difference in
// uniform slices, times 1e6.
// The table states the measured disagreement of each case.
#include "SlicemapTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
// mesh * scale + offset, with double points
vtkSmartPointer<vtkPolyData> Placed(vtkPolyData* mesh, double scale, double offset)
{
  vtkNew<vtkTransform> transform;
  transform->Translate(offset, offset, offset);
  transform->Scale(scale, scale, scale);
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(mesh);
  move->SetTransform(transform);
  move->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  move->Update();
  return move->GetOutput();
}

vtkSmartPointer<vtkPolyData> Box(double x0, double x1, double y0, double y1, double z0, double z1)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(x0, x1, y0, y1, z0, z1);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkTransformPolyDataFilter> asDouble; // identity, double points
  vtkNew<vtkTransform> identity;
  asDouble->SetTransform(identity);
  asDouble->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  asDouble->SetInputConnection(triangles->GetOutputPort());
  asDouble->Update();
  return asDouble->GetOutput();
}

// The mesh, every triangle twice more (coincident, opposite and same
// orientation), and zero-area triangles: repeated ids and collinear points.
vtkSmartPointer<vtkPolyData> Degenerate(vtkPolyData* mesh)
{
  vtkNew<vtkPolyData> out;
  vtkNew<vtkPoints> points;
  points->DeepCopy(mesh->GetPoints());
  vtkNew<vtkCellArray> cells;
  vtkCellArray* polys = mesh->GetPolys();
  const vtkIdType n = polys->GetNumberOfCells();
  for (int copy = 0; copy < 3; ++copy)
  {
    for (vtkIdType c = 0; c < n; ++c)
    {
      vtkIdType npts;
      const vtkIdType* ids;
      polys->GetCellAtId(c, npts, ids);
      const vtkIdType tri[3] = { ids[0], copy == 1 ? ids[2] : ids[1], copy == 1 ? ids[1] : ids[2] };
      cells->InsertNextCell(3, tri);
      if (copy == 0)
      {
        // zero area: a repeated point, and the midpoint of an edge
        double a[3], b[3], m[3];
        points->GetPoint(ids[0], a);
        points->GetPoint(ids[1], b);
        for (int k = 0; k < 3; ++k)
        {
          m[k] = 0.5 * (a[k] + b[k]);
        }
        const vtkIdType mid = points->InsertNextPoint(m);
        const vtkIdType repeated[3] = { ids[0], ids[0], ids[2] };
        const vtkIdType collinear[3] = { ids[0], mid, ids[1] };
        cells->InsertNextCell(3, repeated);
        cells->InsertNextCell(3, collinear);
      }
    }
  }
  out->SetPoints(points);
  out->SetPolys(cells);
  return out;
}

struct Case
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Mesh;
  int Dims[3];
  int Axis;
  double Bounds[6];
};

std::vector<Case> MakeCases()
{
  const auto sphere = SlicemapTest::MakeSphere(1.0, 24);
  const auto torus = SlicemapTest::RandomlyPlaced(SlicemapTest::MakeTorus(1.0, 0.35, 32), 3);
  const double none[6] = { 0, -1, 0, -1, 0, -1 };
  std::vector<Case> cases;
  auto add = [&](const std::string& name, vtkPolyData* mesh, int nx, int ny, int nz, int axis,
               const double* bounds)
  {
    Case c{ name, mesh, { nx, ny, nz }, axis, {} };
    std::copy(bounds, bounds + 6, c.Bounds);
    cases.push_back(c);
  };
  for (double offset : { 1e6, 1e8 })
  {
    for (double size : { 1e-3, 1.0 })
    {
      char name[64];
      std::snprintf(name, sizeof(name), "torus %g at %g", size, offset);
      add(name, Placed(torus, size, offset), 40, 40, 40, 2, none);
    }
  }
  for (double scale : { 1e-6, 1e-3, 1e3, 1e6 })
  {
    char name[64];
    std::snprintf(name, sizeof(name), "torus scaled %g", scale);
    add(name, Placed(torus, scale, 0.0), 40, 40, 40, 1, none);
  }
  // grid [-1, 1]^3 at 32^3: voxel 1/16; faces on voxel faces and on centers
  const double unit[6] = { -1, 1, -1, 1, -1, 1 };
  const double v = 1.0 / 16;
  add("sheet 1 voxel", Box(-0.7, 0.6, -0.5, 0.55, 3 * v, 4 * v), 32, 32, 32, 2, unit);
  add("sheet 0.3 voxel", Box(-0.7, 0.6, -0.5, 0.55, 3.2 * v, 3.5 * v), 32, 32, 32, 2, unit);
  add("sheet 0.3 voxel, x", Box(-0.7, 0.6, -0.5, 0.55, 3.2 * v, 3.5 * v), 32, 32, 32, 0, unit);
  add(
    "faces on slice faces", Box(-8 * v, 5 * v, -3 * v, 7 * v, -4 * v, 6 * v), 32, 32, 32, 2, unit);
  add("faces on centers", Box(-7.5 * v, 4.5 * v, -2.5 * v, 6.5 * v, -3.5 * v, 5.5 * v), 32, 32, 32,
    2, unit);
  add("faces on centers, y", Box(-7.5 * v, 4.5 * v, -2.5 * v, 6.5 * v, -3.5 * v, 5.5 * v), 32, 32,
    32, 1, unit);
  add("degenerate+duplicated", Degenerate(sphere), 37, 29, 41, 2, none);
  add("degenerate+duplicated", Degenerate(torus), 33, 33, 33, 0, none);
  add("1x1x1", sphere, 1, 1, 1, 2, none);
  add("1x1x1 through", sphere, 1, 1, 1, 2, unit);
  add("1x1x2000", sphere, 1, 1, 2000, 2, none);
  add("2x2x3000 along x", sphere, 2, 2, 3000, 0, none);
  add("17000x1x2 (two tiles)", sphere, 17000, 1, 2, 2, none);
  add("512x3x40", torus, 512, 3, 40, 1, none);
  add("3x700x5", sphere, 3, 700, 5, 0, none);
  return cases;
}

// Conservative mode: the GPU's false negatives and false positives against the
// exact reference on the GPU's grid.
void CountConservativeErrors(vtkSlicemapVoxelizer* gpu, const Case& c, long long& fn, long long& fp)
{
  double bounds[6];
  gpu->GetGridBounds(bounds);
  const auto exact = SlicemapTest::Exact(c.Mesh, gpu, bounds);
  const auto mine = SlicemapTest::Occupancy(gpu->GetOutput());
  for (size_t i = 0; i < exact.size() && i < mine.size(); ++i)
  {
    fn += exact[i] && !mine[i];
    fp += mine[i] && !exact[i];
  }
}

// Adaptive grid: the largest difference of the GPU's column ranges from the
// exact reference's own, in uniform slices; `tolerance` gets its bound.
double ColumnRangeError(vtkSlicemapVoxelizer* gpu, const Case& c, int mode, double& tolerance)
{
  double bounds[6];
  gpu->GetGridBounds(bounds);
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  exact->SetFillRuleToParity();
  exact->SetInputData(c.Mesh);
  exact->SetDimensions(c.Dims[0], c.Dims[1], c.Dims[2]);
  exact->SetSlicingAxis(c.Axis);
  exact->SetMode(mode);
  exact->SetGridTypeToAdaptive();
  exact->CheckClosedOff();
  exact->SetModelBounds(bounds);
  exact->Update();
  const double spacing = (bounds[2 * c.Axis + 1] - bounds[2 * c.Axis]) / c.Dims[c.Axis];
  double error = 0;
  for (const char* name : { "ColumnNear", "ColumnFar" })
  {
    vtkDataArray* mine = gpu->GetOutput()->GetFieldData()->GetArray(name);
    vtkDataArray* theirs = exact->GetOutput()->GetFieldData()->GetArray(name);
    for (vtkIdType i = 0; mine && theirs && i < mine->GetNumberOfTuples(); ++i)
    {
      error = std::max(error, std::abs(mine->GetTuple1(i) - theirs->GetTuple1(i)) / spacing);
    }
  }
  const double magnitude = std::max(std::abs(bounds[2 * c.Axis]), std::abs(bounds[2 * c.Axis + 1]));
  tolerance = std::max(
    64.0 * 0x1p-24 * *std::max_element(c.Dims, c.Dims + 3), 16.0 * 0x1p-52 * magnitude / spacing);
  return error;
}

// One row of the table: `c` in mode 0..4 (surface, solid, conservative,
// adaptive surface, adaptive solid). Returns whether it failed.
bool RunMode(vtkSlicemapVoxelizer* gpu, const Case& c, int mode)
{
  static const char* const modes[] = { "surface", "solid", "conserv.", "a-surf", "a-solid" };
  const bool adaptive = mode >= 3;
  gpu->SetDimensions(c.Dims[0], c.Dims[1], c.Dims[2]);
  gpu->SetSlicingAxis(c.Axis);
  gpu->SetMode(adaptive ? mode - 3 : mode);
  gpu->SetGridType(
    adaptive ? vtkSlicemapVoxelizer::ADAPTIVE_GRID : vtkSlicemapVoxelizer::UNIFORM_GRID);
  gpu->SetModelBounds(c.Bounds);
  // conservative: a false positive must be excused by a 1/200-voxel move
  const bool conservative = mode == vtkSlicemapVoxelizer::CONSERVATIVE;
  SlicemapTest::Comparison r =
    SlicemapTest::CompareWithExact(gpu, c.Mesh, conservative ? 0.005 : 0.01);
  long long fn = 0, fp = 0;
  bool bad = r.Disagreements < 0 || r.NonTies() != 0;
  if (conservative && r.Disagreements > 0)
  {
    CountConservativeErrors(gpu, c, fn, fp);
    bad = bad || fn != 0;
  }
  if (adaptive && r.Disagreements >= 0)
  {
    double tolerance = 0;
    const double error = ColumnRangeError(gpu, c, mode - 3, tolerance);
    fp = static_cast<long long>(std::llround(1e6 * error));
    bad = bad || !(error <= tolerance);
  }
  char dims[32];
  std::snprintf(dims, sizeof(dims), "%dx%dx%d", c.Dims[0], c.Dims[1], c.Dims[2]);
  std::printf("%-24s %-12s %-4c %-8s %8lld %8lld %7lld %5lld %5lld%s\n", c.Name.c_str(), dims,
    "xyz"[c.Axis], modes[mode], static_cast<long long>(r.ExactOccupied),
    static_cast<long long>(r.GPUOccupied), static_cast<long long>(r.Disagreements),
    mode == 2 ? fn : static_cast<long long>(r.Ties), fp, bad ? "  <-- FAIL" : "");
  return bad;
}
}

int TestSlicemapStability(int, char*[])
{
  const std::vector<Case> cases = MakeCases();
  vtkNew<vtkSlicemapVoxelizer> gpu;
  gpu->SetFillRuleToParity();
  gpu->CheckClosedOff(); // the duplicated cases are non-manifold on purpose
  int failures = 0;
  std::printf("%-24s %-12s %-4s %-8s %8s %8s %7s %5s %5s\n", "case", "dims", "axis", "mode",
    "exact", "gpu", "differ", "ties", "FP");
  for (const Case& c : cases)
  {
    for (int mode = 0; mode < 5; ++mode)
    {
      failures += RunMode(gpu, c, mode);
    }
  }
  if (failures)
  {
    std::printf("%d case(s) failed\n", failures);
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
