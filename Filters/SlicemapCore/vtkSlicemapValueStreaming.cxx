// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapValueStreaming.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"

#include <algorithm>
#include <utility>
#include <vector>

vtkSlicemapValueStreaming::vtkSlicemapValueStreaming(
  vtkSlicemapTileSink* target, double clamp, ComputeFunction compute)
  : Target(target)
  , Clamp(clamp)
  , Compute(std::move(compute))
{
  this->MaximumTileWords = target->MaximumTileWords > 0
    ? std::max<vtkIdType>(1, target->MaximumTileWords / ValueBytesFactor)
    : 0;
}

bool vtkSlicemapValueStreaming::BeginGrid(const vtkSlicemapGrid& grid, std::string& error)
{
  this->Grid = grid;
  return this->Target->BeginGrid(grid, error);
}

bool vtkSlicemapValueStreaming::AddTile(
  int u0, int v0, int width, int height, const uint32_t* words, std::string& error)
{
  // the tile's columns, every slice, as an extent of the image
  const vtkSlicemapGrid& grid = this->Grid;
  int extent[6];
  extent[2 * grid.AxisU()] = u0;
  extent[2 * grid.AxisU() + 1] = u0 + width - 1;
  extent[2 * grid.AxisV()] = v0;
  extent[2 * grid.AxisV() + 1] = v0 + height - 1;
  extent[2 * grid.Axis] = 0;
  extent[2 * grid.Axis + 1] = grid.NS() - 1;
  // a tile's words are the word planes of the block of its columns
  const vtkSlicemapGrid block = grid.SubGrid(extent);
  std::vector<unsigned char> occupancy(static_cast<size_t>(block.NumberOfVoxels()));
  block.Unpack(words, occupancy.data());
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfValues(block.NumberOfVoxels());
  if (!this->Compute(extent, occupancy.data(), values->GetPointer(0)))
  {
    error = "the values were not computed";
    return false;
  }
  return this->Target->AddValues(extent, values, this->Clamp, error);
}
