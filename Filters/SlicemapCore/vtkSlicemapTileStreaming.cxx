// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapTileStreaming.h"

#include "vtkSlicemapBackend.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapVoxelizerBase.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <vector>

vtkSlicemapTileStreaming::vtkSlicemapTileStreaming(
  vtkSlicemapTileSink* target, vtkIdType wordsPerColumn)
  : Target(target)
  , WordsPerColumn(wordsPerColumn)
{
  this->MaximumTileWords = target->MaximumTileWords;
}

bool vtkSlicemapTileStreaming::BeginGrid(const vtkSlicemapGrid& grid, std::string& error)
{
  return this->Target->BeginGrid(grid, error);
}

bool vtkSlicemapTileStreaming::AddTile(
  int u0, int v0, int width, int height, const uint32_t* words, std::string& error)
{
  this->Occupied += vtkSlicemapGrid::CountSetBits(words, this->WordsPerColumn * width * height);
  const double t0 = vtkTimerLog::GetUniversalTime();
  const bool ok = this->Target->AddTile(u0, v0, width, height, words, error);
  this->Seconds += vtkTimerLog::GetUniversalTime() - t0;
  return ok;
}

//------------------------------------------------------------------------------
// vtkSlicemapVoxelizerBase's tile phases

void vtkSlicemapVoxelizerBase::SetTileSink(vtkSlicemapTileSink* sink)
{
  if (this->TileSink != sink)
  {
    this->TileSink = sink;
    this->Modified();
  }
}

bool vtkSlicemapVoxelizerBase::StreamTiles(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  vtkInformationVector* outputVector)
{
  this->SetOutputGeometry(grid, extent, outputVector);
  vtkSlicemapTileStreaming counter(this->TileSink, grid.WordsPerColumn());
  std::string error;
  if (!counter.BeginGrid(grid, error))
  {
    vtkErrorMacro("The tile sink refused the grid: " << error);
    return false;
  }
  // no triangles, no tiles: every column is empty
  if (!triangles.empty() && !this->ComputeSlicemapTiles(points, triangles, grid, &counter))
  {
    this->ReportAbort();
    return false;
  }
  std::copy(extent, extent + 6, this->ComputedExtent);
  this->AddStage("tiles", counter.Seconds);
  this->NumberOfOccupiedVoxels = counter.Occupied;
  if (this->ResolvedMode == SOLID)
  {
    this->SolidVolume =
      grid.Spacing(0) * grid.Spacing(1) * grid.Spacing(2) * this->NumberOfOccupiedVoxels;
  }
  return true;
}

bool vtkSlicemapVoxelizerBase::ComputeSlicemapTiles(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, vtkSlicemapTileSink* sink)
{
  return this->RunBackend(
    [&](vtkSlicemapBackend& backend)
    {
      if (!this->FuseAxes)
      {
        return backend.ComputeSlicemapTiles(points, triangles, grid, sink);
      }
      // the three axes' votes need whole columns of every axis: one tile
      int whole[6];
      double origin[3], spacing[3];
      grid.GetImageGeometry(whole, origin, spacing);
      std::vector<uint32_t> planes(grid.NumberOfPlaneWords(), 0u);
      return this->ComputeFusedSlicemap(points, triangles, grid, whole, planes.data()) &&
        vtkSlicemapBackend::SendWhole(grid, planes.data(), sink, this);
    });
}

double vtkSlicemapVoxelizerBase::TileBytesHeld(
  const vtkSlicemapGrid& grid, vtkIdType maximumTileWords)
{
  double bytes = 4.0 * static_cast<double>(grid.NumberOfPlaneWords()); // FuseAxes: whole
  if (!this->FuseAxes)
  {
    this->RunBackend(
      [&](vtkSlicemapBackend& backend)
      {
        bytes = backend.TileBytesHeld(grid, maximumTileWords);
        return true;
      });
  }
  return bytes;
}
