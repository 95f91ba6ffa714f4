// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The exact reference's fast column-crossing solid agrees with CGAL's
// Side_of_triangle_mesh at every voxel center, on closed CGAL meshes and
// generated shapes, along all three axes (no tolerance: both are exact).
#include "SlicemapTestUtilities.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>
#include <string>

namespace
{
vtkUnsignedCharArray* Solid(
  vtkSlicemapExactVoxelizer* exact, vtkPolyData* mesh, const int dims[3], int axis, bool side)
{
  exact->SetInputData(mesh);
  exact->SetDimensions(dims[0], dims[1], dims[2]);
  exact->SetSlicingAxis(axis);
  exact->SetModeToSolid();
  exact->SetFillRuleToParity();
  exact->SetUseSideOfTriangleMesh(side);
  exact->Update();
  return vtkUnsignedCharArray::SafeDownCast(exact->GetOutput()->GetPointData()->GetScalars());
}
}

int TestSlicemapExactReference(int argc, char* argv[])
{
  struct Mesh
  {
    std::string Name;
    vtkSmartPointer<vtkPolyData> Data;
  };
  const Mesh meshes[] = {
    { "bunny00", SlicemapTest::ReadCGALMesh(argc, argv, "bunny00") },
    { "armadillo", SlicemapTest::ReadCGALMesh(argc, argv, "armadillo") },
    { "elephant", SlicemapTest::ReadCGALMesh(argc, argv, "elephant") },
    { "sphere", SlicemapTest::RandomlyPlaced(SlicemapTest::MakeSphere(1.0, 32), 3) },
    { "torus", SlicemapTest::RandomlyPlaced(SlicemapTest::MakeTorus(1.0, 0.4, 40), 11) },
  };
  const int dims[3] = { 41, 56, 37 };
  int failures = 0;
  vtkNew<vtkSlicemapExactVoxelizer> parity, side;
  for (const Mesh& m : meshes)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      vtkUnsignedCharArray* a = Solid(parity, m.Data, dims, axis, false);
      vtkUnsignedCharArray* b = Solid(side, m.Data, dims, axis, true);
      vtkIdType differ = 0, occupied = 0;
      for (vtkIdType i = 0; a && b && i < a->GetNumberOfValues(); ++i)
      {
        differ += a->GetValue(i) != b->GetValue(i);
        occupied += a->GetValue(i);
      }
      std::printf("%-10s axis %c: %8lld inside, %lld differ\n", m.Name.c_str(), "xyz"[axis],
        static_cast<long long>(occupied), static_cast<long long>(differ));
      if (!a || !b || differ != 0 || occupied == 0)
      {
        ++failures;
      }
    }
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
