/**
 * @file    vtkSlicemapExactConservative.h
 * @brief   Exact conservative voxelization (private to FiltersSlicemapExact).
 *
 * Voxel (i, j, k) is set iff some triangle touches its closed box
 * [f_i, f_i+1] x [f_j, f_j+1] x [f_k, f_k+1], with f_k = Bounds[2a] + k * Spacing(a)
 * evaluated in double; decided by CGAL::do_intersect(Triangle_3, Iso_cuboid_3)
 * with exact predicates. Degenerate triangles are tested as the segment or
 * point they are. With the filter on, a triangle that is not degenerate is
 * first tested in double by vtkSlicemapTriangleBoxFilter, and by CGAL only
 * where that test is uncertain: the same voxels, faster. One of the translation
 * units that include CGAL.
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
 * OR the conservative voxels of the triangles (3 point ids each, checked by
 * the caller) into the word planes of `grid`, through the floating-point
 * filter when `useFilter`.
 */
void Compute(vtkPoints* points, const std::vector<vtkIdType>& triangles,
  const vtkSlicemapGrid& grid, uint32_t* planes, bool useFilter);
}

#endif
