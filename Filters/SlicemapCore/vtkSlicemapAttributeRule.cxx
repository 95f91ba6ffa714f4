// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapVoxelizerBase's surface attributes: the input's point and cell
// arrays carried into the voxels of its conservative shell
// (vtkSlicemapSurfaceAttributes), beside Occupancy on output 0.
#include "vtkSlicemapVoxelizerBase.h"

#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSlicemapSurfaceAttributes.h"
#include "vtkTimerLog.h"

#include <algorithm>

void vtkSlicemapVoxelizerBase::AddAttributeArray(const char* name)
{
  if (!name ||
    std::find(this->AttributeArrays.begin(), this->AttributeArrays.end(), name) !=
      this->AttributeArrays.end())
  {
    return; // each array once
  }
  this->AttributeArrays.emplace_back(name);
  this->Modified();
}

void vtkSlicemapVoxelizerBase::RemoveAllAttributeArrays()
{
  if (!this->AttributeArrays.empty())
  {
    this->AttributeArrays.clear();
    this->Modified();
  }
}

int vtkSlicemapVoxelizerBase::GetNumberOfAttributeArrays()
{
  return static_cast<int>(this->AttributeArrays.size());
}

const char* vtkSlicemapVoxelizerBase::GetAttributeArray(int i)
{
  return i >= 0 && i < this->GetNumberOfAttributeArrays() ? this->AttributeArrays[i].c_str()
                                                          : nullptr;
}

const char* vtkSlicemapVoxelizerBase::GetAttributeReductionAsString()
{
  static const char* const names[] = { "Mean", "Max", "Min", "Area" };
  return names[this->AttributeReduction];
}

bool vtkSlicemapVoxelizerBase::ValidateAttributes(vtkPolyData* input)
{
  this->AttributeBytesPerVoxel = 0.0;
  if (this->AttributeArrays.empty())
  {
    return true;
  }
  if (this->GridType == ADAPTIVE_GRID || this->TileSink)
  {
    vtkErrorMacro("Attribute arrays need the dense uniform grid: "
      << (this->TileSink ? "a tile sink (a .vdb writer's) keeps no arrays"
                         : "the adaptive grid's voxels are not boxes of one grid")
      << ".");
    return false;
  }
  vtkSlicemapSurfaceAttributes attributes;
  std::string error;
  if (!attributes.SetArrays(input, this->AttributeArrays, error))
  {
    std::string blocks;
    for (const std::string& name : this->AttributeArrays)
    {
      blocks += this->BlocksLacking(name.c_str());
    }
    vtkErrorMacro(<< error << blocks);
    return false;
  }
  this->AttributeBytesPerVoxel = attributes.BytesPerVoxel();
  return true;
}

void vtkSlicemapVoxelizerBase::AddAttributes(vtkPolyData* input, vtkPolyData* surface,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  vtkImageData* output)
{
  if (this->AttributeArrays.empty())
  {
    return;
  }
  const double start = vtkTimerLog::GetUniversalTime();
  vtkSlicemapSurfaceAttributes attributes;
  std::string error;
  attributes.SetArrays(input, this->AttributeArrays, error); // checked by ValidateAttributes
  // each triangle's input cell: as given, or named by the triangulation
  auto* cells =
    vtkIdTypeArray::SafeDownCast(surface->GetCellData()->GetArray(SOURCE_CELLS_ARRAY_NAME));
  attributes.SetTriangles(surface->GetPoints(), triangles.data(), this->NumberOfTriangles,
    cells ? cells->GetPointer(0) : nullptr, input->GetNumberOfVerts() + input->GetNumberOfLines());
  for (const auto& array :
    attributes.Compute(grid, extent, this->AttributeReduction, this->AttributeFillValue))
  {
    output->GetPointData()->AddArray(array);
  }
  this->AddStage("attributes", vtkTimerLog::GetUniversalTime() - start);
}
