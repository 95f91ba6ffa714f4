// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapBoundaryWinding
 * @brief   What the WINDING fill rule adds to the nonzero rule's column winding numbers.
 *
 * The generalized winding number w of a mesh with open edges (Jacobson et al.
 * 2013) is computed as the nonzero rule's integer winding number W of the mesh
 * closed by caps (each loop of open edges closed by a fan), minus the caps' own
 * generalized winding number c at the voxel centre: w = W - c, and a centre is
 * inside iff |w| > 1/2 (Inside()). Where |c| < 1/2 that test is W != 0, the
 * nonzero rule's; so only the centres near the caps where |c| >= 1/2 carry a
 * sample of c. This class holds those samples for a grid and gives them
 * column by column along any slicing axis (vtkSlicemapGrid's (u, v) order),
 * so that a backend's nonzero scan, which has W, corrects those slices
 * (CorrectColumn()).
 *
 * Header and implementation free of GL, CGAL and the pipeline; read-only
 * (thread-safe) once SetSamples() returned.
 *
 * @sa vtkSlicemapVoxelizerBase::SetFillRuleToWinding
 */
#ifndef vtkSlicemapBoundaryWinding_h
#define vtkSlicemapBoundaryWinding_h

#include "vtkCommonSlicemapModule.h" // for export macro
#include "vtkType.h"                 // for vtkIdType

#include <cmath>   // for std::fabs
#include <cstdint> // for uint32_t
#include <utility> // for std::pair
#include <vector>  // for std::vector

class VTKCOMMONSLICEMAP_EXPORT vtkSlicemapBoundaryWinding
{
public:
  /// One sample: c at the centre of slice Slice of a column.
  struct Sample
  {
    vtkIdType Column; // v * nu + u along the axis, whole-grid indices
    int Slice;
    double Value;
  };

  /// The winding rule's test from W (the closed mesh's winding number) and c.
  static bool Inside(int winding, double capWinding)
  {
    return std::fabs(winding - capWinding) > 0.5;
  }

  /**
   * The samples: c at voxel i + nx (j + ny k) of a grid of `dims` (one sample
   * a voxel, in any order). Indexes them along each of the three axes.
   */
  void SetSamples(const int dims[3], const std::vector<std::pair<vtkIdType, double>>& voxels);
  vtkIdType GetNumberOfSamples() const { return static_cast<vtkIdType>(this->ByAxis[2].size()); }

  /**
   * The samples of the columns of rows v in [v0, v1) along `axis`, by column
   * then slice (a scan's rows, including columns with samples but no crossing).
   */
  std::pair<const Sample*, const Sample*> Rows(int axis, int v0, int v1) const;

  /// Column index (v * nu + u, whole grid along `axis`) as (u, v).
  void ColumnUV(int axis, vtkIdType column, int& u, int& v) const;

  /**
   * Correct the bits of the samples in [first, last) (one column's, by slice)
   * whose slices lie in [sliceBegin, sliceEnd): bit Slice - sliceBegin of the
   * column, whose word w is words[w * wordStride], is set iff Inside(W, c),
   * W being windingAt(slice) (called with increasing slices).
   */
  template <typename WindingAt>
  static void CorrectColumn(const Sample* first, const Sample* last, int sliceBegin, int sliceEnd,
    uint32_t* words, vtkIdType wordStride, WindingAt&& windingAt)
  {
    for (; first != last; ++first)
    {
      if (first->Slice < sliceBegin || first->Slice >= sliceEnd)
      {
        continue;
      }
      const int k = first->Slice - sliceBegin;
      uint32_t& word = words[static_cast<vtkIdType>(k >> 5) * wordStride];
      const uint32_t bit = 1u << (k & 31);
      word = Inside(windingAt(first->Slice), first->Value) ? (word | bit) : (word & ~bit);
    }
  }

private:
  int NU[3] = { 0, 0, 0 };       // columns of a row along each axis
  std::vector<Sample> ByAxis[3]; // by column, then slice, along each axis
};

#endif
