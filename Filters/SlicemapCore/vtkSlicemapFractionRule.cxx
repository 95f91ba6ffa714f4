// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapVoxelizerBase's volume fractions: the exact fraction of each
// voxel's box inside the solid (vtkSlicemapVolumeFraction), beside Occupancy
// on output 0.
#include "vtkSlicemapVoxelizerBase.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSlicemapComponents.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapVolumeFraction.h"
#include "vtkTimerLog.h"

bool vtkSlicemapVoxelizerBase::ValidateFraction()
{
  if (!this->GenerateVolumeFraction)
  {
    return true;
  }
  const char* why = nullptr;
  if (this->Mode == SURFACE || this->Mode == CONSERVATIVE)
  {
    why = "needs solid mode (Mode Solid or Auto): a surface has no volume";
  }
  else if (this->GridType == ADAPTIVE_GRID)
  {
    why = "needs the uniform grid: the adaptive grid's voxels are not boxes of one grid";
  }
  else if (this->LabelSource != LABELS_NONE)
  {
    why = "is not defined per label yet: voxelize without labels";
  }
  if (why)
  {
    vtkErrorMacro("GenerateVolumeFraction " << why << ".");
    return false;
  }
  return true;
}

bool vtkSlicemapVoxelizerBase::CheckFractionMesh(
  vtkPoints* points, const std::vector<vtkIdType>& triangles)
{
  if (!this->GenerateVolumeFraction || this->NumberOfTriangles == 0)
  {
    return true;
  }
  if (this->ResolvedMode != SOLID)
  {
    vtkErrorMacro("GenerateVolumeFraction needs a closed mesh: Mode Auto found "
      << this->NumberOfOpenEdges << " open edges and chose " << this->GetResolvedModeAsString()
      << ", which has no volume.");
    return false;
  }
  vtkIdType open = this->NumberOfOpenEdges;
  if (open < 0) // not counted (CheckClosed off)
  {
    open = vtkSlicemapComponents::SurveyEdges(points, triangles).Edges.Open;
  }
  if (open > 0)
  {
    vtkErrorMacro("GenerateVolumeFraction needs a closed mesh; this one has "
      << open
      << " open edges. Parity and nonzero have no solid there, and the winding rule's "
         "boundary near a hole is the curved surface w = 1/2, not a polygon that a "
         "voxel's box can be clipped by exactly: close the holes first.");
    return false;
  }
  return true;
}

void vtkSlicemapVoxelizerBase::PrepareFraction(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid,
  vtkSlicemapVolumeFraction& fraction)
{
  // on a closed mesh the winding rule is nonzero
  fraction.Prepare(points, triangles.data(), this->NumberOfTriangles, grid,
    this->ResolvedFillRule == PARITY ? PARITY : NONZERO,
    this->WeldedIds.empty() ? nullptr : this->WeldedIds.data());
  this->NumberOfCrossingTriangles = fraction.GetNumberOfCrossingTriangles();
}

void vtkSlicemapVoxelizerBase::AddVolumeFraction(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  vtkImageData* output)
{
  if (!this->GenerateVolumeFraction)
  {
    return;
  }
  const double start = vtkTimerLog::GetUniversalTime();
  vtkSmartPointer<vtkDataArray> fractions;
  if (this->VolumeFractionPrecision == vtkAlgorithm::DOUBLE_PRECISION)
  {
    fractions = vtkSmartPointer<vtkDoubleArray>::New();
  }
  else
  {
    fractions = vtkSmartPointer<vtkFloatArray>::New();
  }
  fractions->SetName("VolumeFraction");
  fractions->SetNumberOfTuples(static_cast<vtkIdType>(extent[1] - extent[0] + 1) *
    (extent[3] - extent[2] + 1) * (extent[5] - extent[4] + 1));
  vtkSlicemapVolumeFraction fraction;
  this->PrepareFraction(points, triangles, grid, fraction);
  auto* doubles = vtkDoubleArray::SafeDownCast(fractions);
  const double sum = doubles
    ? fraction.Compute(extent, doubles->GetPointer(0))
    : fraction.Compute(extent, vtkFloatArray::SafeDownCast(fractions)->GetPointer(0));
  this->FractionVolume = sum * grid.Spacing(0) * grid.Spacing(1) * grid.Spacing(2);
  if (fraction.GetNumberOfOutOfRange() > 0)
  {
    vtkWarningMacro(<< fraction.GetNumberOfOutOfRange()
                    << " volume fractions were off [0, 1] by more than rounding (clamped): "
                       "the mesh has coplanar overlapping faces or is not closed.");
  }
  output->GetPointData()->AddArray(fractions);
  this->AddStage("fraction", vtkTimerLog::GetUniversalTime() - start);
}
