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
  this->Covered.assign(static_cast<size_t>(grid.NU()) * grid.NV(), false);
  return this->Target->BeginGrid(grid, error);
}

bool vtkSlicemapValueStreaming::AddTile(
  int u0, int v0, int width, int height, const uint32_t* words, std::string& error)
{
  // a tile's words are the word planes of the block of its columns
  int extent[6];
  this->ColumnsExtent(u0, v0, width, height, extent);
  const vtkSlicemapGrid block = this->Grid.SubGrid(extent);
  std::vector<unsigned char> occupancy(static_cast<size_t>(block.NumberOfVoxels()));
  block.Unpack(words, occupancy.data());
  return this->AddColumns(u0, v0, width, height, occupancy.data(), error);
}

bool vtkSlicemapValueStreaming::Finish(std::string& error)
{
  const int nu = this->Grid.NU(), nv = this->Grid.NV();
  const vtkIdType columnWords = this->Grid.WordsPerColumn();
  auto covered = [&](int u, int v) { return this->Covered[static_cast<size_t>(v) * nu + u]; };
  // greedy rectangles: a row's run of uncovered columns, grown down while the
  // rows below have it uncovered too and the tile stays within its words
  for (int v0 = 0; v0 < nv; ++v0)
  {
    for (int u0 = 0; u0 < nu; ++u0)
    {
      if (covered(u0, v0))
      {
        continue;
      }
      int u1 = u0 + 1;
      while (u1 < nu && !covered(u1, v0) &&
        (this->MaximumTileWords == 0 || (u1 - u0 + 1) * columnWords <= this->MaximumTileWords))
      {
        ++u1;
      }
      int v1 = v0 + 1;
      auto free = [&](int v)
      {
        for (int u = u0; u < u1; ++u)
        {
          if (covered(u, v))
          {
            return false;
          }
        }
        return true;
      };
      while (v1 < nv && free(v1) &&
        (this->MaximumTileWords == 0 ||
          static_cast<vtkIdType>(u1 - u0) * (v1 - v0 + 1) * columnWords <= this->MaximumTileWords))
      {
        ++v1;
      }
      const std::vector<unsigned char> empty(
        static_cast<size_t>(u1 - u0) * (v1 - v0) * this->Grid.NS(), 0);
      if (!this->AddColumns(u0, v0, u1 - u0, v1 - v0, empty.data(), error))
      {
        return false;
      }
      u0 = u1 - 1;
    }
  }
  return true;
}

void vtkSlicemapValueStreaming::ColumnsExtent(
  int u0, int v0, int width, int height, int extent[6]) const
{
  const vtkSlicemapGrid& grid = this->Grid;
  extent[2 * grid.AxisU()] = u0;
  extent[2 * grid.AxisU() + 1] = u0 + width - 1;
  extent[2 * grid.AxisV()] = v0;
  extent[2 * grid.AxisV() + 1] = v0 + height - 1;
  extent[2 * grid.Axis] = 0;
  extent[2 * grid.Axis + 1] = grid.NS() - 1;
}

bool vtkSlicemapValueStreaming::AddColumns(
  int u0, int v0, int width, int height, const unsigned char* occupancy, std::string& error)
{
  int extent[6];
  this->ColumnsExtent(u0, v0, width, height, extent);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfValues(static_cast<vtkIdType>(width) * height * this->Grid.NS());
  if (!this->Compute(extent, occupancy, values->GetPointer(0)))
  {
    error = "the values were not computed";
    return false;
  }
  for (int v = v0; v < v0 + height; ++v)
  {
    for (int u = u0; u < u0 + width; ++u)
    {
      this->Covered[static_cast<size_t>(v) * this->Grid.NU() + u] = true;
    }
  }
  return this->Target->AddValues(extent, values, this->Clamp, error);
}
