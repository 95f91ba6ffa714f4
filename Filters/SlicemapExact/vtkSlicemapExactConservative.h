/**
 * @file    vtkSlicemapExactConservative.h
 * @brief   Exact conservative voxelization (private to FiltersSlicemapExact).
 *
 * Voxel (i, j, k) is set iff some triangle touches its closed box
 * [f_i, f_i+1] x [f_j, f_j+1] x [f_k, f_k+1], with f_k = Bounds[2a] + k * Spacing(a)
 * evaluated in double; decided by CGAL::do_intersect(Triangle_3, Iso_cuboid_3)
 * with exact predicates. Degenerate triangles are tested as the segment or
 * point they are. The only translation unit besides vtkSlicemapExactVoxelizer
 * that includes CGAL.
 */
#ifndef vtkSlicemapExactConservative_h
#define vtkSlicemapExactConservative_h

#include "vtkType.h" // for vtkIdType

#include <cstdint> // for uint32_t
#include <vector>  // for std::vector

class vtkPoints;
class vtkSlicemapGrid;

namespace vtkSlicemapExactConservative
{
/**
 * OR the conservative voxels of block `extent` of `grid` that triangles
 * [first, last) (3 point ids each, checked by the caller) touch into
 * `planes`, the word planes of the block's whole columns
 * (grid.SubGrid(columns), grid.ColumnExtent(extent, columns)).
 */
void Compute(vtkPoints* points, const std::vector<vtkIdType>& triangles, vtkIdType first,
  vtkIdType last, const vtkSlicemapGrid& grid, const int extent[6], uint32_t* planes);
}

#endif
