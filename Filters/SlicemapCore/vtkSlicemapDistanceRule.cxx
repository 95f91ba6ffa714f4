// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapVoxelizerBase's signed distance: the float array SignedDistance
// beside Occupancy on output 0 (vtkSlicemapSignedDistance), its sign the
// solid's.
#include "vtkSlicemapVoxelizerBase.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapSignedDistance.h"
#include "vtkTimerLog.h"

#include <cmath>
#include <limits>

void vtkSlicemapVoxelizerBase::SetDistanceBandToAll()
{
  this->SetDistanceBand(std::numeric_limits<double>::infinity());
}

bool vtkSlicemapVoxelizerBase::GetDistanceBandIsAll()
{
  return std::isinf(this->DistanceBand) && this->DistanceBand > 0.0;
}

bool vtkSlicemapVoxelizerBase::ValidateDistance(const vtkSlicemapGrid& grid)
{
  this->DistanceBytesPerVoxel = 0.0;
  if (!this->GenerateSignedDistance)
  {
    return true;
  }
  const char* refused = nullptr;
  if (this->GridType == ADAPTIVE_GRID)
  {
    refused = "the adaptive grid's voxels are not boxes of one grid: use the uniform grid";
  }
  else if (this->TileSink && this->GetDistanceBandIsAll())
  {
    refused = "the whole grid's distance (an infinite band) is not written into tiles (a .vdb "
              "level set is a narrow band): give a band of K voxels";
  }
  else if (this->LabelSource != LABELS_NONE)
  {
    refused = "label volumes have no one solid to take the sign from: turn labels off";
  }
  else if (this->Mode == SURFACE || this->Mode == CONSERVATIVE)
  {
    refused = "a distance needs a sign, which only a solid gives: set Mode Solid (or Auto on a "
              "closed mesh)";
  }
  if (refused)
  {
    vtkErrorMacro("SignedDistance: " << refused << ".");
    return false;
  }
  // K*h against the grid's diagonal, in voxels of h
  const double h = vtkSlicemapSignedDistance::VoxelSize(grid);
  double diagonal = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double side = grid.Dims[a] * grid.Spacing(a) / h;
    diagonal += side * side;
  }
  diagonal = std::sqrt(diagonal);
  const double band = this->DistanceBand;
  if (!(band > 0.0) || (std::isfinite(band) && band > diagonal))
  {
    vtkErrorMacro("SignedDistance: DistanceBand is "
      << band << " voxels; it must be a number > 0 (voxels of the largest spacing, " << h
      << ") and at most the grid's diagonal (" << diagonal
      << " voxels); for the whole grid use SetDistanceBandToAll().");
    return false;
  }
  // the float array, the nearest triangles of the whole grid, an occupancy of its own
  this->DistanceBytesPerVoxel =
    4.0 + (std::isinf(band) ? sizeof(vtkIdType) : 0.0) + (this->GenerateOccupancy ? 0.0 : 1.0);
  return true;
}

bool vtkSlicemapVoxelizerBase::CheckDistanceMode()
{
  if (!this->GenerateSignedDistance || this->ResolvedMode == SOLID)
  {
    return true;
  }
  vtkErrorMacro("SignedDistance: Mode Auto chose " << this->GetResolvedModeAsString()
                                                   << " for this mesh (" << this->NumberOfOpenEdges
                                                   << " open edges), which gives no sign: set "
                                                      "Mode Solid with FillRule Winding.");
  return false;
}

void vtkSlicemapVoxelizerBase::AddSignedDistance(vtkPolyData* surface,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  const uint32_t* words, vtkImageData* output)
{
  this->NumberOfBandVoxels = 0;
  if (!this->GenerateSignedDistance)
  {
    return;
  }
  const double start = vtkTimerLog::GetUniversalTime();
  const vtkSlicemapGrid block = grid.SubGrid(extent);
  // the sign: the output's Occupancy, or the planes unpacked for it
  std::vector<unsigned char> unpacked;
  const unsigned char* occupancy = nullptr;
  if (this->GenerateOccupancy)
  {
    occupancy =
      static_cast<unsigned char*>(output->GetPointData()->GetScalars()->GetVoidPointer(0));
  }
  else
  {
    unpacked.resize(block.NumberOfVoxels());
    block.Unpack(words, unpacked.data());
    occupancy = unpacked.data();
  }
  vtkNew<vtkFloatArray> distances;
  distances->SetName("SignedDistance");
  distances->SetNumberOfValues(block.NumberOfVoxels());
  vtkSlicemapSignedDistance distance;
  // the input's triangles only: not the winding rule's caps after them
  distance.SetTriangles(surface->GetPoints(), triangles.data(), this->NumberOfTriangles);
  this->NumberOfBandVoxels =
    distance.Compute(grid, extent, occupancy, this->DistanceBand, distances->GetPointer(0));
  output->GetPointData()->AddArray(distances);
  this->AddStage("distance", vtkTimerLog::GetUniversalTime() - start);
}
