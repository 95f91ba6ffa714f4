// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkSlicemapExactConservative.h
 * @brief   Exact conservative voxelization (private to FiltersSlicemapExact).
 *
 * Voxel (i, j, k) is set iff some triangle touches its closed box
 * [f_i, f_i+1] x [f_j, f_j+1] x [f_k, f_k+1], with f_k = Bounds[2a] + k * Spacing(a)
 * evaluated in double; decided by CGAL::do_intersect(Triangle_3, Iso_cuboid_3)
 * with exact predicates. Degenerate triangles are tested as the segment or
 * point they are. With the filter on, a triangle is first tested in double by
 * vtkSlicemapTriangleBoxFilter, and by CGAL only where that test is uncertain:
 * the same voxels, faster. Inside one or two voxels it needs no test (each holds
 * a vertex); inside one slab of voxels along an axis, the 2-D test of its
 * projection across that axis decides (degenerate triangles too); otherwise the
 * 3-D test, for triangles that are not degenerate. One of the translation units
 * that include CGAL.
 */
#ifndef vtkSlicemapExactConservative_h
#define vtkSlicemapExactConservative_h

#include "vtkType.h" // for vtkIdType

#include <cstdint> // for uint32_t
#include <vector>  // for std::vector

class vtkSlicemapGrid;

namespace vtkSlicemapExactConservative
{
/**
 * OR the conservative voxels of block `extent` of `grid` that triangles
 * [first, last) (3 point ids each into `xyz`, the points' coordinates as 3
 * contiguous doubles each) touch into `planes`, the word planes of the block's
 * whole columns (grid.SubGrid(columns), grid.ColumnExtent(extent, columns)),
 * through the floating-point filter when `useFilter`. False if a triangle
 * refers to a point that `xyz` lacks (that triangle is skipped).
 */
bool Compute(const std::vector<double>& xyz, const std::vector<vtkIdType>& triangles,
  vtkIdType first, vtkIdType last, const vtkSlicemapGrid& grid, const int extent[6],
  uint32_t* planes, bool useFilter);
}

#endif
