// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapVoxelizerBase's winding fill rule for open meshes: the caps that
// close their holes and the caps' winding number near them
// (vtkSlicemapBoundaryCaps), handed to the backend's nonzero scan
// (vtkSlicemapBoundaryWinding).
#include "vtkSlicemapVoxelizerBase.h"

#include "vtkPoints.h"
#include "vtkSlicemapBoundaryCaps.h"
#include "vtkSlicemapBoundaryWinding.h"
#include "vtkSlicemapComponents.h"
#include "vtkSlicemapGrid.h"
#include "vtkTimerLog.h"

#include <tuple>

namespace
{
// The mesh's points followed by the caps' apexes, in double.
vtkSmartPointer<vtkPoints> WithApexes(vtkPoints* points, const std::vector<double>& apexes)
{
  auto closed = vtkSmartPointer<vtkPoints>::New();
  closed->SetDataTypeToDouble();
  closed->GetData()->DeepCopy(points->GetData()); // converts float to double
  for (size_t i = 0; i < apexes.size(); i += 3)
  {
    closed->InsertNextPoint(&apexes[i]);
  }
  return closed;
}
}

bool vtkSlicemapVoxelizerBase::PrepareWinding(vtkSmartPointer<vtkPoints>& points,
  std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  const vtkSlicemapComponents::EdgeSurvey* counted)
{
  if (this->ResolvedMode != SOLID || this->ResolvedFillRule != WINDING ||
    this->NumberOfTriangles == 0)
  {
    return true;
  }
  const double start = vtkTimerLog::GetUniversalTime();
  // the open edges by the ids the check counted edges with (welded when the
  // point ids alone leave some open), only where the check found edges that
  // may be open (the winding rule's check always analyzes the components)
  const std::vector<vtkIdType>& welded = counted ? counted->Welded : this->WeldedIds;
  const vtkSlicemapBoundaryCaps::Caps caps = vtkSlicemapBoundaryCaps::Build(
    points, triangles, welded.empty() ? nullptr : &welded, &this->BoundaryPoints);
  this->AddStage("caps", vtkTimerLog::GetUniversalTime() - start);
  const double sampleStart = vtkTimerLog::GetUniversalTime();
  this->NumberOfBoundaryLoops = caps.Loops;
  this->CapAreaFraction = caps.MeshArea > 0 ? caps.Area / caps.MeshArea : 0.0;
  const bool sheet = caps.Loops > 0 && this->CapAreaFraction >= SHEET_CAP_AREA_FRACTION;
  if (sheet && this->Mode == AUTO_MODE)
  {
    std::tie(this->ResolvedMode, this->ResolvedFillRule) =
      ModeForMesh(true, true, true, this->FillRule);
    vtkWarningMacro("The input is a sheet (an open surface whose "
      << caps.Loops << " holes take caps of " << static_cast<int>(100 * this->CapAreaFraction + 0.5)
      << "% of its area: it encloses no volume): Mode Auto keeps it a conservative surface. "
         "Set Mode Solid and FillRule Winding to fill what it encloses anyway.");
    this->AddStage("winding", vtkTimerLog::GetUniversalTime() - sampleStart);
    return true;
  }
  if (sheet)
  {
    vtkWarningMacro("The input is a sheet (its "
      << caps.Loops << " holes take caps of " << static_cast<int>(100 * this->CapAreaFraction + 0.5)
      << "% of its area): its winding number is near 1/2 over much of the grid, so the winding "
         "solid there depends on small changes of the mesh.");
  }
  if (caps.Triangles.empty())
  {
    // closed and consistent: the winding rule is the nonzero rule
    this->NumberOfWindingSamples = 0;
    this->AddStage("winding", vtkTimerLog::GetUniversalTime() - sampleStart);
    return true;
  }
  if (this->GridType == ADAPTIVE_GRID)
  {
    vtkErrorMacro("FillRule Winding on an open mesh ("
      << caps.OpenEdges
      << " open edges) needs the uniform grid: the caps' winding number is sampled at the "
         "uniform grid's centres. Use the uniform grid, or FillRule NonZero on a closed mesh.");
    return false;
  }
  auto samples = vtkSlicemapBoundaryCaps::Sample(
    points, caps, grid, extent, [this]() { return !this->GetAbortExecute(); });
  if (this->GetAbortExecute())
  {
    return false;
  }
  this->BoundaryWinding.reset(new vtkSlicemapBoundaryWinding);
  this->BoundaryWinding->SetSamples(grid.Dims, samples);
  this->NumberOfWindingSamples = static_cast<vtkIdType>(samples.size());
  points = WithApexes(points, caps.Apexes);
  triangles.insert(triangles.end(), caps.Triangles.begin(), caps.Triangles.end());
  this->AddStage("winding", vtkTimerLog::GetUniversalTime() - sampleStart);
  return true;
}
