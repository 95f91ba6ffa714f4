// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Property test: random closed meshes voxelized by the GPU and by the exact
// CGAL reference on random grids agree on every voxel outside ties.
//
// Shapes (fixed seeds): unions of 2-4 randomly scaled, rotated and placed
// spheres and boxes merged into one watertight surface by CGAL corefinement,
// placed at random scales (1e-2 .. 1e2) and far from the origin; convex hulls
// of random points in random ellipsoids. Each shape gets three cases: random
// dims (6..80 per axis), slicing axis, mode (solid twice as often), and in a
// quarter of the cases user bounds that clip the shape. Tie rule as in
// TestSlicemapAgainstExact (the exact answer on the grid moved by 1/100 voxel).
#include "SlicemapRandomShapes.h"
#include "SlicemapTestUtilities.h"

#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSlicemapVoxelizer.h"

#include <cstdio>
#include <cstdlib>

namespace
{
constexpr double TieFraction = 0.01;
constexpr int NumberOfShapes = 150; // x 3 cases
}

int TestSlicemapRandomShapes(int, char*[])
{
  vtkNew<vtkSlicemapVoxelizer> gpu;
  gpu->SetFillRuleToParity();
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(20061);
  auto next = [&](double lo, double hi)
  {
    random->Next();
    return random->GetRangeValue(lo, hi);
  };
  int failures = 0, cases = 0;
  long long voxels = 0, occupied = 0, disagreements = 0, ties = 0;
  for (int s = 0; s < NumberOfShapes; ++s)
  {
    const bool isUnion = s % 2 == 0;
    const unsigned int seed = 1000 + s;
    vtkSmartPointer<vtkPolyData> mesh =
      isUnion ? SlicemapTest::RandomUnion(seed) : SlicemapTest::RandomConvexHull(seed);
    const char* kind = isUnion ? "union" : "hull";
    if (mesh->GetNumberOfCells() == 0 || !SlicemapTest::IsWatertight(mesh))
    {
      std::printf("%s %u: not a watertight mesh (%lld triangles)  <-- FAIL\n", kind, seed,
        static_cast<long long>(mesh->GetNumberOfCells()));
      ++failures;
      continue;
    }
    double bounds[6];
    mesh->GetBounds(bounds);
    for (int c = 0; c < 3; ++c, ++cases)
    {
      const int dims[3] = { static_cast<int>(next(6, 129)), static_cast<int>(next(6, 129)),
        static_cast<int>(next(6, 129)) };
      const int axis = static_cast<int>(next(0, 3)) % 3;
      const int mode = next(0, 3) < 1 ? vtkSlicemapVoxelizer::SURFACE : vtkSlicemapVoxelizer::SOLID;
      gpu->SetDimensions(dims[0], dims[1], dims[2]);
      gpu->SetSlicingAxis(axis);
      gpu->SetMode(mode);
      const bool clip = next(0, 4) < 1;
      if (clip)
      {
        double user[6];
        for (int a = 0; a < 3; ++a)
        {
          const double lo = bounds[2 * a], size = bounds[2 * a + 1] - bounds[2 * a];
          user[2 * a] = lo + size * next(-0.2, 0.4);
          user[2 * a + 1] = lo + size * next(0.6, 1.2);
        }
        gpu->SetModelBounds(user);
      }
      else
      {
        gpu->SetModelBounds(0, -1, 0, -1, 0, -1);
      }
      const SlicemapTest::Comparison r = SlicemapTest::CompareWithExact(gpu, mesh, TieFraction);
      voxels += r.Voxels;
      occupied += r.ExactOccupied;
      disagreements += r.Disagreements;
      ties += r.Ties;
      if (r.Disagreements < 0 || r.NonTies() != 0)
      {
        ++failures;
        std::printf("%s %u (%lld triangles) %dx%dx%d axis %c %s%s: %lld differ, %lld ties  "
                    "<-- FAIL\n",
          kind, seed, static_cast<long long>(mesh->GetNumberOfCells()), dims[0], dims[1], dims[2],
          "xyz"[axis], mode == vtkSlicemapVoxelizer::SOLID ? "solid" : "surface",
          clip ? " clipped" : "", static_cast<long long>(r.Disagreements),
          static_cast<long long>(r.Ties));
      }
    }
  }
  std::printf("%d cases on %d random closed meshes: %lld voxels, %lld occupied (exact), "
              "%lld differ, %lld of them ties, %d failing case(s)\n",
    cases, NumberOfShapes, voxels, occupied, disagreements, ties, failures);
  if (occupied == 0)
  {
    return EXIT_FAILURE;
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
