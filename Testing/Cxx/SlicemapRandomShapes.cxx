// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlicemapRandomShapes.h"
#include "SlicemapTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCleanPolyData.h"
#include "vtkCubeSource.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkReverseSense.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <utility>
#include <vector>

namespace
{
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

class Random
{
public:
  explicit Random(unsigned int seed) { this->Sequence->SetSeed(seed); }
  double operator()(double lo, double hi)
  {
    this->Sequence->Next();
    return this->Sequence->GetRangeValue(lo, hi);
  }
  int Integer(int lo, int hi) // [lo, hi]
  {
    return std::min(hi, static_cast<int>((*this)(lo, hi + 1)));
  }

private:
  vtkNew<vtkMinimalStandardRandomSequence> Sequence;
};

void RandomRotation(Random& random, vtkTransform* transform)
{
  transform->RotateWXYZ(random(0, 360), random(-1, 1), random(-1, 1), random(-1, 1) + 1e-3);
}

Mesh ToMesh(vtkPolyData* polys)
{
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertices;
  for (vtkIdType i = 0; i < polys->GetNumberOfPoints(); ++i)
  {
    double p[3];
    polys->GetPoint(i, p);
    vertices.push_back(mesh.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  }
  auto iter = vtk::TakeSmartPointer(polys->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    iter->GetCurrentCell(n, ids);
    std::vector<Mesh::Vertex_index> face;
    for (vtkIdType k = 0; k < n; ++k)
    {
      face.push_back(vertices[ids[k]]);
    }
    mesh.add_face(face);
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> ToPolyData(Mesh& mesh)
{
  PMP::triangulate_faces(mesh);
  auto result = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::map<Mesh::Vertex_index, vtkIdType> ids;
  for (auto v : mesh.vertices())
  {
    const auto& p = mesh.point(v);
    ids[v] = points->InsertNextPoint(
      CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  vtkNew<vtkCellArray> triangles;
  for (auto f : mesh.faces())
  {
    vtkIdType tri[3];
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      tri[k++] = ids[v];
    }
    triangles->InsertNextCell(3, tri);
  }
  result->SetPoints(points);
  result->SetPolys(triangles);
  return result;
}

// A sphere (made an ellipsoid by the transform) or a box, closed and welded.
vtkSmartPointer<vtkPolyData> RandomPrimitive(Random& random)
{
  vtkSmartPointer<vtkPolyData> shape;
  while (!shape || !SlicemapTest::IsWatertight(shape))
  {
    // vtkSphereSource leaves its seam open at some resolutions (39): draw again
    shape = nullptr;
    if (random(0, 1) < 0.5)
    {
      vtkNew<vtkSphereSource> sphere; // shares its poles and seam: closed as it is
      sphere->SetThetaResolution(random.Integer(8, 48));
      sphere->SetPhiResolution(random.Integer(6, 24));
      sphere->Update();
      shape = sphere->GetOutput();
    }
    else
    {
      vtkNew<vtkCubeSource> cube; // 24 points (per-face normals): weld them
      vtkNew<vtkTriangleFilter> triangles;
      triangles->SetInputConnection(cube->GetOutputPort());
      vtkNew<vtkCleanPolyData> weld;
      weld->SetInputConnection(triangles->GetOutputPort());
      weld->PointMergingOn();
      weld->Update();
      shape = weld->GetOutput();
    }
  }
  vtkNew<vtkTransform> transform;
  transform->PostMultiply();
  transform->Scale(random(0.4, 1.2), random(0.4, 1.2), random(0.4, 1.2));
  RandomRotation(random, transform);
  transform->Translate(random(-0.5, 0.5), random(-0.5, 0.5), random(-0.5, 0.5));
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(shape);
  move->SetTransform(transform);
  move->Update();
  return move->GetOutput();
}
}

namespace
{
// `mesh` moved by `transform`, facing inward when `flip`.
vtkSmartPointer<vtkPolyData> Placed(vtkPolyData* mesh, vtkTransform* transform, bool flip)
{
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(mesh);
  move->SetTransform(transform);
  move->Update();
  if (!flip)
  {
    return move->GetOutput();
  }
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputConnection(move->GetOutputPort());
  reverse->ReverseCellsOn();
  reverse->ReverseNormalsOff();
  reverse->Update();
  return reverse->GetOutput();
}

// A unit-sized closed part centred near the origin, star-shaped about it
// unless it is a torus: 0 sphere, 1 box, 2 torus, 3 convex hull.
vtkSmartPointer<vtkPolyData> ScenePart(Random& random, int kind)
{
  if (kind == 0)
  {
    return SlicemapTest::MakeSphere(0.5, random.Integer(8, 20));
  }
  if (kind == 1)
  {
    vtkNew<vtkCubeSource> cube;
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(cube->GetOutputPort());
    vtkNew<vtkCleanPolyData> weld;
    weld->SetInputConnection(triangles->GetOutputPort());
    weld->Update();
    return weld->GetOutput();
  }
  if (kind == 2)
  {
    return SlicemapTest::MakeTorus(0.4, random(0.08, 0.2), random.Integer(10, 20));
  }
  vtkSmartPointer<vtkPolyData> hull = SlicemapTest::RandomConvexHull(random.Integer(1, 1 << 20));
  double bounds[6], mean[3] = { 0, 0, 0 };
  hull->GetBounds(bounds);
  const vtkIdType n = hull->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double* p = hull->GetPoint(i);
    for (int c = 0; c < 3; ++c)
    {
      mean[c] += p[c] / n;
    }
  }
  // about unit size, about the vertices' mean (inside: a shrunk copy stays inside)
  vtkNew<vtkTransform> centre;
  const double size =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  centre->Scale(1.0 / size, 1.0 / size, 1.0 / size);
  centre->Translate(-mean[0], -mean[1], -mean[2]);
  return Placed(hull, centre, false);
}
}

namespace SlicemapTest
{
vtkSmartPointer<vtkPolyData> RandomOverlappingScene(unsigned int seed, SceneParts* parts)
{
  Random random(seed);
  SceneParts made;
  vtkNew<vtkAppendPolyData> append;
  const int count = random.Integer(2, 5);
  for (int i = 0; i < count; ++i)
  {
    const int kind = random.Integer(0, 3);
    vtkSmartPointer<vtkPolyData> part = ScenePart(random, kind);
    vtkNew<vtkTransform> transform;
    transform->PostMultiply();
    transform->Scale(random(0.5, 1.6), random(0.5, 1.6), random(0.5, 1.6));
    RandomRotation(random, transform);
    transform->Translate(random(-0.6, 0.6), random(-0.6, 0.6), random(-0.6, 0.6));
    const bool flip = random(0, 1) < 1.0 / 6.0;
    made.Flipped += flip;
    append->AddInputData(Placed(part, transform, flip));
    ++made.Parts;
    // a nested shell: the part shrunk about its centre (inside it: the hull
    // is convex and contains its centre, spheres and boxes are), inward or not
    if (kind != 2 && random(0, 1) < 0.3)
    {
      vtkNew<vtkTransform> inner;
      inner->PostMultiply();
      const double shrink = random(0.3, 0.7);
      inner->Scale(shrink, shrink, shrink);
      inner->Concatenate(transform);
      const bool cavity = random(0, 1) < 0.7;
      append->AddInputData(Placed(part, inner, cavity != flip));
      made.Cavities += cavity;
      made.Nested += !cavity;
      ++made.Parts;
    }
  }
  append->Update();
  if (parts)
  {
    *parts = made;
  }
  return append->GetOutput();
}

vtkSmartPointer<vtkPolyData> RandomUnion(unsigned int seed)
{
  Random random(seed);
  const int count = random.Integer(2, 4);
  Mesh result = ToMesh(RandomPrimitive(random));
  for (int i = 1, tries = 0; i < count; ++tries)
  {
    if (tries == 20)
    {
      std::cerr << "RandomUnion(" << seed << "): CGAL could not compute a union\n";
      return vtkSmartPointer<vtkPolyData>::New();
    }
    Mesh next = ToMesh(RandomPrimitive(random));
    Mesh merged;
    Mesh copy = result; // corefinement refines its inputs, also when it fails
    if (PMP::corefine_and_compute_union(copy, next, merged) && CGAL::is_closed(merged))
    {
      result = std::move(merged);
      ++i;
    }
  }
  vtkSmartPointer<vtkPolyData> mesh = ToPolyData(result);
  // a far-off placement: precision must not depend on where the mesh is
  vtkNew<vtkTransform> transform;
  const double scale = std::pow(10.0, random(-2, 2));
  transform->PostMultiply();
  transform->Scale(scale, scale, scale);
  transform->Translate(
    random(-100, 100) * scale, random(-100, 100) * scale, random(-100, 100) * scale);
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(mesh);
  move->SetTransform(transform);
  move->Update();
  return move->GetOutput();
}

vtkSmartPointer<vtkPolyData> RandomConvexHull(unsigned int seed)
{
  Random random(seed);
  const int count = random.Integer(8, 200);
  vtkNew<vtkTransform> transform;
  transform->PostMultiply();
  transform->Scale(random(0.2, 2), random(0.2, 2), random(0.2, 2));
  RandomRotation(random, transform);
  transform->Translate(random(-3, 3), random(-3, 3), random(-3, 3));
  std::vector<Kernel::Point_3> points;
  while (static_cast<int>(points.size()) < count)
  {
    double p[3] = { random(-1, 1), random(-1, 1), random(-1, 1) };
    if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] <= 1.0)
    {
      double q[3];
      transform->TransformPoint(p, q);
      points.emplace_back(q[0], q[1], q[2]);
    }
  }
  Mesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  return ToPolyData(hull);
}

bool IsWatertight(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges; // directed edge -> uses
  auto iter = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    iter->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      ++edges[{ ids[k], ids[(k + 1) % n] }];
    }
  }
  for (const auto& edge : edges)
  {
    auto opposite = edges.find({ edge.first.second, edge.first.first });
    if (edge.second != 1 || opposite == edges.end() || opposite->second != 1)
    {
      return false;
    }
  }
  return !edges.empty();
}
}
