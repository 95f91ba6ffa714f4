#include "vtkSlicemapVoxelizerBase.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArrayRange.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapGrid.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimerLog.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"

#include <vtksys/SystemInformation.hxx>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>

vtkSlicemapVoxelizerBase::vtkSlicemapVoxelizerBase()
{
  this->Dimensions[0] = this->Dimensions[1] = this->Dimensions[2] = 128;
  // min >= max: use the input's bounds, grown so nothing touches the border
  for (int i = 0; i < 3; ++i)
  {
    this->ModelBounds[2 * i] = 0.0;
    this->ModelBounds[2 * i + 1] = -1.0;
  }
  this->Mode = SURFACE;
  this->SlicingAxis = 2;
  this->GenerateOccupancy = 1;
  this->GeneratePackedSlicemap = 0;
  this->SetNumberOfOutputPorts(2);
}

vtkSlicemapVoxelizerBase::~vtkSlicemapVoxelizerBase() = default;

int vtkSlicemapVoxelizerBase::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

vtkImageData* vtkSlicemapVoxelizerBase::GetPackedOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(1));
}

const char* vtkSlicemapVoxelizerBase::GetModeAsString()
{
  return this->Mode == SOLID ? "Solid" : "Surface";
}

const char* vtkSlicemapVoxelizerBase::GetStageName(int i)
{
  return (i >= 0 && i < this->GetNumberOfStages()) ? this->Stages[i].first.c_str() : nullptr;
}

double vtkSlicemapVoxelizerBase::GetStageSeconds(int i)
{
  return (i >= 0 && i < this->GetNumberOfStages()) ? this->Stages[i].second : 0.0;
}

double vtkSlicemapVoxelizerBase::GetStageSeconds(const char* name)
{
  for (const auto& stage : this->Stages)
  {
    if (name && stage.first == name)
    {
      return stage.second;
    }
  }
  return 0.0;
}

void vtkSlicemapVoxelizerBase::AddStage(const char* name, double seconds, bool excludeFromTotal)
{
  this->Stages.emplace_back(name, seconds);
  if (excludeFromTotal)
  {
    this->ExcludedSeconds += seconds;
  }
}

void vtkSlicemapVoxelizerBase::GetGridBounds(double bounds[6])
{
  std::copy(this->GridBounds, this->GridBounds + 6, bounds);
}

bool vtkSlicemapVoxelizerBase::ResolveGrid(
  vtkPolyData* input, vtkSlicemapGrid& grid, std::string& error)
{
  std::copy(this->Dimensions, this->Dimensions + 3, grid.Dims);
  grid.Axis = this->SlicingAxis;
  for (int a = 0; a < 3; ++a)
  {
    if (this->Dimensions[a] <= 0)
    {
      std::ostringstream msg;
      msg << "Dimensions must be positive, got (" << this->Dimensions[0] << ", "
          << this->Dimensions[1] << ", " << this->Dimensions[2] << ").";
      error = msg.str();
      return false;
    }
  }
  int validAxes = 0;
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(this->ModelBounds[2 * a]) || !std::isfinite(this->ModelBounds[2 * a + 1]))
    {
      error = "ModelBounds must be finite.";
      return false;
    }
    validAxes += this->ModelBounds[2 * a] < this->ModelBounds[2 * a + 1];
  }
  if (validAxes != 0 && validAxes != 3)
  {
    std::ostringstream msg;
    msg << "ModelBounds (" << this->ModelBounds[0] << ", " << this->ModelBounds[1] << ", "
        << this->ModelBounds[2] << ", " << this->ModelBounds[3] << ", " << this->ModelBounds[4]
        << ", " << this->ModelBounds[5] << ") have min >= max on";
    for (int a = 0; a < 3; ++a)
    {
      if (!(this->ModelBounds[2 * a] < this->ModelBounds[2 * a + 1]))
      {
        msg << " " << "xyz"[a];
      }
    }
    msg << " only: give min < max on every axis, or min >= max on every axis to use the "
           "input's bounds.";
    error = msg.str();
    return false;
  }
  if (validAxes == 3)
  {
    std::copy(this->ModelBounds, this->ModelBounds + 6, grid.Bounds);
    return true;
  }
  double bounds[6] = { 0, 1, 0, 1, 0, 1 };
  if (input && input->GetNumberOfPoints() > 0)
  {
    input->GetPoints()->GetBounds(bounds);
  }
  // one voxel of padding on each side; flat axes borrow the largest voxel size
  double spacing[3];
  double largest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double extent = bounds[2 * a + 1] - bounds[2 * a];
    const int n = grid.Dims[a];
    spacing[a] = n >= 3 ? extent / (n - 2) : 2.0 * extent / n;
    largest = std::max(largest, spacing[a]);
  }
  if (!(largest > 0.0) || !std::isfinite(largest))
  {
    error = "The input's bounds have zero size (a single point); give ModelBounds.";
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    const double center = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
    const double s = spacing[a] > 0.0 ? spacing[a] : largest;
    const double half = 0.5 * s * grid.Dims[a];
    grid.Bounds[2 * a] = center - half;
    grid.Bounds[2 * a + 1] = center + half;
    if (!(grid.Bounds[2 * a] < grid.Bounds[2 * a + 1]))
    {
      error = "The input's extent is too small for double precision at its position; give "
              "ModelBounds.";
      return false;
    }
  }
  return true;
}

int vtkSlicemapVoxelizerBase::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkSlicemapGrid grid;
  std::string error;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  // With default bounds the grid depends on the input's data; it is set again
  // in RequestData once the input is up to date.
  if (!this->ResolveGrid(input, grid, error))
  {
    for (int a = 0; a < 3; ++a)
    {
      grid.Dims[a] = std::max(1, this->Dimensions[a]);
    }
  }
  int extent[6] = { 0, grid.Dims[0] - 1, 0, grid.Dims[1] - 1, 0, grid.Dims[2] - 1 };
  double origin[3], spacing[3];
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = grid.Center(a, 0);
    spacing[a] = grid.Spacing(a);
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 1);

  vtkInformation* packedInfo = outputVector->GetInformationObject(1);
  int packedExtent[6] = { 0, grid.NU() - 1, 0, grid.NV() - 1, 0,
    static_cast<int>(grid.WordsPerColumn()) - 1 };
  const double unit[3] = { 1, 1, 1 }, zero[3] = { 0, 0, 0 };
  packedInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), packedExtent, 6);
  packedInfo->Set(vtkDataObject::ORIGIN(), zero, 3);
  packedInfo->Set(vtkDataObject::SPACING(), unit, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(packedInfo, VTK_UNSIGNED_INT, 1);
  return 1;
}

namespace
{
bool AllFinite(vtkPoints* points)
{
  std::atomic<bool> finite(true);
  auto range = vtk::DataArrayValueRange(points->GetData());
  vtkSMPTools::For(0, range.size(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end && finite; ++i)
    {
      if (!std::isfinite(static_cast<double>(range[i])))
      {
        finite = false;
      }
    }
  });
  return finite;
}
}

int vtkSlicemapVoxelizerBase::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const double start = vtkTimerLog::GetUniversalTime();
  this->Stages.clear();
  this->ExcludedSeconds = 0.0;
  this->NumberOfTriangles = 0;
  this->NumberOfOccupiedVoxels = 0;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkImageData* packedOutput = vtkImageData::GetData(outputVector, 1);
  output->Initialize();
  packedOutput->Initialize();
  if (!input)
  {
    vtkErrorMacro("The input is not a vtkPolyData.");
    return 0;
  }

  // Refuse bad input before allocating anything.
  vtkPoints* points = input->GetPoints();
  if (points && points->GetNumberOfPoints() > 0 && !AllFinite(points))
  {
    vtkErrorMacro("The input has NaN or infinite point coordinates.");
    return 0;
  }
  vtkSlicemapGrid grid;
  std::string error;
  if (!this->ResolveGrid(input, grid, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const double voxels = static_cast<double>(grid.Dims[0]) * grid.Dims[1] * grid.Dims[2];
  if (voxels > static_cast<double>(std::numeric_limits<vtkIdType>::max()) ||
    std::max({ grid.Dims[0], grid.Dims[1], grid.Dims[2] }) >= std::numeric_limits<int>::max() / 2)
  {
    vtkErrorMacro("Dimensions (" << grid.Dims[0] << ", " << grid.Dims[1] << ", " << grid.Dims[2]
                                 << ") are too large to index.");
    return 0;
  }
  const double needed = static_cast<double>(this->GenerateOccupancy ? grid.NumberOfVoxels() : 0) +
    4.0 * grid.NumberOfPlaneWords();
  vtksys::SystemInformation system;
  system.RunMemoryCheck();
  double available = 1024.0 * 1024.0 * static_cast<double>(system.GetAvailablePhysicalMemory());
  if (!(available > 0.0))
  {
    available = 1024.0 * 1024.0 * static_cast<double>(system.GetTotalPhysicalMemory());
  }
  if (needed > available)
  {
    vtkErrorMacro("Dimensions (" << grid.Dims[0] << ", " << grid.Dims[1] << ", " << grid.Dims[2]
                                 << ") need " << needed / (1 << 20) << " MiB but only "
                                 << available / (1 << 20) << " MiB of memory are available.");
    return 0;
  }
  std::copy(grid.Bounds, grid.Bounds + 6, this->GridBounds);
  if (points && points->GetNumberOfPoints() > 0)
  {
    double inputBounds[6];
    points->GetBounds(inputBounds);
    for (int a = 0; a < 3; ++a)
    {
      if (inputBounds[2 * a] > grid.Bounds[2 * a + 1] || inputBounds[2 * a + 1] < grid.Bounds[2 * a])
      {
        vtkWarningMacro("The grid's bounds miss the input on " << "xyz"[a] << ": the input spans ["
                          << inputBounds[2 * a] << ", " << inputBounds[2 * a + 1]
                          << "], the grid [" << grid.Bounds[2 * a] << ", "
                          << grid.Bounds[2 * a + 1] << "]; the volume is empty.");
        break;
      }
    }
  }

  // Triangulate: triangles as they are, other polygons and strips through
  // vtkTriangleFilter; lines and vertices are not surfaces.
  if (input->GetNumberOfLines() > 0 || input->GetNumberOfVerts() > 0)
  {
    vtkWarningMacro("Ignoring " << input->GetNumberOfLines() << " lines and "
                                << input->GetNumberOfVerts() << " vertices: only polygons and "
                                << "strips are voxelized.");
  }
  vtkSmartPointer<vtkPolyData> surface = input;
  bool onlyTriangles = input->GetNumberOfStrips() == 0;
  if (onlyTriangles && input->GetPolys())
  {
    vtkCellArray* polys = input->GetPolys();
    const vtkIdType numCells = polys->GetNumberOfCells();
    onlyTriangles = polys->GetNumberOfConnectivityIds() == 3 * numCells;
    for (vtkIdType c = 0; onlyTriangles && c < numCells; ++c)
    {
      onlyTriangles = polys->GetCellSize(c) == 3;
    }
  }
  if (!onlyTriangles)
  {
    vtkNew<vtkPolyData> shallow;
    shallow->SetPoints(input->GetPoints());
    shallow->SetPolys(input->GetPolys());
    shallow->SetStrips(input->GetStrips());
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(shallow);
    triangulate->PassLinesOff();
    triangulate->PassVertsOff();
    triangulate->Update();
    surface = triangulate->GetOutput();
  }
  std::vector<vtkIdType> triangles;
  const vtkIdType numPoints = surface->GetNumberOfPoints();
  if (vtkCellArray* polys = surface->GetPolys())
  {
    triangles.reserve(3 * polys->GetNumberOfCells());
    auto iter = vtk::TakeSmartPointer(polys->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
    {
      vtkIdType npts;
      const vtkIdType* ids;
      iter->GetCurrentCell(npts, ids);
      if (npts != 3)
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        if (ids[k] < 0 || ids[k] >= numPoints)
        {
          vtkErrorMacro("Cell " << iter->GetCurrentCellId() << " refers to point " << ids[k]
                                << " but the input has " << numPoints << " points.");
          return 0;
        }
        triangles.push_back(ids[k]);
      }
    }
  }
  this->NumberOfTriangles = static_cast<vtkIdType>(triangles.size() / 3);
  this->AddStage("triangulate", vtkTimerLog::GetUniversalTime() - start);
  this->UpdateProgress(0.1);

  // The packed planes: kept as output 1 when asked for.
  vtkNew<vtkUnsignedIntArray> planes;
  planes->SetName("Slicemap");
  planes->SetNumberOfValues(grid.NumberOfPlaneWords());
  uint32_t* words = reinterpret_cast<uint32_t*>(planes->GetPointer(0));
  std::fill(words, words + grid.NumberOfPlaneWords(), 0u);
  if (this->NumberOfTriangles == 0)
  {
    vtkWarningMacro("The input has no polygons or strips: the volume is empty.");
  }
  else if (!this->ComputeSlicemap(surface->GetPoints(), triangles, grid, words))
  {
    return 0;
  }
  grid.ClearPadding(words);
  this->UpdateProgress(0.8);

  const double unpackStart = vtkTimerLog::GetUniversalTime();
  const vtkIdType numWords = grid.NumberOfPlaneWords();
  {
    std::atomic<vtkIdType> occupied(0);
    vtkSMPTools::For(0, numWords, [&](vtkIdType begin, vtkIdType end) {
      vtkIdType count = 0;
      for (vtkIdType i = begin; i < end; ++i)
      {
        count += __builtin_popcount(words[i]);
      }
      occupied += count;
    });
    this->NumberOfOccupiedVoxels = occupied;
  }
  int extent[6] = { 0, grid.Dims[0] - 1, 0, grid.Dims[1] - 1, 0, grid.Dims[2] - 1 };
  double origin[3], spacing[3];
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = grid.Center(a, 0);
    spacing[a] = grid.Spacing(a);
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  output->SetExtent(extent);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
  if (this->GenerateOccupancy)
  {
    vtkNew<vtkUnsignedCharArray> occupancy;
    occupancy->SetName("Occupancy");
    occupancy->SetNumberOfValues(grid.NumberOfVoxels());
    grid.Unpack(words, occupancy->GetPointer(0));
    output->GetPointData()->SetScalars(occupancy);
  }
  if (this->GeneratePackedSlicemap)
  {
    packedOutput->SetExtent(0, grid.NU() - 1, 0, grid.NV() - 1, 0,
      static_cast<int>(grid.WordsPerColumn()) - 1);
    packedOutput->GetPointData()->SetScalars(planes);
    vtkNew<vtkIntArray> axis;
    axis->SetName("SlicingAxis");
    axis->InsertNextValue(grid.Axis);
    packedOutput->GetFieldData()->AddArray(axis);
  }
  const double end = vtkTimerLog::GetUniversalTime();
  this->AddStage("unpack", end - unpackStart);
  this->AddStage("voxelize", end - start - this->ExcludedSeconds);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSlicemapVoxelizerBase::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: (" << this->Dimensions[0] << ", " << this->Dimensions[1] << ", "
     << this->Dimensions[2] << ")\n";
  os << indent << "ModelBounds: (" << this->ModelBounds[0] << ", " << this->ModelBounds[1] << ", "
     << this->ModelBounds[2] << ", " << this->ModelBounds[3] << ", " << this->ModelBounds[4]
     << ", " << this->ModelBounds[5] << ")\n";
  os << indent << "Mode: " << this->GetModeAsString() << "\n";
  os << indent << "SlicingAxis: " << this->SlicingAxis << "\n";
  os << indent << "GenerateOccupancy: " << this->GenerateOccupancy << "\n";
  os << indent << "GeneratePackedSlicemap: " << this->GeneratePackedSlicemap << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
  os << indent << "NumberOfOccupiedVoxels: " << this->NumberOfOccupiedVoxels << "\n";
  for (const auto& stage : this->Stages)
  {
    os << indent << "Stage " << stage.first << ": " << stage.second << " s\n";
  }
}
