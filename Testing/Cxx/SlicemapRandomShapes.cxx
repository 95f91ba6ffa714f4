#include "SlicemapRandomShapes.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCleanPolyData.h"
#include "vtkCubeSource.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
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

namespace SlicemapTest
{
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
  transform->Translate(random(-100, 100) * scale, random(-100, 100) * scale, random(-100, 100) * scale);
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
