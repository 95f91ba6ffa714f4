#include "vtkSlicemapOpenVDBWriter.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSlicemapOpenVDBGrids.h"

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
  std::string name;
  if (this->GridName && *this->GridName)
  {
    name = this->GridName;
  }
  else if (scalars->GetName() && *scalars->GetName())
  {
    name = scalars->GetName();
  }
  else
  {
    name = this->GridType == FOG_GRID ? "density" : "occupancy";
  }
  std::string error;
  vtkIdType active = 0;
  this->UpdateProgress(0.0);
  if (!vtkSlicemapOpenVDBGrids::Write(
        this->FileName, image, scalars, name, this->GridType, active, error))
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": " << error);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  this->NumberOfActiveVoxels = active;
  this->UpdateProgress(1.0);
}

void vtkSlicemapOpenVDBWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GridName: " << (this->GridName ? this->GridName : "(none)") << "\n";
  os << indent << "GridType: " << (this->GridType == FOG_GRID ? "Fog" : "Bool") << "\n";
  os << indent << "NumberOfActiveVoxels: " << this->NumberOfActiveVoxels << "\n";
}
