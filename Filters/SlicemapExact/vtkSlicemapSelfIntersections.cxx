// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapSelfIntersections.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

// CGAL stays in this translation unit and vtkSlicemapExactVoxelizer.cxx.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <iterator>
#include <vector>

vtkStandardNewMacro(vtkSlicemapSelfIntersections);

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point3>;
using Face = boost::graph_traits<Mesh>::face_descriptor;

// An output iterator that only counts what is written to it.
struct Counter
{
  using iterator_category = std::output_iterator_tag;
  using value_type = void;
  using difference_type = std::ptrdiff_t;
  using pointer = void;
  using reference = void;
  vtkIdType* Count;
  Counter& operator*() { return *this; }
  Counter& operator++() { return *this; }
  Counter operator++(int) { return *this; }
  Counter& operator=(const std::pair<Face, Face>&)
  {
    ++*this->Count;
    return *this;
  }
};

// The triangles of `mesh` as a polygon soup; false when an id is out of range.
// A mesh of triangles only is read as it is (the command line passes what its
// reader gave the voxelizer: triangulated once there); other polygons and
// strips go through vtkTriangleFilter.
bool Soup(vtkPolyData* mesh, std::vector<Point3>& points,
  std::vector<std::array<std::size_t, 3>>& triangles)
{
  vtkSmartPointer<vtkPolyData> surface = mesh;
  if (mesh->GetNumberOfStrips() > 0 || !mesh->GetPolys() || mesh->GetPolys()->IsHomogeneous() != 3)
  {
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(mesh);
    triangulate->PassLinesOff();
    triangulate->PassVertsOff();
    triangulate->Update();
    surface = triangulate->GetOutput();
  }
  const vtkIdType npts = surface->GetNumberOfPoints();
  points.resize(npts);
  for (vtkIdType i = 0; i < npts; ++i)
  {
    double x[3];
    surface->GetPoint(i, x);
    points[i] = Point3(x[0], x[1], x[2]);
  }
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* polys = surface->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    if (n != 3)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (ids[k] < 0 || ids[k] >= npts)
      {
        return false;
      }
    }
    triangles.push_back({ { static_cast<std::size_t>(ids[0]), static_cast<std::size_t>(ids[1]),
      static_cast<std::size_t>(ids[2]) } });
  }
  return true;
}
}

vtkIdType vtkSlicemapSelfIntersections::CountPairs(vtkPolyData* mesh)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (!mesh)
  {
    return -1;
  }
  std::vector<Point3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  if (!Soup(mesh, points, triangles))
  {
    return -1;
  }
  PMP::repair_polygon_soup(points, triangles);
  if (triangles.empty())
  {
    return 0;
  }
  // Duplicates points where the soup is not manifold, so it becomes a mesh.
  PMP::orient_polygon_soup(points, triangles);
  Mesh surface;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, surface);
  vtkIdType count = 0;
  PMP::self_intersections(surface, Counter{ &count });
  return count;
}

void vtkSlicemapSelfIntersections::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
