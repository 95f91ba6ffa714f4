// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Ties that float decides exactly: boxes whose faces lie on planes of voxel
// centers or faces, so that every crossing depth, every column on a box edge
// and every crossing on a slice center is a tie, must give the GPU the exact
// backend's voxels with no tie excused (issue 24: `--backend auto` picks
// either, and users compare). Surface, solid parity and solid nonzero, each
// slicing axis:
//  - three overlapping boxes as vtkCubeSource makes them (float and double
//    points) on a 96^3 grid of cubic voxels 0.025 wide whose centers lie on
//    every face (-1.1 + 0.025 i), fused axes and 16-pixel tiles once;
//  - scenes of random boxes (fixed seed), each face on a center or a face of
//    a grid of decimal spacing (a user's numbers: the lattice is only nearly
//    hit in double) or of power-of-two spacing (hit exactly: the symbolic tie
//    rule decides), random diagonals, corners and orientations.
#include "SlicemapTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapGPUVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>

namespace
{
using SlicemapTest::Expect;

// The GPU against the exact backend on `bounds`, every mode, fill rule and
// axis: the voxels that differ (none may).
vtkIdType CompareModes(vtkPolyData* mesh, const int dims[3], const double bounds[6],
  const std::string& name, bool fuse = false, int tileSize = 0)
{
  struct Mode
  {
    const char* Name;
    int Mode;
    int FillRule;
  };
  const Mode modes[3] = { { "surface", vtkSlicemapVoxelizer::SURFACE, vtkSlicemapModes::PARITY },
    { "parity", vtkSlicemapVoxelizer::SOLID, vtkSlicemapModes::PARITY },
    { "nonzero", vtkSlicemapVoxelizer::SOLID, vtkSlicemapModes::NONZERO } };
  vtkIdType total = 0;
  for (const Mode& m : modes)
  {
    for (int axis = 0; axis < (fuse ? 1 : 3); ++axis)
    {
      vtkNew<vtkSlicemapVoxelizer> gpu;
      gpu->GetGPUVoxelizer()->SetTileSizeLimit(tileSize);
      gpu->SetDimensions(dims[0], dims[1], dims[2]);
      gpu->SetModelBounds(bounds);
      gpu->SetMode(m.Mode);
      gpu->SetFillRule(m.FillRule);
      gpu->SetSlicingAxis(axis);
      gpu->SetFuseAxes(fuse);
      const SlicemapTest::Comparison r = SlicemapTest::CompareWithExact(gpu, mesh, 0.0);
      const std::string what =
        name + " " + m.Name + (fuse ? " fused" : " axis " + std::to_string(axis));
      Expect(r.Disagreements == 0 && r.ExactOccupied > 0,
        what + ": " + std::to_string(r.Disagreements) + " voxels differ, exact sets " +
          std::to_string(r.ExactOccupied));
      total += r.Disagreements;
    }
  }
  return total;
}

// The scene: boxes (center, size) appended as vtkCubeSource makes them.
vtkSmartPointer<vtkPolyData> ThreeBoxes(bool doublePoints)
{
  const double boxes[3][6] = { { 0, 0, 0, 2, 1, 1 }, { 0.7, 0.2, 0.1, 1, 2, 1.2 },
    { 0.3, -0.2, 0.4, 1.3, 1.3, 0.5 } };
  vtkNew<vtkAppendPolyData> append;
  for (const auto& b : boxes)
  {
    vtkNew<vtkCubeSource> cube;
    cube->SetCenter(b[0], b[1], b[2]);
    cube->SetXLength(b[3]);
    cube->SetYLength(b[4]);
    cube->SetZLength(b[5]);
    cube->SetOutputPointsPrecision(
      doublePoints ? vtkAlgorithm::DOUBLE_PRECISION : vtkAlgorithm::SINGLE_PRECISION);
    append->AddInputConnection(cube->GetOutputPort());
  }
  append->Update();
  return append->GetOutput();
}

// A closed box over `b` (8 shared corners) into `points` and `polys`: each
// face split along a diagonal drawn from `random`, each triangle listed from
// a random corner; `inward` reverses every triangle.
void AddBox(
  const double b[6], bool inward, std::mt19937& random, vtkPoints* points, vtkCellArray* polys)
{
  const vtkIdType first = points->GetNumberOfPoints();
  for (int i = 0; i < 8; ++i)
  {
    points->InsertNextPoint(b[i & 1], b[2 + ((i >> 1) & 1)], b[4 + ((i >> 2) & 1)]);
  }
  // the faces' corners counter-clockwise seen from outside
  const int faces[6][4] = { { 0, 4, 6, 2 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 2, 3, 1 }, { 4, 5, 7, 6 } };
  for (const auto& f : faces)
  {
    const int d = static_cast<int>(random() % 2); // the diagonal from corner d to d + 2
    const int tris[2][3] = { { f[d], f[d + 1], f[(d + 2) % 4] },
      { f[(d + 2) % 4], f[(d + 3) % 4], f[d] } };
    for (const auto& t : tris)
    {
      const int r = static_cast<int>(random() % 3);
      vtkIdType ids[3];
      for (int k = 0; k < 3; ++k)
      {
        ids[inward ? 2 - k : k] = first + t[(k + r) % 3];
      }
      polys->InsertNextCell(3, ids);
    }
  }
}

// A scene of 1 to 4 random boxes on a random grid: each face on a center or
// a face of the grid, whose spacing is decimal (thousandths) or 1/4.
vtkIdType RandomScene(int scene, std::mt19937& random)
{
  auto next = [&random](int lo, int hi) { return lo + static_cast<int>(random() % (hi - lo)); };
  const bool dyadic = scene % 2 == 1;
  const double unit = dyadic ? 4 : 1000;
  int dims[3], lower[3], step[3]; // lower and step in 1 / unit
  double bounds[6];
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = next(12, 41);
    lower[a] = dyadic ? next(-40, 0) : next(-2000, 0);
    step[a] = dyadic ? 1 : 2 * next(5, 60);
    bounds[2 * a] = lower[a] / unit;
    bounds[2 * a + 1] = (lower[a] + dims[a] * step[a]) / unit;
  }
  vtkNew<vtkPoints> points;
  if (scene % 3 == 0)
  {
    points->SetDataTypeToDouble();
  }
  vtkNew<vtkCellArray> polys;
  const int boxes = next(1, 5);
  for (int i = 0; i < boxes; ++i)
  {
    double b[6];
    for (int a = 0; a < 3; ++a)
    {
      // two distinct lattice points (in half voxels) inside the grid, each
      // the value a user would type: one correctly rounded quotient
      int lo = next(1, 2 * dims[a]), hi = next(1, 2 * dims[a]);
      hi = hi == lo ? lo + 1 : hi;
      if (lo > hi)
      {
        std::swap(lo, hi);
      }
      b[2 * a] = (2 * lower[a] + lo * step[a]) / (2 * unit);
      b[2 * a + 1] = (2 * lower[a] + hi * step[a]) / (2 * unit);
    }
    AddBox(b, random() % 4 == 0, random, points, polys);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return CompareModes(mesh, dims, bounds, "scene " + std::to_string(scene));
}
} // namespace

int TestSlicemapAxisAlignedTies(int, char*[])
{
  const int dims[3] = { 96, 96, 96 };
  const double bounds[6] = { -1.1125, 1.2875, -1.1125, 1.2875, -1.1125, 1.2875 };
  vtkIdType differ = 0;
  for (bool doublePoints : { false, true })
  {
    differ += CompareModes(ThreeBoxes(doublePoints), dims, bounds,
      doublePoints ? "three boxes (double)" : "three boxes");
  }
  differ += CompareModes(ThreeBoxes(false), dims, bounds, "three boxes", true);
  differ += CompareModes(ThreeBoxes(false), dims, bounds, "three boxes, 16-pixel tiles", false, 16);
  std::mt19937 random(24);
  for (int scene = 0; scene < 40; ++scene)
  {
    differ += RandomScene(scene, random);
  }
  std::printf("axis-aligned ties: %lld voxels differ\n", static_cast<long long>(differ));
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
