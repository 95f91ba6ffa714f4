// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapExactBackend
 * @brief   The exact CPU slicemap (CGAL predicates) as a vtkSlicemapBackend.
 *
 * The reference backend of Slicemap, which vtkSlicemapExactVoxelizer runs:
 * the same grid and semantics as vtkSlicemapGPUBackend (see
 * vtkSlicemapVoxelizerBase and vtkSlicemapGrid), computed on the CPU with
 * CGAL's exact predicates. Its answer is exact for
 * the double values of the grid: column (u, v) is the line through
 * (grid.Center(U, u), grid.Center(V, v)) along the slicing axis a, slice k is
 * [f_k, f_k+1) with f_k = Bounds[2a] + k * Spacing(a), and the center of slice
 * k is grid.Center(a, k), each evaluated in double exactly so. No intersection
 * depth is ever rounded: which triangles a column pierces is decided by
 * orientation_2 on the projected triangle, and on which side of the crossing
 * a face or center lies by orientation_3 of the triangle against the point.
 *
 * - Surface: voxel (u, v, k) is set iff some triangle crosses column (u, v)
 *   at a depth d with f_k <= d < f_k+1.
 * - Solid: voxel (u, v, k) is set iff the number of crossings of column (u, v)
 *   strictly before the voxel's center (d < center, along increasing axis
 *   coordinate) is odd. Crossings before the grid count: they flip the whole
 *   column. For a closed mesh this is inside/outside of the center; a center
 *   exactly on the surface is inside where the column leaves the solid and
 *   outside where it enters (half-open (enter, leave]). For an open mesh it
 *   is undefined. That is FillRule Parity; with FillRule NonZero voxel
 *   (u, v, k) is set iff the sum over the same crossings of -sign(n_a) (n_a:
 *   the triangle's normal along the slicing axis, from orientation_2 of its
 *   projection; +1 entering, -1 leaving an outward-oriented solid), the
 *   winding number of the mesh around the center, is not 0. Same crossings,
 *   same exact depth tests, same perturbation: the two rules see the same
 *   set of crossings and differ only in how they combine them.
 *
 * Ties. A column exactly through an edge or vertex of a projected triangle is
 * decided by symbolic perturbation: the column is moved to
 * (uc + e, vc + e^2) for an infinitely small e > 0 (a top-left-like rule).
 * This is exact point-in-triangle for a point in general position, so a
 * column through an edge or vertex shared by the triangles of a closed mesh
 * counts once where the surface passes through the column and 0 or 2 times
 * where it folds back (a silhouette), so parity stays consistent.
 * The depth of such a crossing is that of the unperturbed column. Triangles
 * whose projection is degenerate (parallel to the column) contribute nothing.
 *
 * Cost: per triangle, only the columns inside its projected bounding box are
 * visited; the slice of each crossing is found by an exact search seeded by a
 * floating-point guess (usually two orientation_3 tests). Work is split over
 * bands of grid rows with vtkSMPTools, so no two threads write the same
 * column. Solid mode toggles one bit per crossing and converts the toggles to
 * parity with a prefix-XOR scan per column; NonZero instead records each
 * crossing (column, first center beyond it, +-1) per band, sorts them by
 * column and depth and sets the runs of centers whose running sum is not 0.
 *
 * - Conservative: voxel (i, j, k) is set iff some triangle touches its closed
 *   box, decided by CGAL::do_intersect(Triangle_3, Iso_cuboid_3) (degenerate
 *   triangles as segments or points). With UseConservativeFilter on (the
 *   default) a double-precision separating-axis test with a proven error
 *   margin answers first and CGAL only where it is within its margin: the same
 *   voxels; see vtkSlicemapExactConservative.h and vtkSlicemapTriangleBoxFilter.h.
 *
 * Adaptive grid: each column's near and far are its first and last crossing
 * depth, computed in double from the triangle's plane (the only rounded
 * values); the column's faces near + k h and centers near + (k + 1/2) h are
 * then evaluated in double, and each crossing is placed among them exactly
 * as above. A surface crossing outside [near, far] (given ranges) lands in
 * the first or last slice.
 *
 * With UseSideOfTriangleMesh on (solid mode, FillRule Parity only), every voxel center is
 * classified with CGAL::Side_of_triangle_mesh instead (a CGAL Surface_mesh
 * and AABB tree of the input; ON_BOUNDARY counts as inside). That is an
 * independent check of the parity method, for small grids: it costs one ray
 * query per voxel.
 *
 * In solid mode the total parity of each column (crossings beyond the grid
 * included) is checked: an odd column proves the mesh open, and is reported
 * with a warning and by GetNumberOfOddColumns() (NonZero: columns whose
 * signed crossings do not sum to 0).
 *
 * Stages reported: "build" (point gathering, triangle binning, or mesh and
 * tree building) and "query" (crossings and bit filling).
 *
 * @warning Solid results on open or self-intersecting meshes are undefined.
 * Side_of_triangle_mesh expects a closed mesh; a warning is given when the
 * input is not closed.
 *
 * Sources: the crossing scans (parity, winding) in
 * vtkSlicemapExactParity.cxx, the Side_of_triangle_mesh path (whose CGAL
 * headers cost most of the module's compile time) in
 * vtkSlicemapExactSideOfMesh.cxx, conservative mode in
 * vtkSlicemapExactConservative.cxx, the dispatch and tiles here.
 *
 * @sa vtkSlicemapExactVoxelizer vtkSlicemapBackend vtkSlicemapVoxelizerBase vtkSlicemapGrid
 */
#ifndef vtkSlicemapExactBackend_h
#define vtkSlicemapExactBackend_h

#include "vtkFiltersSlicemapExactModule.h" // for export macro
#include "vtkSlicemapBackend.h"

class VTKFILTERSSLICEMAPEXACT_EXPORT vtkSlicemapExactBackend : public vtkSlicemapBackend
{
public:
  static vtkSlicemapExactBackend* New();
  vtkTypeMacro(vtkSlicemapExactBackend, vtkSlicemapBackend);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * In solid mode, classify each voxel center with CGAL::Side_of_triangle_mesh
   * (ON_BOUNDARY counts as inside) instead of crossing parity (default off).
   * For validation on small grids; ignored, with a warning, in surface mode.
   */
  vtkSetMacro(UseSideOfTriangleMesh, vtkTypeBool);
  vtkGetMacro(UseSideOfTriangleMesh, vtkTypeBool);
  vtkBooleanMacro(UseSideOfTriangleMesh, vtkTypeBool);
  ///@}

  ///@{
  /**
   * In conservative mode, test each triangle against each box in double with a
   * proven error margin first, and with CGAL's exact predicates only where the
   * result is within the margin (default on). Off: CGAL for every box, the
   * slower path kept as the check of the filter (same voxels either way).
   */
  vtkSetMacro(UseConservativeFilter, vtkTypeBool);
  vtkGetMacro(UseConservativeFilter, vtkTypeBool);
  vtkBooleanMacro(UseConservativeFilter, vtkTypeBool);
  ///@}

  /**
   * Columns that the last solid parity run found crossed an odd number of
   * times in all (crossings beyond both ends of the grid included), or, with
   * FillRule NonZero, whose signed crossings do not sum to 0: 0 for a
   * closed mesh, and a warning is given when it is not. Any such column proves
   * the mesh open (the converse does not hold). -1 when not computed (surface
   * mode, UseSideOfTriangleMesh, or before the first run).
   */
  vtkGetMacro(NumberOfOddColumns, vtkIdType);

  /**
   * The backend's overrides (see vtkSlicemapBackend); ComputeSlicemapTiles():
   * bands of whole rows of at most the sink's MaximumTileWords words (at
   * least a row), each computed with the triangles that reach it;
   * UseSideOfTriangleMesh (solid) computes the whole slicemap.
   */
  vtkSlicemapBackendOverridesMacro();

#ifndef __VTK_WRAP__
  /// A new exact backend with this one's options: runs need no shared state.
  vtkSlicemapBackend* NewConcurrentBackend() override;
#endif

protected:
  vtkSlicemapExactBackend();
  ~vtkSlicemapExactBackend() override;

  // Whether tiles are cut from the whole slicemap (UseSideOfTriangleMesh).
  bool TilesWhole() const;
  // The run's progress, within the band of tiles being computed.
  bool BandProgress(double done);

  // ComputeSlicemap without the warning for an open mesh (NumberOfOddColumns).
  bool ComputeBlockWords(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], uint32_t* planes);
  bool ComputeConservative(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], uint32_t* planes);
  void WarnIfOpen(vtkIdType columns);
  // The crossing scans, in vtkSlicemapExactParity.cxx.
  bool ComputeByParity(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], uint32_t* planes, bool adaptive = false,
    bool computeRanges = false, double* nearDepths = nullptr, double* farDepths = nullptr);
  // UseSideOfTriangleMesh, where it applies (solid, parity); warns where not.
  bool UseSideOfTriangleMeshHere();
  // In vtkSlicemapExactSideOfMesh.cxx.
  bool ComputeBySideOfTriangleMesh(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], uint32_t* planes);

  vtkTypeBool UseSideOfTriangleMesh;
  vtkTypeBool UseConservativeFilter;
  vtkIdType NumberOfOddColumns = -1;
  double BandStart = 0.0; // the part of the run's progress the current
  double BandSpan = 1.0;  // band of tiles fills

private:
  vtkSlicemapExactBackend(const vtkSlicemapExactBackend&) = delete;
  void operator=(const vtkSlicemapExactBackend&) = delete;
};

#endif
