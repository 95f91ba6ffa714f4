// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapTileSink
 * @brief   Takes a packed slicemap tile by tile, so that the whole grid's words
 *          never exist at once.
 *
 * A voxelizer given a sink (vtkSlicemapVoxelizerBase::SetTileSink) calls
 * BeginGrid() once, then AddTile() for each rectangle of columns it has
 * finished, in any order; a column comes in one tile at most, and a column
 * of no tile is empty.
 * A tile's words use the word-plane layout of vtkSlicemapGrid restricted to
 * the tile: words[(w * height + y) * width + x] holds slices 32w .. 32w + 31 of
 * column (u0 + x, v0 + y), bits past the last slice zero. The words are only
 * valid during the call.
 *
 * MaximumTileWords (0: no limit) bounds the words of one tile: a backend that
 * can split its work keeps each tile within it, which bounds its memory.
 *
 * A label volume (vtkSlicemapVoxelizerBase::SetLabelSource) comes as values,
 * not bits: a sink whose AcceptsLabels() is true gets BeginGrid(), then
 * AddLabels() for each slab of the grid's image extent, in order, instead of
 * tiles; a slab holds at most MaximumTileWords * 4 bytes of labels and claims.
 *
 * A sink that names a point array of the voxelizer's output in ValuesName()
 * (SignedDistance, VolumeFraction) gets that array's values instead of bits:
 * BeginGrid(), then AddValues() for the voxels of each tile's columns, in any
 * order, each voxel once; the voxelizer keeps a tile's values and what they
 * are computed from within MaximumTileWords * 4 bytes.
 *
 * @sa vtkSlicemapGrid vtkSlicemapVoxelizerBase
 */
#ifndef vtkSlicemapTileSink_h
#define vtkSlicemapTileSink_h

#include "vtkCommonSlicemapModule.h" // for export macro
#include "vtkType.h"                 // for vtkIdType

#include <cstdint> // for uint32_t
#include <string>  // for std::string

class vtkDataArray;
class vtkSlicemapGrid;

class VTKCOMMONSLICEMAP_EXPORT vtkSlicemapTileSink
{
public:
  vtkSlicemapTileSink() = default;
  virtual ~vtkSlicemapTileSink();
  vtkSlicemapTileSink(const vtkSlicemapTileSink&) = delete;
  vtkSlicemapTileSink& operator=(const vtkSlicemapTileSink&) = delete;

  /**
   * The grid the tiles belong to (bounds resolved), before the first tile.
   * Return false with `error` set to stop.
   */
  virtual bool BeginGrid(const vtkSlicemapGrid& grid, std::string& error) = 0;

  /**
   * The words of columns [u0, u0 + width) x [v0, v0 + height). Return false
   * with `error` set to stop.
   */
  virtual bool AddTile(
    int u0, int v0, int width, int height, const uint32_t* words, std::string& error) = 0;

  /**
   * Whether AddLabels() takes a label volume; false here.
   */
  virtual bool AcceptsLabels() const;

  /**
   * The labels of the voxels of `extent` (a slab of whole z-slices of the
   * grid's image extent, grid.GetImageGeometry()): `labels` has one
   * component, x fastest, 0 where no label is. Return false with `error` set
   * to stop; this default refuses them.
   */
  virtual bool AddLabels(const int extent[6], vtkDataArray* labels, std::string& error);

  /**
   * The point array whose values AddValues() takes, or null (this default)
   * for packed tiles.
   */
  virtual const char* ValuesName() const;

  /**
   * The values of the voxels of `extent` (a box of the grid's image extent,
   * grid.GetImageGeometry(); one component, x fastest); `clamp` is the value
   * the array gives beyond what it resolves (a distance band's half-width; 0
   * for fractions). Return false with `error` set to stop; this default
   * refuses them.
   */
  virtual bool AddValues(
    const int extent[6], vtkDataArray* values, double clamp, std::string& error);

  /**
   * Most words one tile may hold; 0 for no limit.
   */
  vtkIdType MaximumTileWords = 0;
};

#endif
