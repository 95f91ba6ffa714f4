// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The conservative voxels of the floating-point filter (vtkSlicemapTriangleBoxFilter,
// UseConservativeFilter on) equal those of CGAL's exact triangle-box test alone,
// voxel for voxel: on CGAL meshes, random shapes, and triangle soups (fixed seeds)
// of thin, needle and degenerate triangles and of triangles with vertices, edges
// and faces exactly on voxel faces, small and spanning the grid, along all three
// slicing axes; and on a grid fine enough that most triangles lie inside one
// voxel, cutting the mesh.
#include "SlicemapRandomShapes.h"
#include "SlicemapTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace
{
// Triangles on the lattice of a 20^3 grid over [0, 10]^3 (faces at the
// multiples of 1/2): vertices at multiples of 1/4, so that vertices, edges and
// whole triangles lie on voxel faces; some are needles, slivers or segments.
// Edges reach `reach` quarters along each axis: 4 keeps them within about two
// voxels, 32 spans most of the grid (columns long enough to be walked).
vtkSmartPointer<vtkPolyData> LatticeSoup(unsigned int seed, int count, int reach = 4)
{
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> base(0, 40), step(-reach, reach);
  std::uniform_real_distribution<double> tiny(-1e-12, 1e-12);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  for (int t = 0; t < count; ++t)
  {
    double v[3][3];
    for (int a = 0; a < 3; ++a)
    {
      v[0][a] = 0.25 * base(random);
      v[1][a] = std::min(10.0, std::max(0.0, v[0][a] + 0.25 * step(random)));
      v[2][a] = std::min(10.0, std::max(0.0, v[0][a] + 0.25 * step(random)));
    }
    switch (t % 5)
    {
      case 1: // a needle or sliver: the third vertex barely off the first edge
        for (int a = 0; a < 3; ++a)
        {
          v[2][a] = 0.5 * (v[0][a] + v[1][a]) + tiny(random);
        }
        break;
      case 2: // a segment: the third vertex on the first edge
        for (int a = 0; a < 3; ++a)
        {
          v[2][a] = v[0][a] + 0.25 * (v[1][a] - v[0][a]);
        }
        break;
      case 3: // flat on a voxel face plane
        v[1][t % 3] = v[2][t % 3] = v[0][t % 3] = 0.5 * static_cast<int>(2 * v[0][t % 3]);
        break;
      default:
        break;
    }
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k)
    {
      ids[k] = points->InsertNextPoint(v[k]);
    }
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> soup;
  soup->SetPoints(points);
  soup->SetPolys(polys);
  return soup;
}

vtkIdType CompareFilter(
  const std::string& name, vtkPolyData* mesh, const int dims[3], const double* bounds)
{
  vtkNew<vtkSlicemapExactVoxelizer> fast, exact;
  std::vector<unsigned char> result[2];
  vtkSlicemapExactVoxelizer* voxelizers[2] = { fast, exact };
  vtkIdType worst = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int i = 0; i < 2; ++i)
    {
      vtkSlicemapExactVoxelizer* v = voxelizers[i];
      v->SetInputData(mesh);
      v->SetDimensions(dims[0], dims[1], dims[2]);
      if (bounds)
      {
        v->SetModelBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
        v->SetBoundsPadding(0.0);
      }
      v->SetSlicingAxis(axis);
      v->SetModeToConservative();
      v->SetUseConservativeFilter(i == 0);
      v->Update();
      result[i] = SlicemapTest::Occupancy(v->GetOutput());
    }
    vtkIdType differ = 0, occupied = 0;
    for (size_t k = 0; k < result[0].size(); ++k)
    {
      differ += result[0][k] != result[1][k];
      occupied += result[1][k] != 0;
    }
    differ += result[0].size() != result[1].size() || result[0].empty();
    std::printf("%-14s axis %c: %8lld voxels, %lld differ\n", name.c_str(), "xyz"[axis],
      static_cast<long long>(occupied), static_cast<long long>(differ));
    SlicemapTest::Expect(differ == 0 && occupied > 0, name + ": the filter equals CGAL alone");
    worst = std::max(worst, differ);
  }
  return worst;
}
}

int TestSlicemapExactConservativeFilter(int argc, char* argv[])
{
  const int dims[3] = { 41, 56, 37 };
  CompareFilter("bunny00", SlicemapTest::ReadCGALMesh(argc, argv, "bunny00"), dims, nullptr);
  CompareFilter("elephant", SlicemapTest::ReadCGALMesh(argc, argv, "elephant"), dims, nullptr);
  CompareFilter("torus", SlicemapTest::RandomlyPlaced(SlicemapTest::MakeTorus(1.0, 0.4, 40), 11),
    dims, nullptr);
  for (unsigned int seed = 1; seed <= 3; ++seed)
  {
    CompareFilter(
      "hull " + std::to_string(seed), SlicemapTest::RandomConvexHull(seed), dims, nullptr);
    CompareFilter("union " + std::to_string(seed), SlicemapTest::RandomUnion(seed), dims, nullptr);
  }
  // fine voxels: most triangles inside one voxel (no test), and bounds that cut
  // the mesh, so that some lie partly outside the grid
  const int fine[3] = { 150, 170, 140 };
  const double cut[6] = { -0.3, 0.2, -0.45, 0.5, -0.39, 0.1 };
  CompareFilter("bunny00 fine", SlicemapTest::ReadCGALMesh(argc, argv, "bunny00"), fine, cut);
  const int lattice[3] = { 20, 20, 20 };
  const double box[6] = { 0, 10, 0, 10, 0, 10 };
  for (unsigned int seed = 1; seed <= 4; ++seed)
  {
    CompareFilter("lattice " + std::to_string(seed), LatticeSoup(seed, 400), lattice, box);
  }
  for (unsigned int seed = 1; seed <= 2; ++seed)
  {
    CompareFilter("lattice big " + std::to_string(seed), LatticeSoup(seed, 60, 32), lattice, box);
  }
  return SlicemapTest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
