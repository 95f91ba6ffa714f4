// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Property test of the nonzero fill rule: generated scenes of overlapping
// closed parts that are not booleaned (SlicemapTest::RandomOverlappingScene:
// spheres, boxes, tori, convex hulls, randomly placed and rotated, some
// flipped, some with nested shells, inward cavities among them), voxelized on
// the GPU with both fill rules on random grids (uniform, adaptive, fused
// axes), must agree off ties with
//  - the exact backend (vtkSlicemapExactVoxelizer, same fill rule); and
//  - an independent reference in this file: signed crossings of each column
//    with the triangles in double, summed below each voxel centre (winding
//    number; parity from the same crossings).
// Ties as everywhere (SlicemapTestUtilities): the reference's value on the
// grid moved by 1/100 voxel along some axis equals the GPU's.
//
// Fixed cases: the two-spheres
// lens (nonzero fills it, parity does not), a cavity (stays empty), a lone
// flipped part (nonzero fills it); nested shells on a fresh filter (its
// crossing buffer overflows once), in 16-pixel tiles and on 1500 slices.
#include "SlicemapRandomShapes.h"
#include "SlicemapTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkReverseSense.h"
#include "vtkSlicemapComponents.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapGPUVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace
{
constexpr double TieFraction = 0.01;
constexpr int NumberOfScenes = 200; // x 2 fill rules

// The grid a reference is computed on: the GPU's dims, bounds and axis; on
// the adaptive grid its columns' (world) depth ranges.
struct Grid
{
  int Dims[3];
  double Bounds[6];
  int Axis;
  std::vector<double> Near, Far; // adaptive only
};

// Column-space crossings (depth in slices of the uniform grid, +1 / -1).
using Crossings = std::vector<std::vector<std::pair<double, int>>>;

Crossings ColumnCrossings(vtkPolyData* mesh, const Grid& grid)
{
  const int a[3] = { grid.Axis == 0 ? 1 : 0, grid.Axis == 2 ? 1 : 2, grid.Axis };
  const int nu = grid.Dims[a[0]], nv = grid.Dims[a[1]];
  double lo[3], h[3];
  for (int c = 0; c < 3; ++c)
  {
    lo[c] = grid.Bounds[2 * a[c]];
    h[c] = (grid.Bounds[2 * a[c] + 1] - lo[c]) / grid.Dims[a[c]];
  }
  Crossings columns(static_cast<size_t>(nu) * nv);
  vtkNew<vtkIdList> ids;
  for (vtkIdType t = 0; t < mesh->GetNumberOfCells(); ++t)
  {
    mesh->GetCellPoints(t, ids);
    if (ids->GetNumberOfIds() != 3)
    {
      continue;
    }
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      const double* x = mesh->GetPoint(ids->GetId(k));
      for (int c = 0; c < 3; ++c)
      {
        p[k][c] = (x[a[c]] - lo[c]) / h[c];
      }
    }
    auto orient = [](const double* q, const double* r, double x, double y)
    { return (r[0] - q[0]) * (y - q[1]) - (r[1] - q[1]) * (x - q[0]); };
    const double area = orient(p[0], p[1], p[2][0], p[2][1]);
    if (area == 0.0)
    {
      continue;
    }
    const int i0 =
      std::max(0, static_cast<int>(std::ceil(std::min({ p[0][0], p[1][0], p[2][0] }) - 0.5)));
    const int i1 =
      std::min(nu - 1, static_cast<int>(std::floor(std::max({ p[0][0], p[1][0], p[2][0] }) - 0.5)));
    const int j0 =
      std::max(0, static_cast<int>(std::ceil(std::min({ p[0][1], p[1][1], p[2][1] }) - 0.5)));
    const int j1 =
      std::min(nv - 1, static_cast<int>(std::floor(std::max({ p[0][1], p[1][1], p[2][1] }) - 0.5)));
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        const double x = i + 0.5, y = j + 0.5;
        const double w0 = orient(p[1], p[2], x, y), w1 = orient(p[2], p[0], x, y),
                     w2 = orient(p[0], p[1], x, y);
        if (!((w0 > 0 && w1 > 0 && w2 > 0) || (w0 < 0 && w1 < 0 && w2 < 0)))
        {
          continue; // outside, or on an edge (measure zero for these scenes)
        }
        const double z = (w0 * p[0][2] + w1 * p[1][2] + w2 * p[2][2]) / area;
        // counter-clockwise: the normal points up the column, leaving the part
        columns[static_cast<size_t>(j) * nu + i].emplace_back(z, area > 0 ? -1 : 1);
      }
    }
  }
  return columns;
}

// Solid occupancy (image layout, x fastest) of one slicing axis.
std::vector<unsigned char> ReferenceAxis(vtkPolyData* mesh, const Grid& grid, bool nonzero)
{
  const int a[3] = { grid.Axis == 0 ? 1 : 0, grid.Axis == 2 ? 1 : 2, grid.Axis };
  const int nu = grid.Dims[a[0]], nv = grid.Dims[a[1]], ns = grid.Dims[a[2]];
  const double lo = grid.Bounds[2 * grid.Axis];
  const double h = (grid.Bounds[2 * grid.Axis + 1] - lo) / ns;
  Crossings columns = ColumnCrossings(mesh, grid);
  std::vector<unsigned char> out(static_cast<size_t>(nu) * nv * ns, 0);
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      auto& list = columns[static_cast<size_t>(j) * nu + i];
      std::sort(list.begin(), list.end());
      const size_t c = static_cast<size_t>(j) * nu + i;
      double first = 0.0, step = 1.0; // the column's slices, in uniform slices
      if (!grid.Near.empty())
      {
        first = (grid.Near[c] - lo) / h;
        step = (grid.Far[c] - grid.Near[c]) / h / ns;
      }
      size_t next = 0;
      int winding = 0, count = 0;
      for (int k = 0; k < ns; ++k)
      {
        const double centre = first + (k + 0.5) * step;
        for (; next < list.size() && list[next].first < centre; ++next)
        {
          winding += list[next].second;
          ++count;
        }
        int index[3];
        index[a[0]] = i;
        index[a[1]] = j;
        index[a[2]] = k;
        out[index[0] +
          static_cast<size_t>(grid.Dims[0]) *
            (index[1] + static_cast<size_t>(grid.Dims[1]) * index[2])] =
          nonzero ? winding != 0 : (count % 2) != 0;
      }
    }
  }
  return out;
}

// The reference on `grid`, or the 2-of-3 vote of the three axes (fused).
std::vector<unsigned char> Reference(vtkPolyData* mesh, Grid grid, bool nonzero, bool fused)
{
  if (!fused)
  {
    return ReferenceAxis(mesh, grid, nonzero);
  }
  std::vector<unsigned char> votes;
  for (int axis = 0; axis < 3; ++axis)
  {
    grid.Axis = axis;
    const std::vector<unsigned char> one = ReferenceAxis(mesh, grid, nonzero);
    votes.resize(one.size(), 0);
    for (size_t v = 0; v < one.size(); ++v)
    {
      votes[v] += one[v];
    }
  }
  for (unsigned char& v : votes)
  {
    v = v >= 2;
  }
  return votes;
}

// The triangles the filters voxelize under the nonzero rule: closed inward
// components that lie in no other reversed (vtkSlicemapComponents, the rule the
// base applies for both backends). The reference then checks the winding
// numbers of that mesh independently.
vtkSmartPointer<vtkPolyData> AsFilled(vtkPolyData* mesh)
{
  std::vector<vtkIdType> triangles;
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    triangles.insert(triangles.end(), ids, ids + n);
  }
  vtkSlicemapComponents::Reverse(
    triangles, vtkSlicemapComponents::Analyze(mesh->GetPoints(), triangles, nullptr));
  vtkNew<vtkCellArray> cells;
  for (size_t t = 0; t + 2 < triangles.size(); t += 3)
  {
    cells->InsertNextCell(3, triangles.data() + t);
  }
  auto filled = vtkSmartPointer<vtkPolyData>::New();
  filled->SetPoints(mesh->GetPoints());
  filled->SetPolys(cells);
  return filled;
}

// The grid of `gpu` (already updated): its dims, bounds, axis, and on the
// adaptive grid its column ranges.
Grid GridOf(vtkSlicemapVoxelizer* gpu)
{
  Grid grid;
  std::copy(gpu->GetDimensions(), gpu->GetDimensions() + 3, grid.Dims);
  gpu->GetGridBounds(grid.Bounds);
  grid.Axis = gpu->GetSlicingAxis();
  if (gpu->GetGridType() == vtkSlicemapVoxelizer::ADAPTIVE_GRID)
  {
    vtkDataArray* n = gpu->GetOutput()->GetFieldData()->GetArray("ColumnNear");
    vtkDataArray* f = gpu->GetOutput()->GetFieldData()->GetArray("ColumnFar");
    for (vtkIdType c = 0; c < n->GetNumberOfTuples(); ++c)
    {
      grid.Near.push_back(n->GetTuple1(c));
      grid.Far.push_back(f->GetTuple1(c));
    }
  }
  return grid;
}

// `grid` moved by `sign` * TieFraction of a voxel along `axis`; on the
// adaptive grid a move along the slicing axis moves each column's slices by
// that fraction of its own slice.
Grid MovedGrid(const Grid& grid, int axis, double sign)
{
  Grid moved = grid;
  if (!grid.Near.empty() && axis == grid.Axis)
  {
    for (size_t c = 0; c < moved.Near.size(); ++c)
    {
      const double delta = sign * TieFraction * (grid.Far[c] - grid.Near[c]) / grid.Dims[axis];
      moved.Near[c] += delta;
      moved.Far[c] += delta;
    }
    return moved;
  }
  const double voxel = (grid.Bounds[2 * axis + 1] - grid.Bounds[2 * axis]) / grid.Dims[axis];
  moved.Bounds[2 * axis] += sign * TieFraction * voxel;
  moved.Bounds[2 * axis + 1] += sign * TieFraction * voxel;
  return moved;
}

// Of the `differing` voxels of `mine`, the number the reference on a grid
// moved along one axis (6 moves) agrees with.
vtkIdType CountTies(vtkPolyData* mesh, const Grid& grid, bool nonzero, bool fused,
  const std::vector<unsigned char>& mine, const std::vector<vtkIdType>& differing)
{
  std::vector<bool> excused(differing.size(), false);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (double sign : { -1.0, 1.0 })
    {
      const std::vector<unsigned char> other =
        Reference(mesh, MovedGrid(grid, axis, sign), nonzero, fused);
      for (size_t d = 0; d < differing.size(); ++d)
      {
        if ((other[differing[d]] != 0) == (mine[differing[d]] != 0))
        {
          excused[d] = true;
        }
      }
    }
  }
  return static_cast<vtkIdType>(std::count(excused.begin(), excused.end(), true));
}

// The GPU (already updated) against the reference, ties excused as in
// SlicemapTest::CompareWithExact.
SlicemapTest::Comparison CompareWithReference(vtkSlicemapVoxelizer* gpu, vtkPolyData* mesh)
{
  SlicemapTest::Comparison result;
  const std::vector<unsigned char> mine = SlicemapTest::Occupancy(gpu->GetOutput());
  const Grid grid = GridOf(gpu);
  const bool nonzero = gpu->GetFillRule() == vtkSlicemapVoxelizer::NONZERO;
  const bool fused = gpu->GetFuseAxes() != 0;
  // the moved grids' references (ties) voxelize the same mesh as this one
  const vtkSmartPointer<vtkPolyData> filled =
    nonzero ? AsFilled(mesh) : vtkSmartPointer<vtkPolyData>(mesh);
  const std::vector<unsigned char> exact = Reference(filled, grid, nonzero, fused);
  result.Voxels = static_cast<vtkIdType>(mine.size());
  if (exact.size() != mine.size())
  {
    result.Disagreements = -1;
    return result;
  }
  const std::vector<vtkIdType> differing =
    SlicemapTest::CountDisagreements(exact.data(), mine.data(), result.Voxels, result);
  if (!differing.empty())
  {
    result.Ties = CountTies(filled, grid, nonzero, fused, mine, differing);
  }
  return result;
}

vtkSmartPointer<vtkPolyData> Moved(vtkPolyData* mesh, double dx, double scale, bool flip)
{
  vtkNew<vtkTransform> transform;
  transform->Translate(dx, 0.0, 0.0);
  transform->Scale(scale, scale, scale);
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(mesh);
  move->SetTransform(transform);
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputConnection(move->GetOutputPort());
  reverse->SetReverseCells(flip);
  reverse->ReverseNormalsOff();
  reverse->Update();
  return reverse->GetOutput();
}

vtkSmartPointer<vtkPolyData> Appended(vtkPolyData* a, vtkPolyData* b)
{
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(a);
  append->AddInputData(b);
  append->Update();
  return append->GetOutput();
}

// Occupancy of the voxel whose centre is nearest (x, 0, 0) on a 33^3 grid over [-2, 2]^3.
int SolidAt(vtkSlicemapVoxelizerBase* filter, vtkPolyData* mesh, int fillRule, double x)
{
  filter->SetInputData(mesh);
  filter->SetDimensions(33, 33, 33);
  filter->SetModelBounds(-2, 2, -2, 2, -2, 2);
  filter->SetMode(vtkSlicemapVoxelizerBase::SOLID);
  filter->SetFillRule(fillRule);
  filter->Update();
  const std::vector<unsigned char> occupancy = SlicemapTest::Occupancy(filter->GetOutput());
  const int i = static_cast<int>(std::lround((x + 2.0) / 4.0 * 33.0 - 0.5));
  return occupancy.empty() ? -1 : occupancy[i + 33 * (16 + 33 * 16)];
}

// Fixed cases, on the GPU and (the lens) on the exact backend.
void CheckFixedCases(vtkSlicemapVoxelizer* gpu)
{
  using SlicemapTest::Expect;
  vtkSmartPointer<vtkPolyData> sphere = SlicemapTest::MakeSphere(1.0, 24);
  vtkSmartPointer<vtkPolyData> lens =
    Appended(Moved(sphere, -0.5, 1, false), Moved(sphere, 0.5, 1, false));
  const int parity = vtkSlicemapVoxelizerBase::PARITY, nonzero = vtkSlicemapVoxelizerBase::NONZERO;
  Expect(SolidAt(gpu, lens, parity, 0.0) == 0, "parity: the two spheres' lens is empty");
  Expect(SolidAt(gpu, lens, nonzero, 0.0) == 1, "nonzero: the two spheres' lens is filled");
  Expect(SolidAt(gpu, lens, nonzero, -1.2) == 1, "nonzero: one sphere alone is filled");
  vtkSmartPointer<vtkPolyData> shell = Appended(sphere, Moved(sphere, 0, 0.5, true));
  Expect(SolidAt(gpu, shell, nonzero, 0.0) == 0, "nonzero: an inward cavity stays empty");
  Expect(SolidAt(gpu, shell, nonzero, 0.75) == 1, "nonzero: the shell around the cavity is filled");
  vtkSmartPointer<vtkPolyData> flipped = Moved(sphere, 0, 1, true);
  Expect(SolidAt(gpu, flipped, nonzero, 0.0) == 1, "nonzero: a lone flipped sphere is filled");
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  Expect(SolidAt(exact, lens, nonzero, 0.0) == 1, "exact nonzero: the lens is filled");
}

// Nonzero's crossing buffer and tiles: a fresh filter (the buffer's first,
// small capacity overflows and the draw is redone), tiles of 16 pixels, and
// more slices than one parity pass takes, all against the reference.
void CheckBuffersAndTiles()
{
  using SlicemapTest::Expect;
  vtkNew<vtkAppendPolyData> append; // 24 nested shells, alternately inward: rings
  for (int i = 0; i < 24; ++i)
  {
    append->AddInputData(Moved(SlicemapTest::MakeSphere(1.0, 12), 0, 1.0 - 0.035 * i, i % 3 == 1));
  }
  append->Update();
  vtkPolyData* shells = append->GetOutput();
  const int cases[3][4] = { { 16, 16, 24, 0 }, { 40, 37, 30, 16 }, { 12, 10, 1500, 0 } };
  for (const auto& c : cases)
  {
    vtkNew<vtkSlicemapVoxelizer> gpu;
    gpu->GetGPUVoxelizer()->SetTileSizeLimit(c[3]);
    gpu->SetInputData(shells);
    gpu->SetDimensions(c[0], c[1], c[2]);
    gpu->SetMode(vtkSlicemapVoxelizer::SOLID);
    gpu->SetFillRuleToNonZero();
    gpu->Update();
    const SlicemapTest::Comparison r = CompareWithReference(gpu, shells);
    Expect(r.Disagreements >= 0 && r.NonTies() == 0 && r.ExactOccupied > 0,
      "nested shells " + std::to_string(c[0]) + "x" + std::to_string(c[1]) + "x" +
        std::to_string(c[2]) + " (tiles " + std::to_string(c[3]) +
        "): " + std::to_string(r.Disagreements) + " differ, " + std::to_string(r.Ties) + " ties");
  }
}

void ReportFailure(int seed, const SlicemapTest::SceneParts& parts, vtkPolyData* scene,
  vtkSlicemapVoxelizer* gpu, const SlicemapTest::Comparison& r, const SlicemapTest::Comparison& e)
{
  const int* dims = gpu->GetDimensions();
  std::printf("scene %d (%d parts, %d flipped, %d cavities, %d nested; %lld triangles) "
              "%dx%dx%d axis %c%s%s %s: reference %lld differ (%lld ties), exact %lld "
              "differ (%lld ties)  <-- FAIL\n",
    seed, parts.Parts, parts.Flipped, parts.Cavities, parts.Nested,
    static_cast<long long>(scene->GetNumberOfCells()), dims[0], dims[1], dims[2],
    "xyz"[gpu->GetSlicingAxis()], gpu -> GetFuseAxes() ? " fused" : "",
    gpu->GetGridType() ? " adaptive" : "", gpu->GetFillRule() ? "nonzero" : "parity",
    static_cast<long long>(r.Disagreements), static_cast<long long>(r.Ties),
    static_cast<long long>(e.Disagreements), static_cast<long long>(e.Ties));
}

struct Totals
{
  long long Cases = 0, Voxels = 0, Occupied = 0, Disagreements = 0, Ties = 0, Failures = 0;
  void Add(const SlicemapTest::Comparison& r)
  {
    ++this->Cases;
    this->Voxels += r.Voxels;
    this->Occupied += r.ExactOccupied;
    this->Disagreements += r.Disagreements;
    this->Ties += r.Ties;
    this->Failures += r.Disagreements < 0 || r.NonTies() != 0;
  }
  void Print(const char* what) const
  {
    std::printf("%-26s %4lld cases, %10lld voxels, %9lld occupied, %6lld differ, %6lld ties, "
                "%lld failing\n",
      what, this->Cases, this->Voxels, this->Occupied, this->Disagreements, this->Ties,
      this->Failures);
  }
};
}

int TestSlicemapNonZero(int, char*[])
{
  vtkNew<vtkSlicemapVoxelizer> gpu;
  CheckFixedCases(gpu);
  CheckBuffersAndTiles();
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(20080);
  auto next = [&](double lo, double hi)
  {
    random->Next();
    return random->GetRangeValue(lo, hi);
  };
  Totals reference[2], exact[2];
  long long overlapVoxels = 0; // where the two rules differ on the GPU
  SlicemapTest::SceneParts all;
  for (int s = 0; s < NumberOfScenes; ++s)
  {
    SlicemapTest::SceneParts parts;
    vtkSmartPointer<vtkPolyData> scene = SlicemapTest::RandomOverlappingScene(3000 + s, &parts);
    all.Parts += parts.Parts;
    all.Flipped += parts.Flipped;
    all.Cavities += parts.Cavities;
    all.Nested += parts.Nested;
    const int dims[3] = { static_cast<int>(next(12, 81)), static_cast<int>(next(12, 81)),
      static_cast<int>(next(12, 81)) };
    gpu->SetInputData(scene);
    gpu->SetDimensions(dims[0], dims[1], dims[2]);
    gpu->SetModelBounds(0, -1, 0, -1, 0, -1);
    gpu->SetSlicingAxis(static_cast<int>(next(0, 3)) % 3);
    gpu->SetMode(vtkSlicemapVoxelizer::SOLID);
    gpu->SetGridType(
      s % 5 == 4 ? vtkSlicemapVoxelizer::ADAPTIVE_GRID : vtkSlicemapVoxelizer::UNIFORM_GRID);
    gpu->SetFuseAxes(s % 7 == 3 && s % 5 != 4);
    std::vector<unsigned char> result[2];
    for (int rule = 0; rule < 2; ++rule)
    {
      gpu->SetFillRule(rule);
      gpu->Update();
      result[rule] = SlicemapTest::Occupancy(gpu->GetOutput());
      const SlicemapTest::Comparison r = CompareWithReference(gpu, scene);
      reference[rule].Add(r);
      const SlicemapTest::Comparison e = SlicemapTest::CompareWithExact(gpu, scene, TieFraction);
      exact[rule].Add(e);
      if (r.Disagreements < 0 || r.NonTies() != 0 || e.Disagreements < 0 || e.NonTies() != 0)
      {
        ReportFailure(3000 + s, parts, scene, gpu, r, e);
      }
    }
    for (size_t v = 0; v < result[0].size() && v < result[1].size(); ++v)
    {
      overlapVoxels += result[0][v] != result[1][v];
    }
  }
  std::printf("%d scenes of overlapping closed parts (%d parts: %d flipped, %d inward "
              "cavities, %d nested outward shells); GPU against:\n",
    NumberOfScenes, all.Parts, all.Flipped, all.Cavities, all.Nested);
  reference[0].Print("reference, parity");
  reference[1].Print("reference, nonzero");
  exact[0].Print("exact, parity");
  exact[1].Print("exact, nonzero");
  std::printf("%lld voxels where parity and nonzero differ (GPU)\n", overlapVoxels);
  const long long failures = reference[0].Failures + reference[1].Failures + exact[0].Failures +
    exact[1].Failures + SlicemapTest::Failures();
  if (overlapVoxels == 0 || reference[1].Occupied == 0)
  {
    std::printf("The scenes do not exercise the fill rules  <-- FAIL\n");
    return EXIT_FAILURE;
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
