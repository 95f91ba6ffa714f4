// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapOpenVDBReader.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSlicemapOpenVDBGrids.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkStandardNewMacro(vtkSlicemapOpenVDBReader);

struct vtkSlicemapOpenVDBReader::Internals
{
  vtkSlicemapOpenVDBGrids::Volume Volume;
  bool Loaded = false;
};

vtkSlicemapOpenVDBReader::vtkSlicemapOpenVDBReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

vtkSlicemapOpenVDBReader::~vtkSlicemapOpenVDBReader()
{
  this->SetFileName(nullptr);
  this->SetGridName(nullptr);
}

int vtkSlicemapOpenVDBReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->Internal->Loaded = false;
  this->Internal->Volume = vtkSlicemapOpenVDBGrids::Volume();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName is set.");
    return 0;
  }
  std::string error;
  if (!vtkSlicemapOpenVDBGrids::Read(
        this->FileName, this->GridName ? this->GridName : "", this->Internal->Volume, error))
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": " << error);
    return 0;
  }
  this->Internal->Loaded = true;
  const auto& volume = this->Internal->Volume;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), volume.Extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), volume.Origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), volume.Spacing, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), volume.Direction, 9);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, volume.ScalarType, 1);
  return 1;
}

int vtkSlicemapOpenVDBReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  if (!this->Internal->Loaded)
  {
    return 0;
  }
  const auto& volume = this->Internal->Volume;
  std::string error;
  vtkSmartPointer<vtkDataArray> values = vtkSlicemapOpenVDBGrids::Values(volume, error);
  if (!values)
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": " << error);
    return 0;
  }
  output->SetExtent(const_cast<int*>(volume.Extent));
  output->SetOrigin(volume.Origin);
  output->SetSpacing(volume.Spacing);
  output->SetDirectionMatrix(volume.Direction);
  output->GetPointData()->SetScalars(values);
  // a label grid: Labels and its table, as the voxelizer gave them
  if (!volume.LabelTable.empty())
  {
    if (!vtkSlicemapOpenVDBGrids::AddLabelTable(volume.LabelTable, output->GetFieldData(), error))
    {
      vtkErrorMacro("Cannot read " << this->FileName << ": " << error);
      return 0;
    }
    values->SetName("Labels");
  }
  this->UpdateProgress(1.0);
  return 1;
}

int vtkSlicemapOpenVDBReader::GetNumberOfGrids()
{
  return static_cast<int>(this->Internal->Volume.GridNames.size());
}

const char* vtkSlicemapOpenVDBReader::GetGridNameOf(int i)
{
  const auto& names = this->Internal->Volume.GridNames;
  return (i >= 0 && i < static_cast<int>(names.size())) ? names[i].c_str() : nullptr;
}

const char* vtkSlicemapOpenVDBReader::GetGridValueType()
{
  return this->Internal->Volume.GridType.c_str();
}

vtkIdType vtkSlicemapOpenVDBReader::GetNumberOfActiveVoxels()
{
  return this->Internal->Volume.ActiveVoxels;
}

bool vtkSlicemapOpenVDBReader::GetWrittenBySlicemap()
{
  return this->Internal->Volume.WrittenBySlicemap;
}

const char* vtkSlicemapOpenVDBReader::GetLabelTable()
{
  return this->Internal->Volume.LabelTable.c_str();
}

void vtkSlicemapOpenVDBReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GridName: " << (this->GridName ? this->GridName : "(none)") << "\n";
  os << indent << "NumberOfGrids: " << this->GetNumberOfGrids() << "\n";
  os << indent << "GridValueType: " << this->GetGridValueType() << "\n";
  os << indent << "NumberOfActiveVoxels: " << this->GetNumberOfActiveVoxels() << "\n";
  os << indent << "WrittenBySlicemap: " << this->GetWrittenBySlicemap() << "\n";
}
