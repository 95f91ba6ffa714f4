// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapExactBackend.h"

#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapExactSupport.h"
#include "vtkSlicemapGrid.h"
#include "vtkTimerLog.h"

// CGAL's AABB tree, Surface_mesh and Side_of_triangle_mesh: the module's
// costliest headers, in this translation unit alone (see CMakeLists.txt).
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <vector>

using vtkSlicemapExactSupport::ChunkedFor;

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point3>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Traits = CGAL::AABB_traits<Kernel, Primitive>;
using Tree = CGAL::AABB_tree<Traits>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, Kernel, CGAL::Default, Tree>;

/**
 * The points and the non-degenerate triangles as a polygon soup (degenerate
 * triangles bound no volume; they would only confuse the soup repair). False
 * when a point id is out of range.
 */
bool TriangleSoup(vtkPoints* points, const std::vector<vtkIdType>& triangles,
  std::vector<Point3>& soupPoints, std::vector<std::array<std::size_t, 3>>& soup)
{
  const vtkIdType npts = points->GetNumberOfPoints();
  soupPoints.resize(npts);
  vtkSMPTools::For(0, npts,
    [&](vtkIdType b, vtkIdType e)
    {
      double x[3];
      for (vtkIdType i = b; i < e; ++i)
      {
        points->GetPoint(i, x);
        soupPoints[i] = Point3(x[0], x[1], x[2]);
      }
    });
  soup.reserve(triangles.size() / 3);
  for (size_t t = 0; t + 2 < triangles.size(); t += 3)
  {
    const vtkIdType i0 = triangles[t], i1 = triangles[t + 1], i2 = triangles[t + 2];
    if (i0 < 0 || i1 < 0 || i2 < 0 || i0 >= npts || i1 >= npts || i2 >= npts)
    {
      return false;
    }
    if (i0 == i1 || i1 == i2 || i2 == i0 ||
      CGAL::collinear(soupPoints[i0], soupPoints[i1], soupPoints[i2]))
    {
      continue;
    }
    soup.push_back({ { static_cast<std::size_t>(i0), static_cast<std::size_t>(i1),
      static_cast<std::size_t>(i2) } });
  }
  return true;
}

// Set the voxels of block `extent` of `grid` whose centers `side` puts
// inside or on the mesh, rows [vb, ve) of the block (planes: its whole columns).
void MarkInsideCenters(const Side& side, const vtkSlicemapGrid& grid, const int extent[6],
  vtkIdType vb, vtkIdType ve, uint32_t* planes)
{
  const int au = grid.AxisU(), av = grid.AxisV(), aa = grid.Axis;
  const int u0 = extent[2 * au], v0 = extent[2 * av];
  const int nu = extent[2 * au + 1] - u0 + 1, nv = extent[2 * av + 1] - v0 + 1;
  std::vector<double> cu(nu), cs(grid.NS());
  for (int u = 0; u < nu; ++u)
  {
    cu[u] = grid.Center(au, u0 + u);
  }
  for (int k = extent[2 * aa]; k <= extent[2 * aa + 1]; ++k)
  {
    cs[k] = grid.Center(aa, k);
  }
  vtkSMPTools::For(vb, ve, 1,
    [&](vtkIdType rowBegin, vtkIdType rowEnd)
    {
      double x[3];
      for (vtkIdType v = rowBegin; v < rowEnd; ++v)
      {
        x[av] = grid.Center(av, v0 + v);
        for (int u = 0; u < nu; ++u)
        {
          x[au] = cu[u];
          for (int k = extent[2 * aa]; k <= extent[2 * aa + 1]; ++k)
          {
            x[aa] = cs[k];
            if (side(Point3(x[0], x[1], x[2])) != CGAL::ON_UNBOUNDED_SIDE)
            {
              planes[(static_cast<vtkIdType>(k >> 5) * nv + v) * nu + u] |= 1u << (k & 31);
            }
          }
        }
      }
    });
}
} // namespace

//------------------------------------------------------------------------------
bool vtkSlicemapExactBackend::ComputeBySideOfTriangleMesh(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  uint32_t* planes)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  double t0 = vtkTimerLog::GetUniversalTime();
  std::vector<Point3> soupPoints;
  std::vector<std::array<std::size_t, 3>> soup;
  if (!TriangleSoup(points, triangles, soupPoints, soup))
  {
    vtkErrorWithObjectMacro(this->GetMessenger(),
      "Triangle point ids out of range (" << points->GetNumberOfPoints() << " points).");
    return false;
  }
  if (soup.empty())
  {
    this->AddStage("build", vtkTimerLog::GetUniversalTime() - t0);
    this->AddStage("query", 0.0);
    return true;
  }
  // Duplicates points where the soup is not manifold, so it becomes a mesh.
  PMP::orient_polygon_soup(soupPoints, soup);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soupPoints, soup, mesh);
  if (!CGAL::is_closed(mesh))
  {
    vtkWarningWithObjectMacro(this->GetMessenger(),
      "Input mesh is not closed: Side_of_triangle_mesh (and solid mode) "
      "are undefined for open meshes.");
  }
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.build();
  const Side side(tree);
  double t1 = vtkTimerLog::GetUniversalTime();
  this->AddStage("build", t1 - t0);
  const int av = grid.AxisV();
  const bool done = ChunkedFor(
    extent[2 * av + 1] - extent[2 * av] + 1, [this](double f) { return this->BandProgress(f); },
    [&](vtkIdType b, vtkIdType e) { MarkInsideCenters(side, grid, extent, b, e, planes); });
  this->AddStage("query", vtkTimerLog::GetUniversalTime() - t1);
  return done;
}
