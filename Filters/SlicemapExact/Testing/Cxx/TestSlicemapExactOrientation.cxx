// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The orientation repair end to end, exact backend: CGAL's bunny00 at 128^3
// with 30% of its triangles flipped (fixed seed) gives the nonzero solid of
// the unflipped mesh bit for bit, as given and as a soup (every triangle its
// own points: welded first), with the flipped triangles counted; so does the
// winding rule (equal to nonzero on a closed mesh); parity neither counts nor
// needs it.
#include "SlicemapTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Expect;

// `mesh` with `fraction` of its triangles reversed (drawn from `seed` on
// std::mt19937's raw output) and, with `soup`, every triangle its own three
// points; `flipped`: how many were reversed.
vtkSmartPointer<vtkPolyData> Scrambled(
  vtkPolyData* mesh, double fraction, unsigned int seed, bool soup, vtkIdType& flipped)
{
  vtkNew<vtkPoints> points;
  points->DeepCopy(mesh->GetPoints());
  vtkNew<vtkCellArray> polys;
  std::mt19937 random(seed);
  const auto threshold = static_cast<std::mt19937::result_type>(fraction * 4294967296.0);
  flipped = 0;
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* given = mesh->GetPolys();
  vtkNew<vtkPoints> own;
  for (given->InitTraversal(); given->GetNextCell(npts, ids);)
  {
    vtkIdType t[3] = { ids[0], ids[1], ids[2] };
    if (random() < threshold)
    {
      std::swap(t[1], t[2]);
      ++flipped;
    }
    for (vtkIdType& id : t)
    {
      id = soup ? own->InsertNextPoint(points->GetPoint(id)) : id;
    }
    polys->InsertNextCell(3, t);
  }
  vtkNew<vtkPolyData> result;
  result->SetPoints(soup ? own.Get() : points.Get());
  result->SetPolys(polys);
  return result;
}

std::vector<unsigned char> Solid(vtkSlicemapExactVoxelizer* exact, vtkPolyData* mesh, int fill)
{
  exact->SetInputData(mesh);
  exact->SetDimensions(128, 128, 128);
  exact->SetModeToSolid();
  exact->SetFillRule(fill);
  exact->Update();
  return SlicemapTest::Occupancy(exact->GetOutput());
}
}

int TestSlicemapExactOrientation(int argc, char* argv[])
{
  const auto bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  const std::vector<unsigned char> truth = Solid(exact, bunny, exact->NONZERO);
  Expect(exact->GetNumberOfInconsistentComponents() == 0 &&
      exact->GetNumberOfFlippedTriangles() == 0 && exact->GetNumberOfRepairedComponents() == 0,
    "bunny00 as given: consistent, nothing flipped");
  const vtkIdType occupied = exact->GetNumberOfOccupiedVoxels();
  for (bool soup : { false, true })
  {
    const std::string what = std::string("bunny00, 30% flipped") + (soup ? ", a soup" : "");
    vtkIdType flipped = 0;
    const auto scrambled = Scrambled(bunny, 0.3, 2026, soup, flipped);
    const std::vector<unsigned char> solid = Solid(exact, scrambled, exact->NONZERO);
    std::printf(
      "%s: %lld of %lld triangles flipped, %lld repaired back; %lld voxels (truth %lld)\n",
      what.c_str(), static_cast<long long>(flipped),
      static_cast<long long>(scrambled->GetNumberOfPolys()),
      static_cast<long long>(exact->GetNumberOfFlippedTriangles()),
      static_cast<long long>(exact->GetNumberOfOccupiedVoxels()), static_cast<long long>(occupied));
    Expect(solid == truth, what + ": the nonzero solid of the unflipped mesh, bit for bit");
    Expect(exact->GetNumberOfComponents() == 1 && exact->GetNumberOfInconsistentComponents() == 1 &&
        exact->GetNumberOfRepairedComponents() == 1 &&
        exact->GetNumberOfNonOrientableComponents() == 0 &&
        exact->GetNumberOfFlippedTriangles() == flipped &&
        exact->GetNumberOfReversedComponents() == 0,
      what + ": one component, repaired by flipping exactly the flipped triangles");
    Expect(Solid(exact, scrambled, exact->WINDING) == truth &&
        exact->GetNumberOfFlippedTriangles() == flipped,
      what + ": the winding fill rule repairs it as well (equal to nonzero: closed)");
    Solid(exact, scrambled, exact->PARITY);
    Expect(exact->GetNumberOfFlippedTriangles() == -1 &&
        exact->GetNumberOfInconsistentComponents() == -1,
      what + ": parity ignores orientation (not counted)");
  }
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
