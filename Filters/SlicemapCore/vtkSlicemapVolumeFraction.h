// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapVolumeFraction
 * @brief   Exact volume fractions of a closed triangle mesh's solid in the
 *          voxels of a grid, under a fill rule (private to FiltersSlicemapCore).
 *
 * The fraction of voxel (i, j, k) is the volume of its closed box inside the
 * solid over the box's volume, the solid being where f(w) = 1 for the
 * winding number w of the mesh (parity: w odd; nonzero: w != 0). It is
 * computed by a sweep along z that needs no voxelization: walking up a
 * column, w changes by s = -sign(n_z) through a triangle of normal n, so the
 * inside indicator changes by Delta = f(w_below + s) - f(w_below). Each
 * triangle is clipped to the prisms of the columns its projection meets (a
 * convex piece each); with F(t) = integral over the piece's projection of
 * max(0, t - z(x, y)) dA, the piece adds Delta (F(z_k+1) - F(z_k)) to voxel k
 * of its column, that is Delta times its projected area times the voxel's
 * height to every voxel wholly above it (a prefix sum along the column) and
 * the integral of the part of that slab above the piece to the voxels it
 * crosses (a clip at each z face it crosses; z is linear on a piece, so a fan
 * of its polygon integrates it exactly). The sum telescopes: ties (faces on
 * voxel faces, vertices on corners, pieces of zero area) need no rule.
 *
 * w_below, the winding number just below a triangle, is a ray count (signed
 * crossings of the downward vertical ray from the triangle's centroid, the
 * candidates from a 2-D bucket grid of the triangles' projections, edges
 * owned by a top-left rule so that a ray through an edge or a vertex counts
 * each crossing once). It is constant over a triangle that no other
 * triangle crosses. Under nonzero (orientations made consistent by the
 * voxelizer) one ray a connected component does: a closed component that no
 * triangle crosses lies where the other components' winding number is one
 * constant, and below each of its triangles w_below is that constant plus
 * its own 0 or +-1 (by the triangle's facing and the sign of the
 * component's volume). Parity, whose meshes may be oriented inconsistently,
 * casts a ray a triangle. Triangles that cross others (overlapping parts, a
 * self-intersecting mesh: a pair test between the triangles of each bucket,
 * pairs that share a point id excluded) have their pieces cut by the planes
 * of the triangles crossing them, and each cell takes its own w_below by a
 * ray count at its centroid. Coplanar overlapping triangles (duplicated
 * faces) are not split: they are the one case this does not define.
 *
 * Voxels that no piece of positive area meets are rounded to exactly 0 or 1
 * (their value is an integer up to rounding); every value is then clamped to
 * [0, 1], after checking that rounding (1e-6 of a voxel) is the only reason:
 * GetNumberOfOutOfRange() counts the voxels that were further off.
 *
 * Prepare() does the work shared by every slab (coordinates, the bucket
 * grid, each triangle's w_below, the crossing pairs); Compute() fills the
 * voxels of any sub-extent, a z-slab for instance, in parallel over its rows
 * of columns (vtkSMPTools), the result independent of the number of threads.
 * Coordinates are taken in voxel units of the grid (voxel (i, j, k) the box
 * [i, i + 1] x [j, j + 1] x [k, k + 1]), so that faces are integers.
 */
#ifndef vtkSlicemapVolumeFraction_h
#define vtkSlicemapVolumeFraction_h

#include "vtkPoints.h"       // for vtkSmartPointer<vtkPoints>
#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkType.h"         // for vtkIdType

#include <cstdint> // for int8_t
#include <utility> // for std::pair
#include <vector>  // for std::vector

class vtkSlicemapGrid;

/**
 * One label's part for label volume fractions (vtkSlicemapFractionRule.cxx):
 * its own points and triangles, oriented as its solid was voxelized, the
 * point ids welded by coordinates where it is closed only through them
 * (empty: closed by its ids), and its label id (0: no part, no triangles).
 */
struct vtkSlicemapFractionPart
{
  vtkIdType Label = 0;
  vtkSmartPointer<vtkPoints> Points;
  std::vector<vtkIdType> Triangles;
  std::vector<vtkIdType> Welded;
};

class vtkSlicemapVolumeFraction
{
public:
  /**
   * The mesh (`numberOfTriangles` triangles of 3 ids into `points`), the
   * grid and the fill rule (vtkSlicemapModes::PARITY or NONZERO; WINDING is
   * NONZERO on a closed mesh). `canonical`: the point ids welded by
   * coordinates (vtkSlicemapComponents::WeldedIds) when the mesh is closed
   * only through them (nullptr: closed by its ids). Builds what every
   * Compute() shares (the mesh is copied). `rayPerTriangle`: each triangle
   * casts its own ray under NonZero too (as under Parity), so that the
   * triangles need not form closed components: Compute() is then exact in
   * the columns where the triangles given include every triangle meeting
   * the bounds (x, y) of those that meet the columns (a part of a mesh).
   */
  void Prepare(vtkPoints* points, const vtkIdType* triangles, vtkIdType numberOfTriangles,
    const vtkSlicemapGrid& grid, int fillRule, const vtkIdType* canonical = nullptr,
    bool rayPerTriangle = false);

  /**
   * The fractions of the voxels of `extent` (inclusive voxel indices of the
   * grid, x fastest) into `fractions` (as many values); returns their sum in
   * double (the solid's volume in voxels of that extent).
   */
  double Compute(const int extent[6], float* fractions);
  double Compute(const int extent[6], double* fractions);

  /// Triangles found crossing others (Prepare).
  vtkIdType GetNumberOfCrossingTriangles() const { return this->NumberOfCrossing; }

  /// Voxels of the last Compute() that were off [0, 1] by more than rounding.
  vtkIdType GetNumberOfOutOfRange() const { return this->OutOfRange; }

  class Row;

private:
  template <class T>
  double ComputeInto(const int extent[6], T* fractions);
  void LayBuckets(const std::vector<double>& points);
  void Sort(const std::vector<double>& points, const vtkIdType* triangles);
  void BuildBuckets();
  void ComputeBelow();
  void FindComponents(const vtkIdType* canonical, vtkIdType numberOfPoints);
  double SignedVolume(vtkIdType t, const double* origin) const;
  int CentroidWinding(vtkIdType t) const;
  int OwnWinding(vtkIdType t) const;
  void FindCrossings();
  void FindCrossingsIn(vtkIdType cell, std::vector<vtkIdType>& order,
    std::vector<std::pair<vtkIdType, vtkIdType>>& found) const;
  int BucketOf(int axis, double x) const;
  bool SharePoint(vtkIdType a, vtkIdType b) const;
  int WindingBelow(const double p[3], vtkIdType self) const;
  int Fill(int w) const;

  // the triangles, sorted by the buckets of their centroids: corners in voxel
  // units (9 coordinates a triangle) and point ids
  std::vector<double> Corner;
  std::vector<vtkIdType> PointIds;
  vtkIdType NumberOfTriangles = 0;
  int FillRule = 1;
  bool RayPerTriangle = false;
  std::vector<int8_t> Sign;  // s of each triangle: -sign(n_z), 0 when vertical
  std::vector<int8_t> Delta; // f(w_below + s) - f(w_below), for triangles crossed by none
  // nonzero: each triangle's component; each component's first corner, the
  // sign of its volume and its seed triangle (-1: none, each casts its ray)
  std::vector<vtkIdType> Component;
  std::vector<double> Origins;
  std::vector<int> Orientation;
  std::vector<vtkIdType> Seeds;
  // the bucket grid over the triangles' projections
  double BucketOrigin[2] = { 0, 0 };
  double BucketSize[2] = { 1, 1 };
  int BucketDims[2] = { 1, 1 };
  std::vector<vtkIdType> BucketStarts, BucketTriangles;
  std::vector<int> BucketSpan; // each triangle's buckets: x0, x1, y0, y1
  std::vector<float> Box;      // each triangle's bounds, rounded outwards
  // the triangles crossing triangle t: CrossingTriangles[starts[t], starts[t + 1])
  std::vector<vtkIdType> CrossingStarts, CrossingTriangles;
  vtkIdType NumberOfCrossing = 0;
  vtkIdType OutOfRange = 0;
};

#endif
