// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @namespace vtkSlicemapTriangleGeometry
 * @brief     Small double-precision vector helpers and a point's closest
 *            point on a triangle, shared by the CPU passes over the surface
 *            (private to FiltersSlicemapCore: surface attributes, signed
 *            distance).
 *
 * Inline, on plain `double[3]`: they run in the inner loops of those passes;
 * CopyPoints gives both passes their points in double.
 */
#ifndef vtkSlicemapTriangleGeometry_h
#define vtkSlicemapTriangleGeometry_h

#include "vtkPoints.h"   // for vtkPoints
#include "vtkSMPTools.h" // for vtkSMPTools

#include <vector> // for std::vector

namespace vtkSlicemapTriangleGeometry
{
/// `points` (none: empty) as x, y, z a point in double, read in parallel.
inline void CopyPoints(vtkPoints* points, std::vector<double>& xyz)
{
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  xyz.resize(3 * static_cast<size_t>(n));
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        points->GetPoint(i, &xyz[3 * i]);
      }
    });
}

inline double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// (not std::copy: a call to memmove for so few)
inline void Copy(const double a[3], double b[3])
{
  b[0] = a[0];
  b[1] = a[1];
  b[2] = a[2];
}

inline void Subtract(const double a[3], const double b[3], double d[3])
{
  d[0] = a[0] - b[0];
  d[1] = a[1] - b[1];
  d[2] = a[2] - b[2];
}

inline void Cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

// a / b, or 0 where b is not positive (a degenerate edge or triangle).
inline double Ratio(double a, double b)
{
  return b > 0.0 ? a / b : 0.0;
}

/// Where on a triangle its closest point to p lies (ClosestBarycentric).
enum Region
{
  VERTEX_0,
  VERTEX_1,
  VERTEX_2,
  EDGE_01,
  EDGE_02,
  EDGE_12,
  FACE
};

/**
 * The barycentric coordinates w (of v[0], v[1], v[2]) of the point of
 * triangle v closest to p (Ericson, Real-Time Collision Detection, 5.1.5),
 * and the region of the triangle it lies in. Degenerate triangles (segments,
 * points) give a closest point of theirs.
 */
inline Region ClosestBarycentric(const double v[3][3], const double p[3], double w[3])
{
  double ab[3], ac[3], ap[3], bp[3], cp[3];
  Subtract(v[1], v[0], ab);
  Subtract(v[2], v[0], ac);
  Subtract(p, v[0], ap);
  Subtract(p, v[1], bp);
  Subtract(p, v[2], cp);
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap), d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  auto set = [w](double a, double b, double c, Region region)
  {
    w[0] = a;
    w[1] = b;
    w[2] = c;
    return region;
  };
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return set(1.0, 0.0, 0.0, VERTEX_0);
  }
  if (d3 >= 0.0 && d4 <= d3)
  {
    return set(0.0, 1.0, 0.0, VERTEX_1);
  }
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double t = Ratio(d1, d1 - d3);
    return set(1.0 - t, t, 0.0, EDGE_01);
  }
  if (d6 >= 0.0 && d5 <= d6)
  {
    return set(0.0, 0.0, 1.0, VERTEX_2);
  }
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double t = Ratio(d2, d2 - d6);
    return set(1.0 - t, 0.0, t, EDGE_02);
  }
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
  {
    const double t = Ratio(d4 - d3, (d4 - d3) + (d5 - d6));
    return set(0.0, 1.0 - t, t, EDGE_12);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0))
  {
    return set(1.0, 0.0, 0.0, VERTEX_0); // degenerate: no face region
  }
  const double b = vb / sum, c = vc / sum;
  return set(1.0 - b - c, b, c, FACE);
}

// The squared distance from p to the line through a along e (|e| > 0):
// |e x (p - a)|^2 / |e|^2, 0 exactly for a point on it.
inline double LineDistance2(const double a[3], const double e[3], const double p[3])
{
  double ap[3], c[3];
  Subtract(p, a, ap);
  Cross(e, ap, c);
  return Dot(c, c) / Dot(e, e);
}

/**
 * The squared distance from p to triangle v, in its closest point's region:
 * to a vertex, to an edge's line (through a cross product) or to the plane
 * (through the normal), not through the closest point rebuilt, so that a
 * point on the triangle gives 0 exactly and a near one keeps its digits.
 */
inline double SquaredDistance(const double v[3][3], const double p[3])
{
  double w[3], d[3], e[3];
  const Region region = ClosestBarycentric(v, p, w);
  const int edge[3][2] = { { 0, 1 }, { 0, 2 }, { 1, 2 } };
  switch (region)
  {
    case VERTEX_0:
    case VERTEX_1:
    case VERTEX_2:
      Subtract(p, v[region], d);
      return Dot(d, d);
    case EDGE_01:
    case EDGE_02:
    case EDGE_12:
    {
      const int* ends = edge[region - EDGE_01];
      Subtract(v[ends[1]], v[ends[0]], e);
      if (!(Dot(e, e) > 0.0))
      {
        Subtract(p, v[ends[0]], d);
        return Dot(d, d);
      }
      return LineDistance2(v[ends[0]], e, p);
    }
    default:
    {
      double ab[3], ac[3], n[3];
      Subtract(v[1], v[0], ab);
      Subtract(v[2], v[0], ac);
      Cross(ab, ac, n);
      Subtract(p, v[0], d);
      const double h = Dot(n, d), nn = Dot(n, n);
      return nn > 0.0 ? h * h / nn : Dot(d, d);
    }
  }
}
}

#endif
