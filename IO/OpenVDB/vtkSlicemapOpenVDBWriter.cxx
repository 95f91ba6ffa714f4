// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapOpenVDBWriter.h"

#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSlicemapOpenVDBGrids.h"
#include "vtkSlicemapTileSink.h"
#include "vtkSlicemapVoxelizerBase.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <memory>

vtkStandardNewMacro(vtkSlicemapOpenVDBWriter);

vtkSlicemapOpenVDBWriter::vtkSlicemapOpenVDBWriter()
{
  // By default the point scalars; SetInputArrayToProcess picks another array.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkSlicemapOpenVDBWriter::~vtkSlicemapOpenVDBWriter()
{
  this->SetFileName(nullptr);
  this->SetGridName(nullptr);
  this->SetLabelTable(nullptr);
}

int vtkSlicemapOpenVDBWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

vtkImageData* vtkSlicemapOpenVDBWriter::GetInput()
{
  return vtkImageData::SafeDownCast(this->Superclass::GetInput());
}

void vtkSlicemapOpenVDBWriter::WriteData()
{
  this->NumberOfActiveVoxels = 0;
  vtkImageData* image = this->GetInput();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName is set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  if (!image)
  {
    vtkErrorMacro("No vtkImageData input to write to " << this->FileName << ".");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, image);
  if (!scalars)
  {
    vtkErrorMacro("The image has no point scalars (or no array selected) to write to "
      << this->FileName << ".");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  const std::string name = this->ResolveGridName(scalars->GetName());
  std::string error;
  vtkIdType active = 0;
  this->UpdateProgress(0.0);
  const bool labels = this->GridType == LABEL_GRID && this->LabelTable;
  if (!vtkSlicemapOpenVDBGrids::Write(this->FileName, image, scalars, name, this->GridType,
        labels ? this->LabelTable : "", active, error))
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": " << error);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  this->NumberOfActiveVoxels = active;
  this->UpdateProgress(1.0);
}

std::string vtkSlicemapOpenVDBWriter::ResolveGridName(const char* arrayName) const
{
  if (this->GridName && *this->GridName)
  {
    return this->GridName;
  }
  if (this->GridType == LABEL_GRID)
  {
    return "labels";
  }
  if (arrayName && *arrayName)
  {
    return arrayName;
  }
  return this->GridType == FOG_GRID ? "density" : "occupancy";
}

vtkSlicemapVoxelizerBase* vtkSlicemapOpenVDBWriter::GetTileSource()
{
  // The tiles are bits: a label grid needs the voxelizer's dense Labels.
  if (!this->StreamFromVoxelizer || this->GridType == LABEL_GRID ||
    this->GetNumberOfInputConnections(0) != 1)
  {
    return nullptr;
  }
  auto* voxelizer = vtkSlicemapVoxelizerBase::SafeDownCast(this->GetInputAlgorithm(0, 0));
  const int port = this->GetInputConnection(0, 0)->GetIndex();
  return voxelizer && port <= 1 &&
      voxelizer->GetGridType() == vtkSlicemapVoxelizerBase::UNIFORM_GRID
    ? voxelizer
    : nullptr;
}

int vtkSlicemapOpenVDBWriter::Write()
{
  vtkSlicemapVoxelizerBase* voxelizer = this->GetTileSource();
  return voxelizer ? this->WriteTiles(voxelizer) : this->Superclass::Write();
}

int vtkSlicemapOpenVDBWriter::WriteTiles(vtkSlicemapVoxelizerBase* voxelizer)
{
  this->NumberOfActiveVoxels = 0;
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName is set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }
  std::unique_ptr<vtkSlicemapTileSink> sink = vtkSlicemapOpenVDBGrids::NewTileGrid(this->GridType);
  sink->MaximumTileWords = static_cast<vtkIdType>(this->TileMemoryLimit) << 18; // 4-byte words
  this->UpdateProgress(0.0);
  voxelizer->SetTileSink(sink.get());
  const int port = this->GetInputConnection(0, 0)->GetIndex();
  const bool voxelized = voxelizer->GetExecutive()->Update(port) != 0;
  voxelizer->SetTileSink(nullptr); // its next update builds its outputs again
  std::string error;
  vtkIdType active = 0;
  if (!voxelized)
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": the voxelizer failed.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return 0;
  }
  if (!vtkSlicemapOpenVDBGrids::WriteTileGrid(
        sink.get(), this->FileName, this->ResolveGridName("Occupancy"), active, error))
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": " << error);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return 0;
  }
  this->NumberOfActiveVoxels = active;
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSlicemapOpenVDBWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GridName: " << (this->GridName ? this->GridName : "(none)") << "\n";
  const char* types[] = { "Bool", "Fog", "Labels" };
  os << indent << "GridType: " << types[this->GridType] << "\n";
  os << indent << "LabelTable: " << (this->LabelTable ? this->LabelTable : "(none)") << "\n";
  os << indent << "StreamFromVoxelizer: " << this->StreamFromVoxelizer << "\n";
  os << indent << "TileMemoryLimit: " << this->TileMemoryLimit << "\n";
  os << indent << "NumberOfActiveVoxels: " << this->NumberOfActiveVoxels << "\n";
}
