// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Determinism: the same input gives a bit-identical packed slicemap run to
// run, in a fresh filter (new GL context), and for any order of its triangles,
// any numbering of its points and any rotation of each triangle's vertices,
// on the GPU and on the exact reference.
#include "SlicemapRandomShapes.h"
#include "SlicemapTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkImageData.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

namespace
{
enum Reorder
{
  SHUFFLE_TRIANGLES,
  REVERSE_TRIANGLES,
  RENUMBER_POINTS,
  ROTATE_VERTICES
};
const char* ReorderNames[] = { "shuffled triangles", "reversed triangles", "renumbered points",
  "rotated vertices" };

// The same surface with its triangles, points or vertices in another order.
vtkSmartPointer<vtkPolyData> Reordered(vtkPolyData* mesh, int how, unsigned int seed)
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(seed);
  auto shuffle = [&](std::vector<vtkIdType>& order)
  {
    for (size_t i = order.size(); i > 1; --i) // Fisher-Yates
    {
      random->Next();
      std::swap(order[i - 1], order[static_cast<size_t>(random->GetValue() * i) % i]);
    }
  };
  const vtkIdType numPoints = mesh->GetNumberOfPoints();
  std::vector<vtkIdType> newId(numPoints);
  std::iota(newId.begin(), newId.end(), 0);
  if (how == RENUMBER_POINTS)
  {
    shuffle(newId);
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(mesh->GetPoints()->GetDataType());
  points->SetNumberOfPoints(numPoints);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    points->SetPoint(newId[i], mesh->GetPoint(i));
  }
  std::vector<std::vector<vtkIdType>> cells;
  vtkCellArray* polys = mesh->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    polys->GetCellAtId(c, n, ids);
    std::vector<vtkIdType> cell(ids, ids + n);
    for (vtkIdType& id : cell)
    {
      id = newId[id];
    }
    if (how == ROTATE_VERTICES)
    {
      std::rotate(cell.begin(), cell.begin() + (c % n), cell.end());
    }
    cells.push_back(cell);
  }
  std::vector<vtkIdType> order(cells.size());
  std::iota(order.begin(), order.end(), 0);
  if (how == SHUFFLE_TRIANGLES)
  {
    shuffle(order);
  }
  else if (how == REVERSE_TRIANGLES)
  {
    std::reverse(order.begin(), order.end());
  }
  vtkNew<vtkCellArray> out;
  for (vtkIdType c : order)
  {
    out->InsertNextCell(static_cast<vtkIdType>(cells[c].size()), cells[c].data());
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(points);
  result->SetPolys(out);
  return result;
}

std::vector<unsigned int> Packed(vtkSlicemapVoxelizerBase* filter, vtkPolyData* mesh)
{
  filter->SetInputData(mesh);
  filter->GenerateOccupancyOff();
  filter->GeneratePackedSlicemapOn();
  filter->Update();
  return SlicemapTest::Packed(filter);
}

template <typename Filter>
void Configure(Filter* filter, const int dims[3], int axis, int mode, const double bounds[6])
{
  filter->SetDimensions(dims[0], dims[1], dims[2]);
  filter->SetSlicingAxis(axis);
  filter->SetMode(mode);
  filter->SetModelBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
}

struct Case
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Mesh;
  int Dims[3];
  int Axis;
  int Mode;
};
}

int TestSlicemapDeterminism(int argc, char* argv[])
{
  const auto bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  const auto dragon = SlicemapTest::ReadCGALMesh(argc, argv, "ChineseDragon-10kv");
  const auto shape = SlicemapTest::RandomUnion(7);
  if (bunny->GetNumberOfCells() == 0 || dragon->GetNumberOfCells() == 0 ||
    shape->GetNumberOfCells() == 0)
  {
    return EXIT_FAILURE;
  }
  const int S = vtkSlicemapVoxelizer::SURFACE, V = vtkSlicemapVoxelizer::SOLID;
  const std::vector<Case> cases = {
    { "bunny00", bunny, { 128, 128, 128 }, 2, V },
    { "bunny00", bunny, { 100, 90, 1100 }, 2, S }, // two passes
    { "ChineseDragon-10kv", dragon, { 96, 80, 64 }, 0, S },
    { "random union", shape, { 70, 64, 90 }, 1, V },
  };
  int failures = 0;
  vtkNew<vtkSlicemapVoxelizer> gpu;
  gpu->SetFillRuleToParity();
  for (const Case& c : cases)
  {
    // the grid of the original, kept for every reordering (bounds are the same anyway)
    double bounds[6];
    const double automatic[6] = { 0, -1, 0, -1, 0, -1 };
    Configure(gpu.Get(), c.Dims, c.Axis, c.Mode, automatic);
    const std::vector<unsigned int> reference = Packed(gpu, c.Mesh);
    gpu->GetGridBounds(bounds);
    Configure(gpu.Get(), c.Dims, c.Axis, c.Mode, bounds);
    vtkNew<vtkSlicemapExactVoxelizer> exact;
    exact->SetFillRuleToParity();
    Configure(exact.Get(), c.Dims, c.Axis, c.Mode, bounds);
    const std::vector<unsigned int> exactReference = Packed(exact, c.Mesh);
    long long set = 0;
    for (unsigned int w : reference)
    {
      set += __builtin_popcount(w);
    }
    std::printf("%-20s %dx%dx%d axis %c %-7s: %lld voxels set\n", c.Name.c_str(), c.Dims[0],
      c.Dims[1], c.Dims[2], "xyz"[c.Axis], c.Mode == V ? "solid" : "surface", set);
    auto expect = [&](bool same, const std::string& what)
    {
      if (!same)
      {
        std::printf("  %s: not bit-identical  <-- FAIL\n", what.c_str());
        ++failures;
      }
    };
    expect(!reference.empty() && set > 0, "the reference run");
    gpu->Modified();
    expect(Packed(gpu, c.Mesh) == reference, "GPU run again");
    {
      vtkNew<vtkSlicemapVoxelizer> fresh;
      fresh->SetFillRuleToParity(); // a new GL context
      Configure(fresh.Get(), c.Dims, c.Axis, c.Mode, bounds);
      expect(Packed(fresh, c.Mesh) == reference, "GPU in a fresh filter");
    }
    for (int how = SHUFFLE_TRIANGLES; how <= ROTATE_VERTICES; ++how)
    {
      for (unsigned int seed : { 1u, 2u })
      {
        const auto mesh = Reordered(c.Mesh, how, seed);
        expect(Packed(gpu, mesh) == reference, std::string("GPU, ") + ReorderNames[how]);
        expect(Packed(exact, mesh) == exactReference, std::string("exact, ") + ReorderNames[how]);
        if (how == REVERSE_TRIANGLES)
        {
          break; // one way to reverse
        }
      }
    }
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
