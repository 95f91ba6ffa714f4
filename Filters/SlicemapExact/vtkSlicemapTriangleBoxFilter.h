// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapTriangleBoxFilter
 * @brief   Triangle/box overlap in double with a proven error margin (private to
 *          FiltersSlicemapExact).
 *
 * The separating axis test of Akenine-Möller ("Fast 3D triangle-box overlap
 * testing", 2001) for one non-degenerate triangle against closed axis-aligned
 * boxes, evaluated in double. The box normals are left to the caller (an exact
 * bounding-box range); the triangle normal and the nine edge-by-box-edge axes
 * are tested here. Each comparison is a polynomial of degree <= 3 in the input
 * coordinates, decided only where its computed value is farther from zero than a
 * static bound on its rounding error (Shewchuk's style of bound, taken with a
 * factor of two or more to spare), so Test answers Overlap or Disjoint only when
 * that is the exact answer, and Uncertain otherwise: for ties (a vertex or edge
 * exactly on a face), near-ties and overflow, where the caller asks exact
 * predicates. The error terms assume box faces whose absolute coordinates are at
 * most MaxFace.
 *
 * @warning Degenerate (collinear) triangles are outside its contract: the SAT's
 * axes do not cover them. SetTriangle refuses them and near-degenerate ones;
 * the caller tests those exactly.
 */
#ifndef vtkSlicemapTriangleBoxFilter_h
#define vtkSlicemapTriangleBoxFilter_h

class vtkSlicemapTriangleBoxFilter
{
public:
  enum Result
  {
    Disjoint,
    Overlap,
    Uncertain
  };

  /// maxFace[a]: the largest absolute coordinate of any box face on axis a.
  explicit vtkSlicemapTriangleBoxFilter(const double maxFace[3]);

  /**
   * Precompute the axes and error bounds of triangle (v[0], v[1], v[2]).
   * Returns false, and the triangle must be tested exactly, unless its normal is
   * certainly not null (the triangle is not degenerate) and no bound overflowed.
   */
  bool SetTriangle(const double v[3][3]);

  /**
   * Precompute only the axes of TestAlong(b), for a triangle that lies in one
   * slab of the boxes along b: against such a box it is the 2-D test of its
   * projection across b (complete for any triangle, degenerate ones too).
   * Returns false, and the triangle must be tested exactly, if a bound overflowed.
   */
  bool SetEdgeAxes(int b, const double v[3][3]);

  ///@{
  /**
   * The closed box [lo, hi], known to meet the triangle's bounding box.
   * TestAlong(b, ...) tests only the axes edge x b, which do not depend on the
   * box's extent along b (once a column of boxes along b); TestAcross(b, ...)
   * all the others. The box overlaps iff both overlap; combine with Both.
   */
  Result TestAlong(int b, const double lo[3], const double hi[3]) const;
  Result TestAcross(int b, const double lo[3], const double hi[3]) const;
  static Result Both(Result a, Result b)
  {
    return (a == Disjoint || b == Disjoint) ? Disjoint : (a == Uncertain ? a : b);
  }
  ///@}

  ///@{
  /**
   * The plane test of TestAcross alone (after SetTriangle): PlaneSide is +1 when
   * it proves the box beyond the triangle's plane (along the normal
   * PlaneNormal), -1 when before it, 0 otherwise. Its computed projections are
   * monotone in each box coordinate, so along a column of boxes the ones it
   * does not reject form one interval. PlaneCrossing estimates (no bound) the
   * coordinate on axis b where the plane meets the line through the centre of
   * [lo, hi] along b; DominantAxis is the axis of the normal's largest component.
   */
  int PlaneSide(const double lo[3], const double hi[3]) const;
  double PlaneCrossing(int b, const double lo[3], const double hi[3]) const;
  const double* PlaneNormal() const { return this->Plane.A; }
  int DominantAxis() const;
  ///@}

private:
  // One axis a with the triangle's projection [TMin, TMax] on it and the bound
  // Margin on the error of every difference between a projection of the
  // triangle and one of a box.
  struct Axis
  {
    double A[3];
    double TMin, TMax, Margin;
  };

  void Scale(const double v[3][3], double scale[3]) const;
  double AddEdgeAxes(int b, const double v[3][3], const double scale[3]);
  static int Side(const Axis& axis, double boxMin, double boxMax);
  static Result Compare(const Axis& axis, double boxMin, double boxMax);
  static void BoxProjection(
    const double a[3], const double lo[3], const double hi[3], double& min, double& max);
  static void BoxProjection(int i, int j, const double a[3], const double lo[3], const double hi[3],
    double& min, double& max);

  double MaxFace[3];
  Axis Plane;              // the triangle normal, TMin = TMax = n . v0
  Axis Edges[3][3];        // [b][i]: edge x box axis b, the non-null ones first
  int NumberOfEdgeAxes[3]; // of each box axis b
};

// The tests run once a box: inline, where the boxes are visited.
//------------------------------------------------------------------------------
// min and max of a . q over the box [lo, hi]; the corners follow the signs of a.
inline void vtkSlicemapTriangleBoxFilter::BoxProjection(
  const double a[3], const double lo[3], const double hi[3], double& min, double& max)
{
  min = max = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    min += a[k] * (a[k] > 0 ? lo[k] : hi[k]);
    max += a[k] * (a[k] > 0 ? hi[k] : lo[k]);
  }
}

//------------------------------------------------------------------------------
// The same for an axis a whose components other than i < j are 0: the same sums
// (adding the zero term changes no rounding), a third fewer operations.
inline void vtkSlicemapTriangleBoxFilter::BoxProjection(
  int i, int j, const double a[3], const double lo[3], const double hi[3], double& min, double& max)
{
  min = a[i] * (a[i] > 0 ? lo[i] : hi[i]) + a[j] * (a[j] > 0 ? lo[j] : hi[j]);
  max = a[i] * (a[i] > 0 ? hi[i] : lo[i]) + a[j] * (a[j] > 0 ? hi[j] : lo[j]);
}

//------------------------------------------------------------------------------
// +1 when the box [boxMin, boxMax] on the axis certainly lies beyond the
// triangle's [TMin, TMax], -1 when before it, 0 otherwise (closed sets:
// touching overlaps).
inline int vtkSlicemapTriangleBoxFilter::Side(const Axis& axis, double boxMin, double boxMax)
{
  if (axis.TMax - boxMin < -axis.Margin)
  {
    return 1;
  }
  return axis.TMin - boxMax > axis.Margin ? -1 : 0;
}

//------------------------------------------------------------------------------
inline vtkSlicemapTriangleBoxFilter::Result vtkSlicemapTriangleBoxFilter::Compare(
  const Axis& axis, double boxMin, double boxMax)
{
  if (Side(axis, boxMin, boxMax) != 0)
  {
    return Disjoint;
  }
  if (axis.TMax - boxMin > axis.Margin && axis.TMin - boxMax < -axis.Margin)
  {
    return Overlap;
  }
  return Uncertain;
}

//------------------------------------------------------------------------------
inline int vtkSlicemapTriangleBoxFilter::PlaneSide(const double lo[3], const double hi[3]) const
{
  // the very decision of TestAcross's plane test: it rejects the box iff this is not 0
  double boxMin, boxMax;
  BoxProjection(this->Plane.A, lo, hi, boxMin, boxMax);
  return Side(this->Plane, boxMin, boxMax);
}

//------------------------------------------------------------------------------
inline double vtkSlicemapTriangleBoxFilter::PlaneCrossing(
  int b, const double lo[3], const double hi[3]) const
{
  double rest = this->Plane.TMin;
  for (int k = 0; k < 3; ++k)
  {
    rest -= k == b ? 0.0 : this->Plane.A[k] * 0.5 * (lo[k] + hi[k]);
  }
  return rest / this->Plane.A[b];
}

//------------------------------------------------------------------------------
inline vtkSlicemapTriangleBoxFilter::Result vtkSlicemapTriangleBoxFilter::TestAlong(
  int b, const double lo[3], const double hi[3]) const
{
  // the axes edge x b lie across b
  const int i = b == 0 ? 1 : 0, j = b == 2 ? 1 : 2;
  Result result = Overlap;
  for (int e = 0; e < this->NumberOfEdgeAxes[b]; ++e)
  {
    double boxMin, boxMax;
    BoxProjection(i, j, this->Edges[b][e].A, lo, hi, boxMin, boxMax);
    const Result edge = Compare(this->Edges[b][e], boxMin, boxMax);
    if (edge == Disjoint)
    {
      return Disjoint;
    }
    result = edge == Uncertain ? edge : result;
  }
  return result;
}

//------------------------------------------------------------------------------
inline vtkSlicemapTriangleBoxFilter::Result vtkSlicemapTriangleBoxFilter::TestAcross(
  int b, const double lo[3], const double hi[3]) const
{
  double boxMin, boxMax;
  BoxProjection(this->Plane.A, lo, hi, boxMin, boxMax);
  const Result plane = Compare(this->Plane, boxMin, boxMax);
  if (plane == Disjoint)
  {
    return Disjoint;
  }
  const Result first = this->TestAlong((b + 1) % 3, lo, hi);
  if (first == Disjoint)
  {
    return Disjoint;
  }
  return Both(Both(plane, first), this->TestAlong((b + 2) % 3, lo, hi));
}

#endif
// VTK-HeaderTest-Exclude: vtkSlicemapTriangleBoxFilter.h
