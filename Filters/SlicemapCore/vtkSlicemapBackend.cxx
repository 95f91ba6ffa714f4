// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapBackend.h"

#include "vtkSlicemapGrid.h"
#include "vtkSlicemapTileSink.h"

#include <string>

vtkSlicemapBackend::Host::~Host() = default;

vtkSlicemapBackend::vtkSlicemapBackend() = default;

vtkSlicemapBackend::~vtkSlicemapBackend() = default;

void vtkSlicemapBackend::BeginRun(
  Host* host, int mode, int fillRule, const vtkSlicemapBoundaryWinding* boundary)
{
  this->RunHost = host;
  this->Mode = mode;
  this->FillRule = fillRule == vtkSlicemapModes::WINDING ? vtkSlicemapModes::NONZERO : fillRule;
  this->BoundaryWinding = fillRule == vtkSlicemapModes::WINDING ? boundary : nullptr;
}

void vtkSlicemapBackend::EndRun()
{
  this->RunHost = nullptr;
  this->BoundaryWinding = nullptr;
}

bool vtkSlicemapBackend::ReportProgress(double done)
{
  return this->RunHost ? this->RunHost->ReportProgress(done) : true;
}

void vtkSlicemapBackend::AddStage(const char* name, double seconds, bool excludeFromTotal)
{
  if (this->RunHost)
  {
    this->RunHost->AddStage(name, seconds, excludeFromTotal);
  }
}

vtkObject* vtkSlicemapBackend::GetMessenger()
{
  return this->RunHost ? this->RunHost->GetMessenger() : this;
}

bool vtkSlicemapBackend::ComputeSlicemapTiles(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, vtkSlicemapTileSink* sink)
{
  int whole[6];
  double origin[3], spacing[3];
  grid.GetImageGeometry(whole, origin, spacing);
  std::vector<uint32_t> planes(grid.NumberOfPlaneWords(), 0u);
  return this->ComputeSlicemap(points, triangles, grid, whole, planes.data()) &&
    SendWhole(grid, planes.data(), sink, this->GetMessenger());
}

double vtkSlicemapBackend::TileBytesHeld(const vtkSlicemapGrid& grid, vtkIdType)
{
  return 4.0 * static_cast<double>(grid.NumberOfPlaneWords());
}

vtkSlicemapBackend* vtkSlicemapBackend::NewConcurrentBackend()
{
  return nullptr;
}

bool vtkSlicemapBackend::SendWhole(
  const vtkSlicemapGrid& grid, uint32_t* planes, vtkSlicemapTileSink* sink, vtkObject* messenger)
{
  grid.ClearPadding(planes);
  std::string error;
  if (!sink->AddTile(0, 0, grid.NU(), grid.NV(), planes, error))
  {
    vtkErrorWithObjectMacro(messenger, "The tile sink failed: " << error);
    return false;
  }
  return true;
}

void vtkSlicemapBackend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->Mode << "\n";
  os << indent << "FillRule: " << this->FillRule << "\n";
  os << indent << "Host: " << static_cast<void*>(this->RunHost) << "\n";
  os << indent << "BoundaryWinding: " << static_cast<const void*>(this->BoundaryWinding) << "\n";
}
