// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The exact backend's nonzero fill rule (winding number from signed
// crossings):
// - on closed meshes whose parts do not overlap it equals CGAL's
//   Side_of_triangle_mesh (and parity) at every voxel centre, on every axis,
//   fused and on the adaptive grid;
// - where parts overlap (two spheres: the lens; nested shells with an
//   inward-facing cavity and an island; overlapping boxes and tori) it equals an independent
//   winding number, the sum of signed solid angles in double, at every centre off the surface;
// - a closed component facing inward and lying in no other is reversed
//   (filled), an inward shell inside another stays a cavity;
// - long columns (120 slices: several words, the last one partial) with many
//   crossings and winding numbers up to 3 equal the winding number, on every
//   axis; an open cup (columns with an unbalanced total) equals parity.
#include "SlicemapTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkReverseSense.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkStructuredGrid.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Expect;
using Vec = std::array<double, 3>;

vtkSmartPointer<vtkPolyData> Moved(
  vtkPolyData* mesh, double x, double y, double z, double angle = 0.0)
{
  vtkNew<vtkTransform> transform;
  transform->Translate(x, y, z);
  transform->RotateWXYZ(angle, 1.0, 2.0, 3.0);
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetTransform(transform);
  move->SetInputData(mesh);
  move->Update();
  return move->GetOutput();
}

vtkSmartPointer<vtkPolyData> Flipped(vtkPolyData* mesh)
{
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(mesh);
  reverse->ReverseCellsOn();
  reverse->ReverseNormalsOff();
  reverse->Update();
  return reverse->GetOutput();
}

vtkSmartPointer<vtkPolyData> Append(std::initializer_list<vtkSmartPointer<vtkPolyData>> parts)
{
  vtkNew<vtkAppendPolyData> append;
  for (const auto& part : parts)
  {
    append->AddInputData(part);
  }
  append->Update();
  return append->GetOutput();
}

// The triangles of `mesh`, 3 corners each (read once: vtkCellArray's
// traversal is not thread-safe).
std::vector<Vec> Corners(vtkPolyData* mesh)
{
  std::vector<Vec> corners;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    for (vtkIdType k = 0; npts == 3 && k < 3; ++k)
    {
      corners.emplace_back();
      mesh->GetPoint(ids[k], corners.back().data());
    }
  }
  return corners;
}

// The winding number of triangles `corners` around p: signed solid angles / 4 pi.
double WindingNumber(const std::vector<Vec>& corners, const Vec& p)
{
  auto dot = [](const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  double sum = 0.0;
  for (size_t t = 0; t + 2 < corners.size(); t += 3)
  {
    Vec v[3];
    for (int k = 0; k < 3; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        v[k][i] = corners[t + k][i] - p[i];
      }
    }
    const double la = std::sqrt(dot(v[0], v[0])), lb = std::sqrt(dot(v[1], v[1])),
                 lc = std::sqrt(dot(v[2], v[2]));
    const double det = v[0][0] * (v[1][1] * v[2][2] - v[1][2] * v[2][1]) -
      v[0][1] * (v[1][0] * v[2][2] - v[1][2] * v[2][0]) +
      v[0][2] * (v[1][0] * v[2][1] - v[1][1] * v[2][0]);
    const double den =
      la * lb * lc + dot(v[0], v[1]) * lc + dot(v[0], v[2]) * lb + dot(v[1], v[2]) * la;
    sum += 2.0 * std::atan2(det, den);
  }
  return sum / (4.0 * M_PI);
}

struct Agreement
{
  vtkIdType Inside = 0, Differ = 0, Ties = 0;
};

// The occupancy at `centers` against winding number != 0 of `reference`;
// centres whose winding is not within 0.25 of an integer lie on the surface (ties).
Agreement AgainstWinding(vtkPolyData* reference, vtkPoints* centers, vtkDataArray* occupancy)
{
  const vtkIdType n = centers->GetNumberOfPoints();
  const std::vector<Vec> corners = Corners(reference);
  std::vector<signed char> verdict(n);
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        Vec p;
        centers->GetPoint(i, p.data());
        const double w = WindingNumber(corners, p);
        const double r = std::round(w);
        verdict[i] = std::abs(w - r) > 0.25 ? -1 : (r != 0.0);
      }
    });
  Agreement a;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const int set = occupancy->GetTuple1(i) != 0;
    a.Inside += set;
    if (verdict[i] < 0)
    {
      ++a.Ties;
    }
    else
    {
      a.Differ += verdict[i] != set;
    }
  }
  return a;
}

void Configure(vtkSlicemapExactVoxelizer* exact, vtkPolyData* mesh, int axis, int fill)
{
  exact->SetInputData(mesh);
  exact->SetDimensions(30, 28, 26);
  exact->SetModeToSolid();
  exact->SetFillRule(fill);
  exact->SetSlicingAxis(axis);
  exact->SetFuseAxes(0);
  exact->SetGridTypeToUniform();
  exact->SetUseSideOfTriangleMesh(0);
}

vtkIdType Run(vtkSlicemapExactVoxelizer* exact)
{
  exact->Update();
  return exact->GetNumberOfOccupiedVoxels();
}

// Overlapping parts: nonzero against the independent winding number of
// `reference` (the mesh as nonzero should see it), uniform on each axis, fused,
// adaptive. Returns the uniform z-axis count.
vtkIdType CheckOverlap(const std::string& name, vtkPolyData* mesh, vtkPolyData* reference)
{
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  vtkIdType zCount = 0;
  for (int variant = 0; variant < 5; ++variant)
  {
    Configure(exact, mesh, variant < 3 ? variant : 2, vtkSlicemapExactVoxelizer::NONZERO);
    exact->SetFuseAxes(variant == 3);
    if (variant == 4)
    {
      exact->SetGridTypeToAdaptive();
      exact->GenerateAdaptiveGridOn();
    }
    const vtkIdType count = Run(exact);
    zCount = variant == 2 ? count : zCount;
    vtkPoints* centers = nullptr;
    vtkDataArray* occupancy = exact->GetOutput()->GetPointData()->GetScalars();
    vtkNew<vtkPoints> uniform;
    if (variant == 4)
    {
      centers = exact->GetAdaptiveOutput()->GetPoints();
      occupancy = exact->GetAdaptiveOutput()->GetPointData()->GetScalars();
    }
    else
    {
      vtkImageData* image = exact->GetOutput();
      uniform->SetNumberOfPoints(image->GetNumberOfPoints());
      for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
      {
        uniform->SetPoint(i, image->GetPoint(i));
      }
      centers = uniform;
    }
    const Agreement a = AgainstWinding(reference, centers, occupancy);
    const char* what[] = { "x", "y", "z", "fused", "adaptive" };
    std::printf("%-14s %-8s nonzero %6lld inside, %lld differ from the winding number, "
                "%lld on the surface\n",
      name.c_str(), what[variant], static_cast<long long>(a.Inside),
      static_cast<long long>(a.Differ), static_cast<long long>(a.Ties));
    Expect(a.Differ == 0 && a.Inside > 0, name + " " + what[variant] + ": nonzero = winding");
  }
  return zCount;
}

// Parts that do not overlap: nonzero = Side_of_triangle_mesh = parity.
void CheckClean(const std::string& name, vtkPolyData* mesh)
{
  vtkNew<vtkSlicemapExactVoxelizer> nonzero, side;
  for (int axis = 0; axis < 3; ++axis)
  {
    Configure(nonzero, mesh, axis, vtkSlicemapExactVoxelizer::NONZERO);
    Configure(side, mesh, axis, vtkSlicemapExactVoxelizer::PARITY);
    side->SetUseSideOfTriangleMesh(1);
    Run(nonzero);
    Run(side);
    const auto a = SlicemapTest::Occupancy(nonzero->GetOutput());
    const auto b = SlicemapTest::Occupancy(side->GetOutput());
    vtkIdType differ = 0;
    for (size_t i = 0; i < a.size() && a.size() == b.size(); ++i)
    {
      differ += a[i] != b[i];
    }
    std::printf("%-14s axis %c: nonzero %6lld inside, %lld differ from Side_of_triangle_mesh\n",
      name.c_str(), "xyz"[axis], static_cast<long long>(nonzero->GetNumberOfOccupiedVoxels()),
      static_cast<long long>(differ));
    Expect(a.size() == b.size() && differ == 0 && nonzero->GetNumberOfOccupiedVoxels() > 0,
      name + ": nonzero = Side_of_triangle_mesh");
    Expect(nonzero->GetNumberOfOddColumns() == 0, name + ": balanced columns");
  }
  // fused and adaptive: bit-identical to parity on a clean mesh
  for (int variant = 0; variant < 2; ++variant)
  {
    std::vector<unsigned char> results[2];
    for (int fill = 0; fill < 2; ++fill)
    {
      Configure(nonzero, mesh, 1, fill);
      nonzero->SetFuseAxes(variant == 0);
      if (variant == 1)
      {
        nonzero->SetGridTypeToAdaptive();
      }
      Run(nonzero);
      results[fill] = SlicemapTest::Occupancy(nonzero->GetOutput());
    }
    Expect(results[0] == results[1] && !results[0].empty(),
      name + (variant == 0 ? " fused" : " adaptive") + ": nonzero = parity");
  }
}

// `mesh` without the triangles that have a point above z = `top` (open).
vtkSmartPointer<vtkPolyData> CutAbove(vtkPolyData* mesh, double top)
{
  vtkNew<vtkCellArray> kept;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    bool below = true;
    for (vtkIdType k = 0; k < npts; ++k)
    {
      below = below && mesh->GetPoint(ids[k])[2] <= top;
    }
    if (below)
    {
      kept->InsertNextCell(npts, ids);
    }
  }
  auto cut = vtkSmartPointer<vtkPolyData>::New();
  cut->SetPoints(mesh->GetPoints());
  cut->SetPolys(kept);
  return cut;
}

// Overlapping balls along the diagonal, smaller ones inside some (winding up
// to 3).
vtkSmartPointer<vtkPolyData> Stack()
{
  vtkNew<vtkAppendPolyData> append;
  for (int k = 0; k < 8; ++k)
  {
    append->AddInputData(
      Moved(SlicemapTest::MakeSphere(0.6, 6), 0.5 * k, 0.45 * k, 0.4 * k, 20.0 * k));
    if (k % 3 == 1)
    {
      append->AddInputData(
        Moved(SlicemapTest::MakeSphere(0.3, 5), 0.5 * k + 0.2, 0.45 * k, 0.4 * k + 0.2));
    }
  }
  append->Update();
  return append->GetOutput();
}

// Columns of 120 slices along each axis (10 rows: bands of 4 rows, the last
// one partial): the stack against the winding number, the open cup against
// parity (unbalanced columns where the column goes through its opening, z).
void CheckLongColumns(vtkPolyData* stack, vtkPolyData* cup)
{
  vtkNew<vtkSlicemapExactVoxelizer> exact, parity;
  for (int axis = 0; axis < 3; ++axis)
  {
    int dims[3][3] = { { 120, 12, 10 }, { 12, 120, 10 }, { 12, 10, 120 } }; // 10 rows
    Configure(exact, stack, axis, vtkSlicemapExactVoxelizer::NONZERO);
    exact->SetDimensions(dims[axis]);
    Run(exact);
    vtkImageData* image = exact->GetOutput();
    vtkNew<vtkPoints> centers;
    centers->SetNumberOfPoints(image->GetNumberOfPoints());
    for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
    {
      centers->SetPoint(i, image->GetPoint(i));
    }
    const Agreement a = AgainstWinding(stack, centers, image->GetPointData()->GetScalars());
    std::printf("long columns   axis %c: nonzero %6lld inside, %lld differ from the winding "
                "number, %lld on the surface\n",
      "xyz"[axis], static_cast<long long>(a.Inside), static_cast<long long>(a.Differ),
      static_cast<long long>(a.Ties));
    Expect(a.Differ == 0 && a.Inside > 0, "long columns: nonzero = winding");

    Configure(exact, cup, axis, vtkSlicemapExactVoxelizer::NONZERO);
    Configure(parity, cup, axis, vtkSlicemapExactVoxelizer::PARITY);
    exact->SetDimensions(dims[axis]);
    parity->SetDimensions(dims[axis]);
    Run(exact);
    Run(parity);
    const auto bits = SlicemapTest::Occupancy(exact->GetOutput());
    std::printf("open cup       axis %c: nonzero %6lld inside, %lld unbalanced columns\n",
      "xyz"[axis], static_cast<long long>(exact->GetNumberOfOccupiedVoxels()),
      static_cast<long long>(exact->GetNumberOfOddColumns()));
    Expect(bits == SlicemapTest::Occupancy(parity->GetOutput()) && !bits.empty() &&
        exact->GetNumberOfOccupiedVoxels() > 0,
      "open cup: nonzero = parity");
    Expect((axis < 2 || exact->GetNumberOfOddColumns() > 0) &&
        exact->GetNumberOfOddColumns() == parity->GetNumberOfOddColumns(),
      "open cup: the unbalanced columns are parity's odd ones");
  }
}

// The regions of vtkPolyDataConnectivityFilter after merging coincident points.
vtkIdType ConnectedRegions(vtkPolyData* mesh)
{
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(mesh);
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  vtkNew<vtkPolyDataConnectivityFilter> connectivity;
  connectivity->SetInputConnection(clean->GetOutputPort());
  connectivity->SetExtractionModeToAllRegions();
  connectivity->Update();
  return connectivity->GetNumberOfExtractedRegions();
}
}

int TestSlicemapExactNonZero(int argc, char* argv[])
{
  using SlicemapTest::MakeSphere;
  CheckClean("bunny00", SlicemapTest::ReadCGALMesh(argc, argv, "bunny00"));
  CheckClean("armadillo", SlicemapTest::ReadCGALMesh(argc, argv, "armadillo"));
  CheckClean("torus", SlicemapTest::RandomlyPlaced(SlicemapTest::MakeTorus(1.0, 0.4, 24), 11));
  const auto sphere = MakeSphere(1.0, 12);
  CheckClean("two disjoint", Append({ sphere, Moved(sphere, 2.5, 0.3, 0.1) }));

  // The lens: two spheres one radius apart; parity leaves it empty.
  const auto lens = Append({ sphere, Moved(sphere, 1.0, 0.0, 0.0) });
  const vtkIdType nonzero = CheckOverlap("two spheres", lens, lens);
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  Configure(exact, lens, 2, vtkSlicemapExactVoxelizer::PARITY);
  const vtkIdType parity = Run(exact);
  std::printf("two spheres: parity %lld, nonzero %lld voxels (the lens: %lld)\n",
    static_cast<long long>(parity), static_cast<long long>(nonzero),
    static_cast<long long>(nonzero - parity));
  Expect(nonzero > parity, "the lens fills under nonzero only");

  // Nested shells: an inward cavity in a ball, an island in the cavity, a ball
  // through the outer shell; a flipped ball in the cavity (in no other part:
  // reversed; its winding -1 is solid without the reversal too).
  const auto nested = Append({ sphere, Flipped(MakeSphere(0.6, 12)), MakeSphere(0.25, 8),
    Moved(MakeSphere(0.35, 8), 0.95, 0.2, 0.0),
    Moved(Flipped(MakeSphere(0.1, 6)), 0.0, 0.0, 0.4) });
  CheckOverlap("nested shells", nested, nested);
  Configure(exact, nested, 2, vtkSlicemapExactVoxelizer::NONZERO);
  Run(exact);
  Expect(exact->GetNumberOfInwardComponents() == 2 && exact->GetNumberOfReversedComponents() == 1,
    "nested: 2 inward components, the cavity's shell kept, the ball in it reversed");

  // Overlapping boxes (unwelded faces), two tori through them and each other
  // (winding up to 4).
  const auto box = SlicemapTest::MakeBox(1.6, 1.0, 0.7);
  const auto torus = SlicemapTest::MakeTorus(0.6, 0.25, 16);
  const auto parts = Append({ box, Moved(box, 0.4, 0.3, 0.2, 35.0), Moved(torus, 0.8, 0.0, 0.0),
    Moved(torus, 0.8, 0.0, 0.0, 70.0) });
  CheckOverlap("boxes, tori", parts, parts);

  // Flipped closed components in no other, or partly overlapping an outward
  // one: reversed, so they fill.
  const auto small = MakeSphere(0.5, 8);
  const auto flipped =
    Append({ Flipped(sphere), Moved(torus, 2.2, 0.0, 0.0), Moved(Flipped(small), 2.2, 0.9, 0.0) });
  const auto fixed = Append({ sphere, Moved(torus, 2.2, 0.0, 0.0), Moved(small, 2.2, 0.9, 0.0) });
  CheckOverlap("flipped ball", flipped, fixed);
  Configure(exact, flipped, 2, vtkSlicemapExactVoxelizer::NONZERO);
  Run(exact);
  Expect(exact->GetNumberOfComponents() == 3 && exact->GetNumberOfInwardComponents() == 2 &&
      exact->GetNumberOfReversedComponents() == 2 &&
      exact->GetNumberOfInconsistentComponents() == 0,
    "flipped: 2 of 3 components inward and reversed");

  CheckLongColumns(Stack(), CutAbove(MakeSphere(1.0, 12), 0.6));

  // Components are triangles sharing points, welded, as VTK's connectivity
  // filter finds them after merging coincident points; parts that touch at a
  // single vertex (a box and its corner's flipped copy) are one component.
  const auto corner = Append({ box, Flipped(Moved(box, 1.6, 1.0, 0.7)) });
  for (const auto& scene : { nested, parts, flipped, corner })
  {
    Configure(exact, scene, 2, vtkSlicemapExactVoxelizer::NONZERO);
    Run(exact);
    Expect(exact->GetNumberOfComponents() == ConnectedRegions(scene),
      "components: as many as vtkPolyDataConnectivityFilter's regions");
  }
  return SlicemapTest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
