#include "vtkSlicemapExactConservative.h"

#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapGrid.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Box = Kernel::Iso_cuboid_3;

// Voxels k of one axis whose closed [faces[k], faces[k + 1]] meets [lo, hi].
void Range(const std::vector<double>& faces, double lo, double hi, int& first, int& last)
{
  const int n = static_cast<int>(faces.size()) - 1;
  first = static_cast<int>(std::lower_bound(faces.begin() + 1, faces.end(), lo) - faces.begin()) - 1;
  last = static_cast<int>(std::upper_bound(faces.begin(), faces.end(), hi) - faces.begin()) - 1;
  last = std::min(last, n - 1);
}
}

void vtkSlicemapExactConservative::Compute(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, uint32_t* planes)
{
  std::vector<double> faces[3];
  for (int a = 0; a < 3; ++a)
  {
    faces[a].resize(grid.Dims[a] + 1);
    const double s = grid.Spacing(a);
    for (int k = 0; k <= grid.Dims[a]; ++k)
    {
      faces[a][k] = grid.Bounds[2 * a] + k * s;
    }
  }
  const int au = grid.AxisU(), av = grid.AxisV(), aa = grid.Axis;
  const vtkIdType nu = grid.NU(), nv = grid.NV();
  const vtkIdType ntri = static_cast<vtkIdType>(triangles.size() / 3);

  vtkSMPTools::For(0, ntri, 256, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      std::array<Point3, 3> p;
      double lo[3], hi[3];
      for (int k = 0; k < 3; ++k)
      {
        double x[3];
        points->GetPoint(triangles[3 * t + k], x);
        p[k] = Point3(x[0], x[1], x[2]);
        for (int a = 0; a < 3; ++a)
        {
          lo[a] = k == 0 ? x[a] : std::min(lo[a], x[a]);
          hi[a] = k == 0 ? x[a] : std::max(hi[a], x[a]);
        }
      }
      int first[3], last[3];
      bool empty = false;
      for (int a = 0; a < 3; ++a)
      {
        Range(faces[a], lo[a], hi[a], first[a], last[a]);
        empty = empty || first[a] > last[a];
      }
      if (empty)
      {
        continue;
      }
      // The triangle, or the segment or point it degenerates to.
      const bool degenerate = CGAL::collinear(p[0], p[1], p[2]);
      const Kernel::Triangle_3 triangle(p[0], p[1], p[2]);
      const Point3 pmin = *std::min_element(p.begin(), p.end());
      const Point3 pmax = *std::max_element(p.begin(), p.end());
      auto touches = [&](const Box& box) {
        if (!degenerate)
        {
          return CGAL::do_intersect(triangle, box);
        }
        if (pmin == pmax)
        {
          return CGAL::do_intersect(pmin, box);
        }
        return CGAL::do_intersect(Kernel::Segment_3(pmin, pmax), box);
      };
      auto box = [&](const int i[3], const int j[3]) {
        return Box(Point3(faces[0][i[0]], faces[1][i[1]], faces[2][i[2]]),
          Point3(faces[0][j[0]], faces[1][j[1]], faces[2][j[2]]));
      };
      int i0[3], i1[3];
      for (int u = first[au]; u <= last[au]; ++u)
      {
        for (int v = first[av]; v <= last[av]; ++v)
        {
          i0[au] = u, i1[au] = u + 1;
          i0[av] = v, i1[av] = v + 1;
          i0[aa] = first[aa], i1[aa] = last[aa] + 1;
          if (!touches(box(i0, i1)))
          {
            continue; // the column's prism is missed
          }
          // a convex set meets a column in one interval of slices
          bool inside = false;
          for (int s = first[aa]; s <= last[aa]; ++s)
          {
            i0[aa] = s, i1[aa] = s + 1;
            if (touches(box(i0, i1)))
            {
              inside = true;
              uint32_t* word = planes + (static_cast<vtkIdType>(s >> 5) * nv + v) * nu + u;
              __atomic_fetch_or(word, 1u << (s & 31), __ATOMIC_RELAXED);
            }
            else if (inside)
            {
              break;
            }
          }
        }
      }
    }
  });
}
