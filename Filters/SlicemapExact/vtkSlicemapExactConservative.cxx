// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapExactConservative.h"

#include "vtkSMPTools.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapTriangleBoxFilter.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <optional>

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Box = Kernel::Iso_cuboid_3;

// Triangles ahead whose points are fetched into the cache.
constexpr vtkIdType PrefetchDistance = 16;

// Columns of more voxels than this have the plane's voxels found by walking.
constexpr int WalkedColumn = 12;

// The voxel of a uniform axis (`voxels` per unit) nearest to holding x,
// clamped to [0, n - 1]; a guess that Range corrects by exact comparisons.
int Guess(const std::vector<double>& faces, double voxels, double x)
{
  const int n = static_cast<int>(faces.size()) - 1;
  const double k = (x - faces[0]) * voxels;
  return k > 0 ? (k < n - 1 ? static_cast<int>(k) : n - 1) : 0; // NaN: 0
}

// Voxels k of one axis whose closed [faces[k], faces[k + 1]] meets [lo, hi]:
// first = the least k with faces[k + 1] >= lo, last = the largest with faces[k] <= hi.
void Range(
  const std::vector<double>& faces, double voxels, double lo, double hi, int& first, int& last)
{
  const int n = static_cast<int>(faces.size()) - 1;
  first = Guess(faces, voxels, lo);
  while (first > 0 && faces[first] >= lo)
  {
    --first;
  }
  while (first < n && !(faces[first + 1] >= lo))
  {
    ++first;
  }
  last = Guess(faces, voxels, hi);
  while (last < n - 1 && faces[last + 1] <= hi)
  {
    ++last;
  }
  while (last >= 0 && !(faces[last] <= hi))
  {
    --last;
  }
}

// A triangle, or the segment or point it degenerates to, against boxes.
struct Shape
{
  explicit Shape(const std::array<Point3, 3>& p)
    : Degenerate(CGAL::collinear(p[0], p[1], p[2]))
    , Triangle(p[0], p[1], p[2])
    , PMin(*std::min_element(p.begin(), p.end()))
    , PMax(*std::max_element(p.begin(), p.end()))
  {
  }

  bool Touches(const Box& box) const
  {
    if (!this->Degenerate)
    {
      return CGAL::do_intersect(this->Triangle, box);
    }
    if (this->PMin == this->PMax)
    {
      return CGAL::do_intersect(this->PMin, box);
    }
    return CGAL::do_intersect(Kernel::Segment_3(this->PMin, this->PMax), box);
  }

  bool Degenerate;
  Kernel::Triangle_3 Triangle;
  Point3 PMin, PMax;
};

using Filter = vtkSlicemapTriangleBoxFilter;

// The grid's voxel faces and word planes, and the marking of one triangle.
struct ConservativeMarker
{
  ConservativeMarker(const vtkSlicemapGrid& grid, const int extent[6], uint32_t* planes)
    : AU(grid.AxisU())
    , AV(grid.AxisV())
    , AA(grid.Axis)
    , NU(extent[2 * grid.AxisU() + 1] - extent[2 * grid.AxisU()] + 1)
    , NV(extent[2 * grid.AxisV() + 1] - extent[2 * grid.AxisV()] + 1)
    , Planes(planes)
  {
    std::copy(extent, extent + 6, this->Extent);
    for (int a = 0; a < 3; ++a)
    {
      this->Faces[a].resize(grid.Dims[a] + 1);
      const double s = grid.Spacing(a);
      for (int k = 0; k <= grid.Dims[a]; ++k)
      {
        this->Faces[a][k] = grid.Bounds[2 * a] + k * s;
      }
      this->VoxelsPerUnit[a] = 1.0 / s;
    }
  }

  // The closed box from the faces i to the faces j.
  Box VoxelBox(const int i[3], const int j[3]) const
  {
    return Box(Point3(this->Faces[0][i[0]], this->Faces[1][i[1]], this->Faces[2][i[2]]),
      Point3(this->Faces[0][j[0]], this->Faces[1][j[1]], this->Faces[2][j[2]]));
  }

  // OR the voxels that triangle `p` (bounding box lo, hi) touches: through `filter`
  // when given (no test for a triangle inside one or two voxels, 2-D tests for one
  // inside a slab of voxels, degenerate or not, 3-D tests for one it proves not
  // degenerate), else by exact predicates alone.
  void Mark(
    const std::array<Point3, 3>& p, const double lo[3], const double hi[3], Filter* filter) const
  {
    int first[3], last[3];
    bool inGrid = true;
    int boxes = 1;
    int thin = -1; // an axis along which the triangle lies inside one slab of voxels
    for (int a = 0; a < 3; ++a)
    {
      Range(this->Faces[a], this->VoxelsPerUnit[a], lo[a], hi[a], first[a], last[a]);
      const bool inside = this->Faces[a][first[a]] <= lo[a] && hi[a] <= this->Faces[a][last[a] + 1];
      inGrid = inGrid && inside;
      thin = inside && first[a] == last[a] ? a : thin;
      boxes *= last[a] - first[a] + 1;
      first[a] = std::max(first[a], this->Extent[2 * a]); // the block's voxels only
      last[a] = std::min(last[a], this->Extent[2 * a + 1]);
      if (first[a] > last[a])
      {
        return;
      }
    }
    if (filter && inGrid && boxes <= 2)
    {
      // Each voxel of the bounding box holds a vertex (of two, one holds the
      // vertex that is lowest along their axis, the other the highest), so
      // the triangle touches both: 60% of a fine mesh's triangles, no test.
      for (int s = first[this->AA]; s <= last[this->AA]; ++s)
      {
        for (int v = first[this->AV]; v <= last[this->AV]; ++v)
        {
          for (int u = first[this->AU]; u <= last[this->AU]; ++u)
          {
            this->Set(u, v, s);
          }
        }
      }
      return;
    }
    if (filter)
    {
      const double v[3][3] = { { p[0].x(), p[0].y(), p[0].z() }, { p[1].x(), p[1].y(), p[1].z() },
        { p[2].x(), p[2].y(), p[2].z() } };
      if (thin >= 0 && filter->SetEdgeAxes(thin, v))
      {
        this->MarkProjected(p, *filter, thin, first, last);
        return;
      }
      if (filter->SetTriangle(v))
      {
        this->MarkFiltered(p, *filter, first, last);
        return;
      }
    }
    const Shape shape(p);
    for (int u = first[this->AU]; u <= last[this->AU]; ++u)
    {
      for (int v = first[this->AV]; v <= last[this->AV]; ++v)
      {
        this->MarkColumn(shape, u, v, first[this->AA], last[this->AA]);
      }
    }
  }

  // The voxels [first, last] by the floating-point filter, exact predicates only
  // where it is uncertain; in columns along the normal's largest axis c, which
  // meet the plane in few voxels (found by walking when the columns are long).
  // A row of columns, and a column of voxels, meets the triangle in one interval:
  // each loop ends at the first certain miss after a voxel set.
  void MarkFiltered(const std::array<Point3, 3>& p, const Filter& filter, const int first[3],
    const int last[3]) const
  {
    const int dominant = filter.DominantAxis();
    const bool walk = last[dominant] - first[dominant] >= WalkedColumn;
    const int c = walk ? dominant : this->AA, a = (c + 1) % 3, b = (c + 2) % 3;
    std::optional<Shape> shape;
    int i[3];
    double lo[3], hi[3];
    for (int j = first[a]; j <= last[a]; ++j)
    {
      this->SetVoxel(a, j, i, lo, hi);
      bool rowHit = false;
      for (int k = first[b]; k <= last[b]; ++k)
      {
        this->SetVoxel(b, k, i, lo, hi);
        const Filter::Result column = filter.TestAlong(c, lo, hi);
        if (column == Filter::Disjoint)
        {
          if (rowHit)
          {
            break;
          }
          continue;
        }
        int from = first[c], to = last[c];
        if (!walk || this->PlaneInterval(filter, c, first[c], last[c], i, lo, hi, from, to))
        {
          rowHit |= this->MarkAlong(p, filter, shape, column, c, from, to, i, lo, hi);
        }
      }
    }
  }

  // Voxels [from, to] along c of a column (its other axes set in i, lo, hi)
  // that column's TestAlong(c) did not reject; whether one was set.
  bool MarkAlong(const std::array<Point3, 3>& p, const Filter& filter, std::optional<Shape>& shape,
    Filter::Result column, int c, int from, int to, int i[3], double lo[3], double hi[3]) const
  {
    bool hit = false;
    for (int s = from; s <= to; ++s)
    {
      this->SetVoxel(c, s, i, lo, hi);
      if (this->Certain(Filter::Both(column, filter.TestAcross(c, lo, hi)), p, shape, i, lo, hi) ==
        Filter::Overlap)
      {
        hit = true;
        this->Set(i[this->AU], i[this->AV], i[this->AA]);
      }
      else if (hit)
      {
        break;
      }
    }
    return hit;
  }

  // The voxels [from, to] of a column along c within [first, last] (its other
  // axes set in i, lo, hi) that the plane test does not reject; false if none.
  // Walks from the voxel where the plane crosses the column's centre towards the
  // plane, then to both ends of the interval: the voxels skipped are those the
  // test rejects (its projections are monotone along the column).
  bool PlaneInterval(const Filter& filter, int c, int first, int last, int i[3], double lo[3],
    double hi[3], int& from, int& to) const
  {
    auto side = [&](int t)
    {
      this->SetVoxel(c, t, i, lo, hi);
      return filter.PlaneSide(lo, hi);
    };
    const double x = filter.PlaneCrossing(c, lo, hi);
    int s = std::min(std::max(Guess(this->Faces[c], this->VoxelsPerUnit[c], x), first), last);
    // a voxel beyond the plane moves towards it by -1 if the normal grows along c
    const int back = filter.PlaneNormal()[c] > 0 ? -1 : 1;
    for (int at = side(s); at != 0;)
    {
      s += at > 0 ? back : -back;
      const int next = s < first || s > last ? -at : side(s);
      if (next == -at)
      {
        return false; // the plane meets the column outside [first, last]
      }
      at = next;
    }
    for (from = s; from > first && side(from - 1) == 0;)
    {
      --from;
    }
    for (to = s; to < last && side(to + 1) == 0;)
    {
      ++to;
    }
    return true;
  }

  // The voxels [first, last] of a triangle inside one slab along c (filter set by
  // SetEdgeAxes(c)): the 2-D tests of its projection across c, exact predicates
  // only where they are uncertain.
  void MarkProjected(const std::array<Point3, 3>& p, const Filter& filter, int c,
    const int first[3], const int last[3]) const
  {
    const int a = (c + 1) % 3, b = (c + 2) % 3;
    std::optional<Shape> shape;
    int i[3];
    double lo[3], hi[3];
    this->SetVoxel(c, first[c], i, lo, hi);
    for (int k = first[b]; k <= last[b]; ++k)
    {
      this->SetVoxel(b, k, i, lo, hi);
      bool inside = false; // a convex set meets a row of voxels in one interval
      for (int j = first[a]; j <= last[a]; ++j)
      {
        this->SetVoxel(a, j, i, lo, hi);
        if (this->Certain(filter.TestAlong(c, lo, hi), p, shape, i, lo, hi) == Filter::Overlap)
        {
          inside = true;
          this->Set(i[this->AU], i[this->AV], i[this->AA]);
        }
        else if (inside)
        {
          break;
        }
      }
    }
  }

  // Voxel k on axis a: its index in i, its faces in lo and hi.
  void SetVoxel(int a, int k, int i[3], double lo[3], double hi[3]) const
  {
    i[a] = k;
    lo[a] = this->Faces[a][k];
    hi[a] = this->Faces[a][k + 1];
  }

  // The filter's result for voxel i ([lo, hi]), made certain where it is not: a
  // voxel holding a vertex overlaps (ties of vertices on faces are common), the
  // others by exact predicates (the shape made once a triangle, when first needed).
  Filter::Result Certain(Filter::Result result, const std::array<Point3, 3>& p,
    std::optional<Shape>& shape, const int i[3], const double lo[3], const double hi[3]) const
  {
    if (result != Filter::Uncertain)
    {
      return result;
    }
    if (HoldsVertex(p, lo, hi))
    {
      return Filter::Overlap;
    }
    if (!shape)
    {
      shape.emplace(p);
    }
    const int j[3] = { i[0] + 1, i[1] + 1, i[2] + 1 };
    return shape->Touches(this->VoxelBox(i, j)) ? Filter::Overlap : Filter::Disjoint;
  }

  // Whether the closed box [lo, hi] holds a vertex of p (exact comparisons).
  static bool HoldsVertex(const std::array<Point3, 3>& p, const double lo[3], const double hi[3])
  {
    for (const Point3& x : p)
    {
      if (lo[0] <= x.x() && x.x() <= hi[0] && lo[1] <= x.y() && x.y() <= hi[1] && lo[2] <= x.z() &&
        x.z() <= hi[2])
      {
        return true;
      }
    }
    return false;
  }

  void Set(int u, int v, int s) const
  {
    const vtkIdType column = static_cast<vtkIdType>(v - this->Extent[2 * this->AV]) * this->NU +
      (u - this->Extent[2 * this->AU]);
    uint32_t* word = this->Planes + (s >> 5) * this->NU * this->NV + column;
    const uint32_t bit = 1u << (s & 31);
    // bits are only ever set: a bit seen set needs no locked write (most
    // voxels of a fine mesh are marked by several triangles)
    if (!(__atomic_load_n(word, __ATOMIC_RELAXED) & bit))
    {
      __atomic_fetch_or(word, bit, __ATOMIC_RELAXED);
    }
  }

  // Column (u, v), slices [first, last] of the triangle's bounding box.
  void MarkColumn(const Shape& shape, int u, int v, int first, int last) const
  {
    int i0[3], i1[3];
    i0[this->AU] = u, i1[this->AU] = u + 1;
    i0[this->AV] = v, i1[this->AV] = v + 1;
    i0[this->AA] = first, i1[this->AA] = last + 1;
    if (!shape.Touches(this->VoxelBox(i0, i1)))
    {
      return; // the column's prism is missed
    }
    // a convex set meets a column in one interval of slices
    bool inside = false;
    for (int s = first; s <= last; ++s)
    {
      i0[this->AA] = s, i1[this->AA] = s + 1;
      if (shape.Touches(this->VoxelBox(i0, i1)))
      {
        inside = true;
        this->Set(u, v, s);
      }
      else if (inside)
      {
        break;
      }
    }
  }

  // The largest absolute face coordinate of each axis, for the filter's bounds.
  void MaxFaces(double maxFace[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      maxFace[a] = std::max(std::fabs(this->Faces[a].front()), std::fabs(this->Faces[a].back()));
    }
  }

  std::vector<double> Faces[3];
  double VoxelsPerUnit[3];
  int Extent[6];
  int AU, AV, AA;
  vtkIdType NU, NV;
  uint32_t* Planes;
};
}

bool vtkSlicemapExactConservative::Compute(const std::vector<double>& xyz,
  const std::vector<vtkIdType>& triangles, vtkIdType first, vtkIdType last,
  const vtkSlicemapGrid& grid, const int extent[6], uint32_t* planes, bool useFilter)
{
  const ConservativeMarker marker(grid, extent, planes);
  double maxFace[3];
  marker.MaxFaces(maxFace);
  const auto numberOfPoints = static_cast<std::uint64_t>(xyz.size() / 3);
  std::atomic<bool> idsInRange(true);
  vtkSMPTools::For(first, last, 256,
    [&](vtkIdType begin, vtkIdType end)
    {
      Filter filter(maxFace);
      for (vtkIdType t = begin; t < end; ++t)
      {
        if (t + PrefetchDistance < end)
        {
          // the points of a subdivided or merged mesh lie far apart in memory:
          // their loads, not the tests, dominated (a third of the time)
          for (int k = 0; k < 3; ++k)
          {
            __builtin_prefetch(xyz.data() + 3 * triangles[3 * (t + PrefetchDistance) + k]);
          }
        }
        const vtkIdType* ids = triangles.data() + 3 * t;
        if (static_cast<std::uint64_t>(ids[0]) >= numberOfPoints ||
          static_cast<std::uint64_t>(ids[1]) >= numberOfPoints ||
          static_cast<std::uint64_t>(ids[2]) >= numberOfPoints)
        {
          idsInRange = false;
          continue;
        }
        std::array<Point3, 3> p;
        double lo[3], hi[3];
        for (int k = 0; k < 3; ++k)
        {
          const double* x = xyz.data() + 3 * ids[k];
          p[k] = Point3(x[0], x[1], x[2]);
          for (int a = 0; a < 3; ++a)
          {
            lo[a] = k == 0 ? x[a] : std::min(lo[a], x[a]);
            hi[a] = k == 0 ? x[a] : std::max(hi[a], x[a]);
          }
        }
        marker.Mark(p, lo, hi, useFilter ? &filter : nullptr);
      }
    });
  return idsInRange;
}
