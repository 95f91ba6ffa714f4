// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Output reuse (vtkSlicemapOccupancyAllocation): an update refills the
// previous update's Occupancy array in place only when no one but the output
// holds it and its size fits, and every result equals a fresh filter's; an
// array a caller still holds keeps its values. GPU and exact backends, all
// three slicing axes (the unpack's three memory layouts).
#include "SlicemapTestUtilities.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkUnsignedCharArray.h"

#include <cstdlib>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Expect;
using SlicemapTest::Occupancy;

struct Settings
{
  int Dims[3];
  int Axis;
  int Mode;
};

template <typename Filter>
void Configure(Filter* filter, vtkPolyData* mesh, const Settings& s)
{
  filter->SetInputData(mesh);
  filter->SetDimensions(s.Dims[0], s.Dims[1], s.Dims[2]);
  filter->SetSlicingAxis(s.Axis);
  filter->SetMode(s.Mode);
  filter->SetFillRuleToParity();
}

// The volume of a new filter of the same backend and settings (piece p of 3
// when p >= 0).
template <typename Filter>
std::vector<unsigned char> Fresh(vtkPolyData* mesh, const Settings& s, int piece = -1)
{
  vtkNew<Filter> fresh;
  Configure(fresh.Get(), mesh, s);
  if (piece >= 0)
  {
    fresh->UpdatePiece(piece, 3, 0);
  }
  else
  {
    fresh->Update();
  }
  return Occupancy(fresh->GetOutput());
}

vtkDataArray* Scalars(vtkAlgorithm* filter)
{
  return vtkImageData::SafeDownCast(filter->GetOutputDataObject(0))->GetPointData()->GetScalars();
}

template <typename Filter>
void Check(vtkPolyData* mesh, const std::string& backend, int axis)
{
  const std::string name = backend + " axis " + std::to_string(axis) + ": ";
  const int S = vtkSlicemapVoxelizerBase::SURFACE, V = vtkSlicemapVoxelizerBase::SOLID;
  Settings s = { { 61, 47, 53 }, axis, S };
  vtkNew<Filter> filter;
  Configure(filter.Get(), mesh, s);
  filter->Update();
  Expect(Occupancy(filter->GetOutput()) == Fresh<Filter>(mesh, s), name + "first update");
  vtkDataArray* first = Scalars(filter);

  // no one else holds the array: refilled in place
  s.Mode = V;
  Configure(filter.Get(), mesh, s);
  filter->Update();
  Expect(Scalars(filter) == first, name + "an unshared array of the same size is reused");
  Expect(Occupancy(filter->GetOutput()) == Fresh<Filter>(mesh, s), name + "refilled = fresh");

  // the caller holds it: a new array, the held one untouched
  vtkSmartPointer<vtkDataArray> held = Scalars(filter);
  const std::vector<unsigned char> solid = Occupancy(filter->GetOutput());
  s.Mode = S;
  Configure(filter.Get(), mesh, s);
  filter->Update();
  Expect(Scalars(filter) != held.Get(), name + "a held array is not reused");
  auto* heldBytes = vtkUnsignedCharArray::SafeDownCast(held);
  Expect(heldBytes &&
      std::vector<unsigned char>(heldBytes->GetPointer(0),
        heldBytes->GetPointer(0) + heldBytes->GetNumberOfValues()) == solid,
    name + "the held array keeps the previous volume");
  Expect(Occupancy(filter->GetOutput()) == Fresh<Filter>(mesh, s), name + "new = fresh");
  held = nullptr;

  // other sizes: another dims, then a piece after the whole
  s.Dims[0] = 40;
  Configure(filter.Get(), mesh, s);
  filter->Update();
  Expect(Scalars(filter)->GetNumberOfValues() == 40 * 47 * 53, name + "resized");
  Expect(Occupancy(filter->GetOutput()) == Fresh<Filter>(mesh, s), name + "resized = fresh");
  filter->UpdatePiece(1, 3, 0);
  Expect(Occupancy(filter->GetOutput()) == Fresh<Filter>(mesh, s, 1), name + "piece = fresh");
}
}

int TestSlicemapOutputReuse(int argc, char* argv[])
{
  const auto bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  if (bunny->GetNumberOfCells() == 0)
  {
    return EXIT_FAILURE;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    Check<vtkSlicemapVoxelizer>(bunny, "gpu", axis);
    Check<vtkSlicemapExactVoxelizer>(bunny, "exact", axis);
  }
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
