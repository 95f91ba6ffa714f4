// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapTileStreaming
 * @brief   The voxelizer's tiles on their way to the user's sink.
 *
 * vtkSlicemapVoxelizerBase streams a packed slicemap into a
 * vtkSlicemapTileSink (SetTileSink) instead of filling its outputs: its
 * StreamTiles() phase, ComputeSlicemapTiles() and TileBytesHeld() are
 * defined in vtkSlicemapTileStreaming.cxx beside this class, which passes the
 * backend's tiles on to the sink, counting their set bits and the seconds the
 * sink takes (the update's "tiles" stage and NumberOfOccupiedVoxels).
 *
 * Private to FiltersSlicemapCore.
 *
 * @sa vtkSlicemapTileSink vtkSlicemapVoxelizerBase vtkSlicemapBackend
 */
#ifndef vtkSlicemapTileStreaming_h
#define vtkSlicemapTileStreaming_h

#include "vtkSlicemapTileSink.h"

class vtkSlicemapTileStreaming : public vtkSlicemapTileSink
{
public:
  vtkSlicemapTileStreaming(vtkSlicemapTileSink* target, vtkIdType wordsPerColumn);
  bool BeginGrid(const vtkSlicemapGrid& grid, std::string& error) override;
  bool AddTile(
    int u0, int v0, int width, int height, const uint32_t* words, std::string& error) override;

  vtkSlicemapTileSink* Target;
  vtkIdType WordsPerColumn;
  vtkIdType Occupied = 0;
  double Seconds = 0.0;
};

#endif
