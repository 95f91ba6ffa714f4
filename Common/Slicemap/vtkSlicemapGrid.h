// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapGrid
 * @brief   The voxel grid every Slicemap backend and test shares.
 *
 * Dims (nx, ny, nz) over Bounds: spacing = (max - min) / n and the center of
 * voxel i is min + (i + 0.5) * spacing, on each axis. The slicing axis is the
 * column direction; the two others are the image (column) axes U and V:
 * Z slices use (u, v) = (x, y), Y slices (x, z), X slices (y, z).
 *
 * The packed slicemap of a grid is a stack of "word planes":
 * planes[(w * nv + v) * nu + u] holds slices 32w .. 32w + 31 of column (u, v),
 * bit b being slice 32w + b. Bits past the last slice are zero.
 */
#ifndef vtkSlicemapGrid_h
#define vtkSlicemapGrid_h

#include "vtkCommonSlicemapModule.h" // for export macro
#include "vtkType.h"                 // for vtkIdType

#include <cstdint> // for uint32_t

class VTKCOMMONSLICEMAP_EXPORT vtkSlicemapGrid
{
public:
  int Dims[3] = { 1, 1, 1 };
  double Bounds[6] = { 0, 1, 0, 1, 0, 1 };
  int Axis = 2; // slicing axis: 0 x, 1 y, 2 z

  double Spacing(int a) const
  {
    return (this->Bounds[2 * a + 1] - this->Bounds[2 * a]) / this->Dims[a];
  }
  double Center(int a, vtkIdType i) const
  {
    return this->Bounds[2 * a] + (i + 0.5) * this->Spacing(a);
  }
  /**
   * Column space: x on axis a in voxels from the lower bound (pixels across
   * the columns, slices along them), as a float. Where x lies on a center or
   * a face (Center(a, i), Bounds + i * Spacing, as the exact backend computes
   * them), the result is that lattice point exactly; where x misses it but
   * rounds onto it or next to it, the result is one step to x's side of it,
   * a step that the GPU's float sums and differences with lattice points
   * keep. So a vertex compares with centers and faces on the GPU as in double
   * on the exact backend: axis-aligned faces on the lattice voxelize alike.
   */
  float ColumnCoordinate(int a, double x) const;
  int AxisU() const { return this->Axis == 0 ? 1 : 0; }
  int AxisV() const { return this->Axis == 2 ? 1 : 2; }
  int NU() const { return this->Dims[this->AxisU()]; }
  int NV() const { return this->Dims[this->AxisV()]; }
  int NS() const { return this->Dims[this->Axis]; }
  vtkIdType WordsPerColumn() const { return (this->NS() + 31) / 32; }
  vtkIdType NumberOfPlaneWords() const
  {
    return this->WordsPerColumn() * static_cast<vtkIdType>(this->NU()) * this->NV();
  }
  vtkIdType NumberOfVoxels() const
  {
    return static_cast<vtkIdType>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  }

  /**
   * The vtkImageData geometry of the grid: points at voxel centers.
   */
  void GetImageGeometry(int extent[6], double origin[3], double spacing[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      extent[2 * a] = 0;
      extent[2 * a + 1] = this->Dims[a] - 1;
      origin[a] = this->Center(a, 0);
      spacing[a] = this->Spacing(a);
    }
  }

  /**
   * Expand word planes into one byte a voxel (0/1), x fastest, as VTK images
   * store point scalars. Vectorizable loops; threads over planes.
   */
  void Unpack(const uint32_t* planes, unsigned char* voxels) const;

  /**
   * The inverse of Unpack: word planes (overwritten) from one byte a voxel
   * (nonzero = set), x fastest.
   */
  void Pack(const unsigned char* voxels, uint32_t* planes) const;

  /**
   * Zero the bits past the last slice in the top word plane.
   */
  void ClearPadding(uint32_t* planes) const;

  /**
   * The set bits of `count` words, counted by threads. Bit arithmetic the
   * compiler vectorizes: x86-64's baseline has no popcount instruction, and
   * __builtin_popcount's library call was 6% of a 2048^3 run.
   */
  static vtkIdType CountSetBits(const uint32_t* words, vtkIdType count);

  ///@{
  /**
   * Blocks (VTK streaming): the voxels of `extent` (inclusive voxel indices
   * xmin, xmax, ymin, ymax, zmin, zmax of this grid) as a grid of their own:
   * Dims the extent's sizes, Bounds its faces, the same axis. Its packed
   * planes describe the block (word planes of its NU() x NV() columns, bit b
   * of word w being slice extent's first + 32w + b). Compute geometry from
   * this grid, not from the block: the block's bounds are rounded.
   * ColumnExtent() widens `extent` to whole columns (every slice).
   */
  vtkSlicemapGrid SubGrid(const int extent[6]) const;
  void ColumnExtent(const int extent[6], int columns[6]) const;
  ///@}

  /**
   * Fill `planes` (this block's layout, overwritten) with slices firstSlice ..
   * firstSlice + NS() - 1 of `columns`: the word planes of the same NU() x
   * NV() columns, `columnWords` words a column. Bits past NS() are zero.
   */
  void CopySlices(
    const uint32_t* columns, vtkIdType columnWords, int firstSlice, uint32_t* planes) const;
};

#endif
