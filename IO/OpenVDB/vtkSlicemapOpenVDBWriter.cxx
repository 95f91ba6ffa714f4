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

#include <algorithm>
#include <cmath>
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
  if (this->GridType == LEVEL_SET_GRID &&
    !(scalars && (scalars->GetDataType() == VTK_FLOAT || scalars->GetDataType() == VTK_DOUBLE)))
  {
    vtkDataArray* distance = image->GetPointData()->GetArray("SignedDistance");
    scalars = distance ? distance : scalars; // without one, the error names the scalars' type
  }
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
  if (!vtkSlicemapOpenVDBGrids::Write(this->FileName, image, scalars, name, this->GridType,
        this->ResolveLabelTable(image), active, error))
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": " << error);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  this->NumberOfActiveVoxels = active;
  this->WarnIfNotUniform(image->GetSpacing());
  this->Written = true;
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

std::string vtkSlicemapOpenVDBWriter::ResolveLabelTable(vtkImageData* image) const
{
  if (this->GridType != LABEL_GRID)
  {
    return std::string();
  }
  if (this->LabelTable)
  {
    return this->LabelTable;
  }
  // the voxelizer's table (vtkSlicemapVoxelizerBase::SetLabelSource)
  return image ? vtkSlicemapOpenVDBGrids::LabelTableJSON(image->GetFieldData()) : std::string();
}

vtkSlicemapVoxelizerBase* vtkSlicemapOpenVDBWriter::GetTileSource()
{
  if (!this->StreamFromVoxelizer || this->GetNumberOfInputConnections(0) != 1)
  {
    return nullptr;
  }
  auto* voxelizer = vtkSlicemapVoxelizerBase::SafeDownCast(this->GetInputAlgorithm(0, 0));
  const int port = this->GetInputConnection(0, 0)->GetIndex();
  if (!voxelizer || port > 1 || voxelizer->GetGridType() != vtkSlicemapVoxelizerBase::UNIFORM_GRID)
  {
    return nullptr;
  }
  // labels go to a label grid as slabs, fractions to a fog grid and distances
  // to a level set box by box when the voxelizer makes them, bits to the
  // others as tiles; the other pairings write the dense output
  const std::string values = this->TileValuesName();
  const bool labels = voxelizer->GetLabelSource() != vtkSlicemapVoxelizerBase::LABELS_NONE;
  if (values == "VolumeFraction")
  {
    return voxelizer->GetGenerateVolumeFraction() && !labels ? voxelizer : nullptr;
  }
  if (this->GridType == LEVEL_SET_GRID)
  {
    return voxelizer->GetGenerateSignedDistance() && !labels ? voxelizer : nullptr;
  }
  return (this->GridType == LABEL_GRID) == labels ? voxelizer : nullptr;
}

std::string vtkSlicemapOpenVDBWriter::TileValuesName()
{
  if (this->GridType == LEVEL_SET_GRID)
  {
    return "SignedDistance";
  }
  vtkInformation* info = this->GetInputArrayInformation(0);
  const char* name = this->GridType == FOG_GRID && info->Has(vtkDataObject::FIELD_NAME())
    ? info->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  return name && std::string(name) == "VolumeFraction" ? name : "";
}

int vtkSlicemapOpenVDBWriter::Write()
{
  vtkSlicemapVoxelizerBase* voxelizer = this->GetTileSource();
  if (voxelizer)
  {
    return this->WriteTiles(voxelizer);
  }
  // vtkWriter::Write() returns 1 when the input failed to update (WriteData
  // never ran, no file): that is a failure too
  this->Written = false;
  this->SetErrorCode(vtkErrorCode::NoError);
  const int updated = this->Superclass::Write();
  if (updated && !this->Written && this->GetErrorCode() == vtkErrorCode::NoError)
  {
    vtkErrorMacro("Cannot write " << (this->FileName ? this->FileName : "(no FileName)")
                                  << ": the input failed to update.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
  }
  return updated && this->Written ? 1 : 0;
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
  const std::string values = this->TileValuesName();
  std::unique_ptr<vtkSlicemapTileSink> sink =
    vtkSlicemapOpenVDBGrids::NewTileGrid(this->GridType, values);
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
  const bool labels = this->GridType == LABEL_GRID;
  if (!vtkSlicemapOpenVDBGrids::WriteTileGrid(sink.get(), this->FileName,
        this->ResolveGridName(labels ? "Labels" : (values.empty() ? "Occupancy" : values.c_str())),
        this->ResolveLabelTable(vtkImageData::SafeDownCast(voxelizer->GetOutputDataObject(0))),
        active, error))
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": " << error);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return 0;
  }
  this->NumberOfActiveVoxels = active;
  if (auto* image = vtkImageData::SafeDownCast(voxelizer->GetOutputDataObject(0)))
  {
    this->WarnIfNotUniform(image->GetSpacing());
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSlicemapOpenVDBWriter::WarnIfNotUniform(const double spacing[3])
{
  const double largest =
    std::max({ std::fabs(spacing[0]), std::fabs(spacing[1]), std::fabs(spacing[2]) });
  for (int a = 0; this->GridType == LEVEL_SET_GRID && a < 3; ++a)
  {
    if (std::fabs(std::fabs(spacing[a]) - largest) > 1e-9 * largest)
    {
      vtkWarningMacro("The level set in " << this->FileName << " has voxels of (" << spacing[0]
                                          << ", " << spacing[1] << ", " << spacing[2]
                                          << "), not cubes: OpenVDB's tools that need uniform "
                                             "voxels (level-set filters) will refuse it.");
      return;
    }
  }
}

void vtkSlicemapOpenVDBWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GridName: " << (this->GridName ? this->GridName : "(none)") << "\n";
  const char* types[] = { "Bool", "Fog", "Labels", "LevelSet" };
  os << indent << "GridType: " << types[this->GridType] << "\n";
  os << indent << "LabelTable: " << (this->LabelTable ? this->LabelTable : "(none)") << "\n";
  os << indent << "StreamFromVoxelizer: " << this->StreamFromVoxelizer << "\n";
  os << indent << "TileMemoryLimit: " << this->TileMemoryLimit << "\n";
  os << indent << "NumberOfActiveVoxels: " << this->NumberOfActiveVoxels << "\n";
}
