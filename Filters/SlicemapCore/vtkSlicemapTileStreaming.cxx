// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapTileStreaming.h"

#include "vtkSlicemapBackend.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapSignedDistance.h"
#include "vtkSlicemapValueStreaming.h"
#include "vtkSlicemapVolumeFraction.h"
#include "vtkSlicemapVoxelizerBase.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <cstring>
#include <memory>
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
  std::unique_ptr<vtkSlicemapValueStreaming> values;
  if (!this->ValueStreaming(points, triangles, grid, values))
  {
    return false;
  }
  vtkSlicemapTileStreaming counter(values ? values.get() : this->TileSink, grid.WordsPerColumn());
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
  if (values && !values->Finish(error))
  {
    vtkErrorMacro("The tile sink refused values: " << error);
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

bool vtkSlicemapVoxelizerBase::ValueStreaming(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid,
  std::unique_ptr<vtkSlicemapValueStreaming>& streaming)
{
  const char* name = this->TileSink->ValuesName();
  if (!name)
  {
    return true;
  }
  if (this->GenerateVolumeFraction && std::strcmp(name, "VolumeFraction") == 0)
  {
    auto fraction = std::make_shared<vtkSlicemapVolumeFraction>();
    this->PrepareFraction(points, triangles, grid, *fraction);
    const double voxelVolume = grid.Spacing(0) * grid.Spacing(1) * grid.Spacing(2);
    this->FractionVolume = 0.0;
    streaming.reset(new vtkSlicemapValueStreaming(this->TileSink, 0.0,
      [this, fraction, voxelVolume](const int extent[6], const unsigned char*, float* values)
      {
        this->FractionVolume += fraction->Compute(extent, values) * voxelVolume;
        return true;
      }));
    return true;
  }
  if (this->GenerateSignedDistance && std::strcmp(name, "SignedDistance") == 0)
  {
    // the input's triangles only: not the winding rule's caps after them
    auto distance = std::make_shared<vtkSlicemapSignedDistance>();
    distance->SetTriangles(points, triangles.data(), this->NumberOfTriangles);
    const double band = this->DistanceBand;
    this->NumberOfBandVoxels = 0;
    streaming.reset(new vtkSlicemapValueStreaming(this->TileSink,
      band * vtkSlicemapSignedDistance::VoxelSize(grid),
      [this, distance, band, grid](
        const int extent[6], const unsigned char* occupancy, float* values)
      {
        this->NumberOfBandVoxels += distance->Compute(grid, extent, occupancy, band, values);
        return true;
      }));
    return true;
  }
  vtkErrorMacro("The tile sink takes "
    << name << ", which this filter is not set to generate (GenerateVolumeFraction for "
    << "VolumeFraction, GenerateSignedDistance for SignedDistance).");
  return false;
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
