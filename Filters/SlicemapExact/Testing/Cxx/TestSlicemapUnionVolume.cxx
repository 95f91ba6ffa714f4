// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The nonzero solid's volume of overlapping closed parts (appended, not
// booleaned) is the volume of their union: CGAL's
// Polygon_mesh_processing::corefine_and_compute_union, then vtkMassProperties,
// within the discretization bound (the voxels a triangle touches, conservative
// mode: every other voxel lies wholly inside or outside the union). Parity
// misses the overlaps; vtkMassProperties of the appended parts counts them
// twice. The nonzero solid's volume fractions (GenerateVolumeFraction: the
// parts' triangles crossing each other cut where they cross) sum to the
// union's volume to 1e-9, with no discretization bound.
#include "SlicemapTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

// CGAL's corefinement stays in this test's translation unit.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/polygon_mesh_to_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
using SlicemapTest::Expect;

// A closed polydata as a CGAL mesh (points with equal coordinates merged).
Mesh ToMesh(vtkPolyData* polys)
{
  std::vector<Kernel::Point_3> points;
  for (vtkIdType i = 0; i < polys->GetNumberOfPoints(); ++i)
  {
    double p[3];
    polys->GetPoint(i, p);
    points.emplace_back(p[0], p[1], p[2]);
  }
  std::vector<std::array<std::size_t, 3>> faces;
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* cells = polys->GetPolys();
  for (cells->InitTraversal(); cells->GetNextCell(n, ids);)
  {
    faces.push_back({ { static_cast<std::size_t>(ids[0]), static_cast<std::size_t>(ids[1]),
      static_cast<std::size_t>(ids[2]) } });
  }
  PMP::repair_polygon_soup(points, faces);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, faces, mesh);
  return mesh;
}

// A CGAL mesh of triangles as polydata, through its polygon soup.
vtkSmartPointer<vtkPolyData> ToPolyData(const Mesh& mesh)
{
  std::vector<Kernel::Point_3> soupPoints;
  std::vector<std::vector<std::size_t>> soup;
  PMP::polygon_mesh_to_polygon_soup(mesh, soupPoints, soup);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : soupPoints)
  {
    points->InsertNextPoint(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& polygon : soup)
  {
    cells->InsertNextCell(static_cast<vtkIdType>(polygon.size()));
    for (std::size_t id : polygon)
    {
      cells->InsertCellPoint(static_cast<vtkIdType>(id));
    }
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(points);
  result->SetPolys(cells);
  return result;
}

double MassVolume(vtkPolyData* mesh)
{
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(mesh);
  mass->Update();
  return mass->GetVolume();
}

vtkSmartPointer<vtkPolyData> Placed(vtkPolyData* mesh, double x, double y, double z, double angle)
{
  vtkNew<vtkTransform> transform;
  transform->Translate(x, y, z);
  transform->RotateWXYZ(angle, 0.3, 1.0, 0.5);
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetTransform(transform);
  move->SetInputData(mesh);
  move->Update();
  return move->GetOutput();
}

// Voxels of `mesh` on a 64^3 grid in `mode` and `fill`; the voxel volume.
vtkIdType Voxels(vtkPolyData* mesh, int mode, int fill, double& voxel, double& solidVolume)
{
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  exact->SetInputData(mesh);
  exact->SetDimensions(64, 60, 56);
  exact->SetMode(mode);
  exact->SetFillRule(fill);
  exact->Update();
  double b[6];
  exact->GetGridBounds(b);
  voxel = (b[1] - b[0]) / 64 * (b[3] - b[2]) / 60 * (b[5] - b[4]) / 56;
  solidVolume = exact->GetSolidVolume();
  return exact->GetNumberOfOccupiedVoxels();
}

// The nonzero solid's volume from its fractions, on the grid of Voxels().
double FractionVolume(vtkPolyData* mesh, vtkIdType& crossing)
{
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  exact->SetInputData(mesh);
  exact->SetDimensions(64, 60, 56);
  exact->SetModeToSolid();
  exact->SetFillRuleToNonZero();
  exact->GenerateVolumeFractionOn();
  exact->Update();
  crossing = exact->GetNumberOfCrossingTriangles();
  return exact->GetFractionVolume();
}

void CheckUnion(const std::string& name, vtkPolyData* a, vtkPolyData* b)
{
  Mesh ma = ToMesh(a), mb = ToMesh(b), merged;
  const bool ok = PMP::corefine_and_compute_union(ma, mb, merged) && CGAL::is_closed(merged);
  Expect(ok, name + ": CGAL corefinement union");
  if (!ok)
  {
    return;
  }
  const double unionVolume = MassVolume(ToPolyData(merged));
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(a);
  append->AddInputData(b);
  append->Update();
  vtkPolyData* parts = append->GetOutput();
  double voxel, nonzero, parity, unused;
  Voxels(
    parts, vtkSlicemapExactVoxelizer::SOLID, vtkSlicemapExactVoxelizer::NONZERO, voxel, nonzero);
  Voxels(parts, vtkSlicemapExactVoxelizer::SOLID, vtkSlicemapExactVoxelizer::PARITY, voxel, parity);
  const vtkIdType shell = Voxels(parts, vtkSlicemapExactVoxelizer::CONSERVATIVE,
    vtkSlicemapExactVoxelizer::NONZERO, voxel, unused);
  const double bound = shell * voxel;
  std::printf("%-16s union (corefinement) %.5f, nonzero %.5f (|diff| %.5f <= bound %.5f), "
              "parity %.5f, vtkMassProperties of the parts %.5f\n",
    name.c_str(), unionVolume, nonzero, std::abs(nonzero - unionVolume), bound, parity,
    MassVolume(parts));
  Expect(std::abs(nonzero - unionVolume) <= bound, name + ": nonzero volume = union volume");
  Expect(std::abs(nonzero - unionVolume) < 0.02 * unionVolume, name + ": within 2%");
  vtkIdType crossing = 0;
  const double fractions = FractionVolume(parts, crossing);
  std::printf("%-16s fractions %.12f, relative error %.2e, %lld triangles crossing others\n",
    name.c_str(), fractions, (fractions - unionVolume) / unionVolume,
    static_cast<long long>(crossing));
  Expect(std::abs(fractions - unionVolume) <= 1e-9 * unionVolume && crossing > 0,
    name + ": the fractions' volume = union volume to 1e-9");
  // parity: the union less the overlap, which vtkMassProperties counts twice
  const double overlap = MassVolume(parts) - unionVolume;
  Expect(std::abs(parity - (unionVolume - overlap)) <= bound && overlap > 0.05 * unionVolume,
    name + ": parity misses the overlap");
}
}

int TestSlicemapUnionVolume(int, char*[])
{
  const auto sphere = SlicemapTest::MakeSphere(1.0, 24);
  CheckUnion("two spheres", sphere, Placed(sphere, 1.0, 0.0, 0.0, 0.0));
  const auto box = SlicemapTest::MakeBox(1.5, 1.0, 0.8);
  CheckUnion("sphere and box", sphere, Placed(box, 0.9, 0.3, 0.1, 30.0));
  CheckUnion("two boxes", box, Placed(box, 0.5, 0.4, 0.2, 50.0));
  CheckUnion("torus and box", Placed(SlicemapTest::MakeTorus(1.0, 0.35, 24), 0, 0, 0, 20.0),
    Placed(box, 1.0, 0.0, 0.0, 10.0));
  return SlicemapTest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
