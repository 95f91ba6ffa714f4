// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapValueStreaming
 * @brief   Turns the backend's packed tiles into the values a sink asked
 *          for (vtkSlicemapTileSink::ValuesName), tile by tile.
 *
 * A sink such as the OpenVDB writer's level set takes the voxelizer's
 * SignedDistance or VolumeFraction instead of bits, and never the dense
 * volume: the voxelizer puts this adapter between the backend and that sink.
 * Each tile's columns (every slice) become an extent of the image; its words
 * are unpacked to one byte a voxel (the solid the values take their sign
 * from), `Compute` fills the extent's float values, and the sink gets them
 * with AddValues. Columns no tile brought (a backend may leave out columns
 * with no voxel set, where a surface may still pass) get theirs in
 * Finish(), in rectangles of empty columns. Its MaximumTileWords is the
 * sink's over ValueBytesFactor, so that a tile's words, bytes and floats stay
 * within the sink's budget.
 *
 * Private to FiltersSlicemapCore.
 *
 * @sa vtkSlicemapTileStreaming vtkSlicemapTileSink
 */
#ifndef vtkSlicemapValueStreaming_h
#define vtkSlicemapValueStreaming_h

#include "vtkSlicemapGrid.h"     // for vtkSlicemapGrid
#include "vtkSlicemapTileSink.h" // for vtkSlicemapTileSink

#include <functional> // for std::function
#include <vector>     // for std::vector

class vtkFloatArray;

class vtkSlicemapValueStreaming : public vtkSlicemapTileSink
{
public:
  /// Fills `values` (one float a voxel of `extent`, x fastest) from the
  /// extent's solid `occupancy` (as many bytes); false to stop.
  using ComputeFunction =
    std::function<bool(const int extent[6], const unsigned char* occupancy, float* values)>;

  /// Bytes a tile takes for each 4 of its words: the words, a byte and a
  /// float a voxel (32 voxels a word).
  static constexpr vtkIdType ValueBytesFactor = 41;

  vtkSlicemapValueStreaming(vtkSlicemapTileSink* target, double clamp, ComputeFunction compute);
  bool BeginGrid(const vtkSlicemapGrid& grid, std::string& error) override;
  bool AddTile(
    int u0, int v0, int width, int height, const uint32_t* words, std::string& error) override;

  /// The values of the columns no tile brought, after the last tile.
  bool Finish(std::string& error);

private:
  // The image extent of columns [u0, u0 + width) x [v0, v0 + height), every slice.
  void ColumnsExtent(int u0, int v0, int width, int height, int extent[6]) const;
  bool AddColumns(
    int u0, int v0, int width, int height, const unsigned char* occupancy, std::string& error);

  vtkSlicemapTileSink* Target;
  double Clamp;
  ComputeFunction Compute;
  vtkSlicemapGrid Grid;
  std::vector<bool> Covered; // a column's values sent, u fastest
};

#endif
