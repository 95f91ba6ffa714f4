#include "vtkSlicemapVoxelizerBase.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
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
#include "vtkSlicemapComponents.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapTileSink.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"

#include <vtksys/SystemInformation.hxx>

#include <algorithm>
#include <array>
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
  this->BoundsPadding = 1.0;
  this->Mode = SURFACE;
  this->FillRule = PARITY;
  this->SlicingAxis = 2;
  this->GenerateOccupancy = 1;
  this->GeneratePackedSlicemap = 0;
  this->FuseAxes = 0;
  this->CheckClosed = 1;
  this->GridType = UNIFORM_GRID;
  this->GenerateAdaptiveGrid = 1;
  this->SetNumberOfOutputPorts(3);
}

vtkSlicemapVoxelizerBase::~vtkSlicemapVoxelizerBase() = default;

int vtkSlicemapVoxelizerBase::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkSlicemapVoxelizerBase::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 2)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkStructuredGrid");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

vtkStructuredGrid* vtkSlicemapVoxelizerBase::GetAdaptiveOutput()
{
  return vtkStructuredGrid::SafeDownCast(this->GetOutputDataObject(2));
}

const char* vtkSlicemapVoxelizerBase::GetGridTypeAsString()
{
  return this->GridType == ADAPTIVE_GRID ? "Adaptive" : "Uniform";
}

void vtkSlicemapVoxelizerBase::SetColumnRanges(vtkDataArray* nearDepths, vtkDataArray* farDepths)
{
  if (nearDepths == this->ColumnNear && farDepths == this->ColumnFar)
  {
    return;
  }
  this->ColumnNear = nearDepths;
  this->ColumnFar = farDepths;
  this->Modified();
}

vtkImageData* vtkSlicemapVoxelizerBase::GetPackedOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(1));
}

const char* vtkSlicemapVoxelizerBase::GetFillRuleAsString()
{
  return this->FillRule == NONZERO ? "NonZero" : "Parity";
}

const char* vtkSlicemapVoxelizerBase::GetModeAsString()
{
  return this->Mode == SOLID ? "Solid" : (this->Mode == CONSERVATIVE ? "Conservative" : "Surface");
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
  for (auto& stage : this->Stages)
  {
    if (stage.first == name)
    {
      stage.second += seconds;
      if (excludeFromTotal)
      {
        this->ExcludedSeconds += seconds;
      }
      return;
    }
  }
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
  bool userBounds = false;
  if (!this->CheckGridOptions(userBounds, error))
  {
    return false;
  }
  if (userBounds)
  {
    std::copy(this->ModelBounds, this->ModelBounds + 6, grid.Bounds);
    return true;
  }
  return this->PadInputBounds(input, grid, error);
}

bool vtkSlicemapVoxelizerBase::CheckGridOptions(bool& userBounds, std::string& error) const
{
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
  userBounds = validAxes == 3;
  return true;
}

bool vtkSlicemapVoxelizerBase::PadInputBounds(
  vtkPolyData* input, vtkSlicemapGrid& grid, std::string& error) const
{
  double bounds[6] = { 0, 1, 0, 1, 0, 1 };
  if (input && input->GetNumberOfPoints() > 0)
  {
    input->GetPoints()->GetBounds(bounds);
  }
  // BoundsPadding voxels on each side; flat axes borrow the largest voxel size
  double spacing[3];
  double largest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double extent = bounds[2 * a + 1] - bounds[2 * a];
    const int n = grid.Dims[a];
    const double usable = n - 2.0 * this->BoundsPadding;
    spacing[a] = usable >= 1.0 ? extent / usable : 2.0 * extent / n;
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
  int extent[6];
  double origin[3], spacing[3];
  grid.GetImageGeometry(extent, origin, spacing);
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

  vtkInformation* adaptiveInfo = outputVector->GetInformationObject(2);
  adaptiveInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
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

// `input` itself when it holds only triangles; otherwise its polygons and
// strips through vtkTriangleFilter (lines and vertices dropped).
vtkSmartPointer<vtkPolyData> Triangulated(vtkPolyData* input)
{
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
  if (onlyTriangles)
  {
    return input;
  }
  vtkNew<vtkPolyData> shallow;
  shallow->SetPoints(input->GetPoints());
  shallow->SetPolys(input->GetPolys());
  shallow->SetStrips(input->GetStrips());
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(shallow);
  triangulate->PassLinesOff();
  triangulate->PassVertsOff();
  triangulate->Update();
  return triangulate->GetOutput();
}

// A field-data array of per-column depths.
void DepthArray(const char* name, const std::vector<double>& depths, vtkDoubleArray* array)
{
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(depths.size()));
  std::copy(depths.begin(), depths.end(), array->GetPointer(0));
}
}

int vtkSlicemapVoxelizerBase::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const double start = vtkTimerLog::GetUniversalTime();
  this->ResetStatistics();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkImageData::GetData(outputVector, 0)->Initialize();
  vtkImageData::GetData(outputVector, 1)->Initialize();
  if (vtkStructuredGrid* adaptiveOutput = vtkStructuredGrid::GetData(outputVector, 2))
  {
    adaptiveOutput->Initialize();
  }
  if (!input)
  {
    vtkErrorMacro("The input is not a vtkPolyData.");
    return 0;
  }
  vtkSlicemapGrid grid;
  vtkSmartPointer<vtkPolyData> surface;
  std::vector<vtkIdType> triangles;
  if (!this->ValidateInput(input, grid) || !this->ExtractTriangles(input, surface, triangles))
  {
    return 0;
  }
  this->NumberOfTriangles = static_cast<vtkIdType>(triangles.size() / 3);
  this->AddStage("triangulate", vtkTimerLog::GetUniversalTime() - start);
  if (this->Mode == SOLID && (this->CheckClosed || this->FillRule == NONZERO) &&
    this->NumberOfTriangles > 0)
  {
    const double checkStart = vtkTimerLog::GetUniversalTime();
    std::vector<vtkIdType> canonical;
    this->CheckClosedSurface(surface->GetPoints(), triangles, canonical);
    if (this->FillRule == NONZERO)
    {
      // parity ignores orientation: its check stays the open-edge count
      this->CheckOrientation(surface->GetPoints(), triangles, canonical);
    }
    this->AddStage("check", vtkTimerLog::GetUniversalTime() - checkStart);
  }
  this->UpdateProgress(0.1);
  if (this->NumberOfTriangles == 0)
  {
    vtkWarningMacro("The input has no polygons or strips: the volume is empty.");
  }
  if (this->TileSink)
  {
    if (!this->StreamTiles(surface->GetPoints(), triangles, grid, outputVector))
    {
      return 0;
    }
    this->AddStage("voxelize", vtkTimerLog::GetUniversalTime() - start - this->ExcludedSeconds);
    this->UpdateProgress(1.0);
    return 1;
  }

  // The packed planes: kept as output 1 when asked for.
  vtkNew<vtkUnsignedIntArray> planes;
  planes->SetName("Slicemap");
  planes->SetNumberOfValues(grid.NumberOfPlaneWords());
  uint32_t* words = reinterpret_cast<uint32_t*>(planes->GetPointer(0));
  std::fill(words, words + grid.NumberOfPlaneWords(), 0u);
  std::vector<double> nearDepths, farDepths;
  if (!this->ComputePlanes(surface->GetPoints(), triangles, grid, words, nearDepths, farDepths))
  {
    return 0;
  }
  grid.ClearPadding(words);
  this->UpdateProgress(0.8);

  const double unpackStart = vtkTimerLog::GetUniversalTime();
  this->ComputeStatistics(grid, words, nearDepths, farDepths);
  this->FillOutputs(grid, planes, nearDepths, farDepths, outputVector);
  const double end = vtkTimerLog::GetUniversalTime();
  this->AddStage("unpack", end - unpackStart);
  this->AddStage("voxelize", end - start - this->ExcludedSeconds);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSlicemapVoxelizerBase::ResetStatistics()
{
  this->Stages.clear();
  this->ExcludedSeconds = 0.0;
  this->NumberOfTriangles = 0;
  this->NumberOfOccupiedVoxels = 0;
  this->SolidVolume = -1.0;
  this->NumberOfOpenEdges = this->NumberOfNonManifoldEdges = -1;
  this->NumberOfComponents = this->NumberOfInconsistentComponents = -1;
  this->NumberOfInwardComponents = this->NumberOfReversedComponents = -1;
}

bool vtkSlicemapVoxelizerBase::ValidateInput(vtkPolyData* input, vtkSlicemapGrid& grid)
{
  // Refuse bad input before allocating anything.
  vtkPoints* points = input->GetPoints();
  if (points && points->GetNumberOfPoints() > 0 && !AllFinite(points))
  {
    vtkErrorMacro("The input has NaN or infinite point coordinates.");
    return false;
  }
  std::string error;
  if (!this->ResolveGrid(input, grid, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  if (this->GridType == ADAPTIVE_GRID && this->TileSink)
  {
    vtkErrorMacro("Tiles (a TileSink, such as a .vdb writer's) need the uniform grid: the "
                  "adaptive grid's voxels are not boxes of one grid.");
    return false;
  }
  if (this->GridType == ADAPTIVE_GRID && !this->ValidateAdaptiveOptions(grid))
  {
    return false;
  }
  if (!this->ValidateGridSize(grid))
  {
    return false;
  }
  std::copy(grid.Bounds, grid.Bounds + 6, this->GridBounds);
  if (points && points->GetNumberOfPoints() > 0)
  {
    this->WarnIfGridMissesInput(points, grid);
  }
  return true;
}

bool vtkSlicemapVoxelizerBase::ValidateAdaptiveOptions(const vtkSlicemapGrid& grid)
{
  if (this->Mode == CONSERVATIVE || this->FuseAxes)
  {
    vtkErrorMacro("The adaptive grid supports surface and solid mode on one slicing axis; "
      << (this->FuseAxes ? "FuseAxes" : "conservative mode") << " needs the uniform grid.");
    return false;
  }
  if ((this->ColumnNear == nullptr) != (this->ColumnFar == nullptr))
  {
    vtkErrorMacro("SetColumnRanges needs both the near and the far depths.");
    return false;
  }
  if (!this->ColumnNear)
  {
    return true;
  }
  const vtkIdType numColumns = static_cast<vtkIdType>(grid.NU()) * grid.NV();
  if (this->ColumnNear->GetNumberOfTuples() != numColumns ||
    this->ColumnFar->GetNumberOfTuples() != numColumns ||
    this->ColumnNear->GetNumberOfComponents() != 1 || this->ColumnFar->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The column ranges must have one value per column ("
      << grid.NU() << " x " << grid.NV() << " = " << numColumns << "), got "
      << this->ColumnNear->GetNumberOfTuples() << " and " << this->ColumnFar->GetNumberOfTuples()
      << ".");
    return false;
  }
  for (vtkIdType c = 0; c < numColumns; ++c)
  {
    const double n = this->ColumnNear->GetTuple1(c), f = this->ColumnFar->GetTuple1(c);
    if (!std::isfinite(n) || !std::isfinite(f) || n > f)
    {
      vtkErrorMacro("Column range " << c << " is [" << n << ", " << f
                                    << "]: ranges must be finite with near <= far.");
      return false;
    }
  }
  return true;
}

bool vtkSlicemapVoxelizerBase::ValidateGridSize(const vtkSlicemapGrid& grid)
{
  const double voxels = static_cast<double>(grid.Dims[0]) * grid.Dims[1] * grid.Dims[2];
  if (voxels > static_cast<double>(std::numeric_limits<vtkIdType>::max()) ||
    std::max({ grid.Dims[0], grid.Dims[1], grid.Dims[2] }) >= std::numeric_limits<int>::max() / 2)
  {
    vtkErrorMacro("Dimensions (" << grid.Dims[0] << ", " << grid.Dims[1] << ", " << grid.Dims[2]
                                 << ") are too large to index.");
    return false;
  }
  // What the chosen output holds at once: the dense volume and the packed
  // slicemap, or (into a sink) the packed words of the tiles in flight.
  const double mib = 1024.0 * 1024.0;
  const double fused =
    this->FuseAxes ? 2.0 * grid.NumberOfVoxels() + 4.0 * grid.NumberOfPlaneWords() + 128.0 : 0.0;
  std::ostringstream what;
  double needed = 0.0;
  if (this->TileSink)
  {
    const double tiles = this->TileBytesHeld(grid, this->TileSink->MaximumTileWords);
    needed = tiles + fused;
    what << "the tiles held at once (" << std::llround(tiles / mib)
         << " MiB: packed words and render targets)"
         << (this->FuseAxes ? " and the three axes' volumes" : "")
         << ", besides the sparse grid, which grows with the surface";
  }
  else
  {
    const double occupancy =
      static_cast<double>(this->GenerateOccupancy ? grid.NumberOfVoxels() : 0);
    const double adaptive = this->GridType == ADAPTIVE_GRID && this->GenerateAdaptiveGrid
      ? 12.0 * grid.NumberOfVoxels()
      : 0.0;
    needed = occupancy + 4.0 * grid.NumberOfPlaneWords() + fused + adaptive;
    what << "the dense volume (" << std::llround(occupancy / mib) << " MiB), the packed slicemap ("
         << std::llround(4.0 * grid.NumberOfPlaneWords() / mib) << " MiB)"
         << (this->FuseAxes ? ", the three axes' volumes" : "")
         << (adaptive > 0.0 ? ", the adaptive grid's points" : "")
         << "; a sparse output (.vdb) needs only a tile's";
  }
  vtksys::SystemInformation system;
  system.RunMemoryCheck();
  double available = mib * static_cast<double>(system.GetAvailablePhysicalMemory());
  if (!(available > 0.0))
  {
    available = mib * static_cast<double>(system.GetTotalPhysicalMemory());
  }
  if (needed > available)
  {
    vtkErrorMacro("Dimensions (" << grid.Dims[0] << ", " << grid.Dims[1] << ", " << grid.Dims[2]
                                 << ") need " << std::llround(needed / mib) << " MiB but only "
                                 << std::llround(available / mib)
                                 << " MiB of memory are available: " << what.str() << ".");
    return false;
  }
  return true;
}

void vtkSlicemapVoxelizerBase::WarnIfGridMissesInput(vtkPoints* points, const vtkSlicemapGrid& grid)
{
  double inputBounds[6];
  points->GetBounds(inputBounds);
  for (int a = 0; a < 3; ++a)
  {
    if (inputBounds[2 * a] > grid.Bounds[2 * a + 1] || inputBounds[2 * a + 1] < grid.Bounds[2 * a])
    {
      vtkWarningMacro("The grid's bounds miss the input on " << "xyz"[a] << ": the input spans ["
                        << inputBounds[2 * a] << ", " << inputBounds[2 * a + 1] << "], the grid ["
                        << grid.Bounds[2 * a] << ", " << grid.Bounds[2 * a + 1]
                        << "]; the volume is empty.");
      return;
    }
  }
}

bool vtkSlicemapVoxelizerBase::ExtractTriangles(
  vtkPolyData* input, vtkSmartPointer<vtkPolyData>& surface, std::vector<vtkIdType>& triangles)
{
  // Triangulate: triangles as they are, other polygons and strips through
  // vtkTriangleFilter; lines and vertices are not surfaces.
  if (input->GetNumberOfLines() > 0 || input->GetNumberOfVerts() > 0)
  {
    vtkWarningMacro("Ignoring " << input->GetNumberOfLines() << " lines and "
                                << input->GetNumberOfVerts() << " vertices: only polygons and "
                                << "strips are voxelized.");
  }
  surface = Triangulated(input);
  const vtkIdType numPoints = surface->GetNumberOfPoints();
  vtkCellArray* polys = surface->GetPolys();
  if (!polys)
  {
    return true;
  }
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
        return false;
      }
      triangles.push_back(ids[k]);
    }
  }
  return true;
}

bool vtkSlicemapVoxelizerBase::ComputePlanes(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, uint32_t* words,
  std::vector<double>& nearDepths, std::vector<double>& farDepths)
{
  const bool hasTriangles = !triangles.empty();
  if (this->GridType != ADAPTIVE_GRID)
  {
    return !hasTriangles || this->ComputeFusedSlicemap(points, triangles, grid, words);
  }
  const vtkIdType numColumns = static_cast<vtkIdType>(grid.NU()) * grid.NV();
  const double inf = std::numeric_limits<double>::infinity();
  nearDepths.assign(numColumns, inf);
  farDepths.assign(numColumns, -inf);
  const bool given = this->ColumnNear != nullptr;
  if (given)
  {
    for (vtkIdType c = 0; c < numColumns; ++c)
    {
      nearDepths[c] = this->ColumnNear->GetTuple1(c);
      farDepths[c] = this->ColumnFar->GetTuple1(c);
    }
  }
  if (hasTriangles &&
    !this->ComputeAdaptiveSlicemap(
      points, triangles, grid, !given, nearDepths.data(), farDepths.data(), words))
  {
    return false;
  }
  // columns no triangle crosses span the grid
  const double lower = grid.Bounds[2 * grid.Axis], upper = grid.Bounds[2 * grid.Axis + 1];
  for (vtkIdType c = 0; c < numColumns; ++c)
  {
    if (!(nearDepths[c] <= farDepths[c]))
    {
      nearDepths[c] = lower;
      farDepths[c] = upper;
    }
  }
  return true;
}

void vtkSlicemapVoxelizerBase::ComputeStatistics(const vtkSlicemapGrid& grid,
  const uint32_t* words, const std::vector<double>& nearDepths,
  const std::vector<double>& farDepths)
{
  std::atomic<vtkIdType> occupied(0);
  vtkSMPTools::For(0, grid.NumberOfPlaneWords(), [&](vtkIdType begin, vtkIdType end) {
    vtkIdType count = 0;
    for (vtkIdType i = begin; i < end; ++i)
    {
      count += __builtin_popcount(words[i]);
    }
    occupied += count;
  });
  this->NumberOfOccupiedVoxels = occupied;
  if (this->Mode != SOLID)
  {
    return;
  }
  const double area = grid.Spacing(grid.AxisU()) * grid.Spacing(grid.AxisV());
  if (this->GridType != ADAPTIVE_GRID)
  {
    this->SolidVolume = area * grid.Spacing(grid.Axis) * this->NumberOfOccupiedVoxels;
    return;
  }
  // each column: its solid slices times its own slice thickness
  const vtkIdType numColumns = static_cast<vtkIdType>(grid.NU()) * grid.NV();
  const vtkIdType wordsPerColumn = grid.WordsPerColumn();
  double sum = 0.0;
  for (vtkIdType c = 0; c < numColumns; ++c)
  {
    vtkIdType count = 0;
    for (vtkIdType w = 0; w < wordsPerColumn; ++w)
    {
      count += __builtin_popcount(words[w * numColumns + c]);
    }
    sum += count * (farDepths[c] - nearDepths[c]);
  }
  this->SolidVolume = area * sum / grid.NS();
}

void vtkSlicemapVoxelizerBase::SetOutputGeometry(
  const vtkSlicemapGrid& grid, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  int extent[6];
  double origin[3], spacing[3];
  grid.GetImageGeometry(extent, origin, spacing);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  output->SetExtent(extent);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
}

void vtkSlicemapVoxelizerBase::FillOutputs(const vtkSlicemapGrid& grid,
  vtkUnsignedIntArray* planes, const std::vector<double>& nearDepths,
  const std::vector<double>& farDepths, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkImageData* packedOutput = vtkImageData::GetData(outputVector, 1);
  vtkStructuredGrid* adaptiveOutput = vtkStructuredGrid::GetData(outputVector, 2);
  this->SetOutputGeometry(grid, outputVector);
  if (this->GenerateOccupancy)
  {
    vtkNew<vtkUnsignedCharArray> occupancy;
    occupancy->SetName("Occupancy");
    occupancy->SetNumberOfValues(grid.NumberOfVoxels());
    grid.Unpack(reinterpret_cast<const uint32_t*>(planes->GetPointer(0)), occupancy->GetPointer(0));
    output->GetPointData()->SetScalars(occupancy);
  }
  const bool adaptive = this->GridType == ADAPTIVE_GRID;
  vtkNew<vtkDoubleArray> nearArray, farArray;
  if (adaptive)
  {
    DepthArray("ColumnNear", nearDepths, nearArray);
    DepthArray("ColumnFar", farDepths, farArray);
    output->GetFieldData()->AddArray(nearArray);
    output->GetFieldData()->AddArray(farArray);
    if (this->GenerateAdaptiveGrid && adaptiveOutput)
    {
      this->BuildAdaptiveGrid(
        grid, nearDepths, farDepths, output->GetPointData()->GetScalars(), adaptiveOutput);
      adaptiveOutput->GetFieldData()->AddArray(nearArray);
      adaptiveOutput->GetFieldData()->AddArray(farArray);
    }
  }
  if (this->GeneratePackedSlicemap)
  {
    packedOutput->SetExtent(
      0, grid.NU() - 1, 0, grid.NV() - 1, 0, static_cast<int>(grid.WordsPerColumn()) - 1);
    packedOutput->GetPointData()->SetScalars(planes);
    vtkNew<vtkIntArray> axis;
    axis->SetName("SlicingAxis");
    axis->InsertNextValue(grid.Axis);
    packedOutput->GetFieldData()->AddArray(axis);
    if (adaptive)
    {
      packedOutput->GetFieldData()->AddArray(nearArray);
      packedOutput->GetFieldData()->AddArray(farArray);
    }
  }
}

namespace
{
// Passes a backend's tiles on to the user's sink, counting their set bits and
// the seconds the sink takes.
class CountingSink : public vtkSlicemapTileSink
{
public:
  CountingSink(vtkSlicemapTileSink* target, vtkIdType wordsPerColumn)
    : Target(target)
    , WordsPerColumn(wordsPerColumn)
  {
    this->MaximumTileWords = target->MaximumTileWords;
  }
  bool BeginGrid(const vtkSlicemapGrid& grid, std::string& error) override
  {
    return this->Target->BeginGrid(grid, error);
  }
  bool AddTile(
    int u0, int v0, int width, int height, const uint32_t* words, std::string& error) override
  {
    const vtkIdType count = this->WordsPerColumn * width * height;
    std::atomic<vtkIdType> occupied(0);
    vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
      vtkIdType bits = 0;
      for (vtkIdType i = begin; i < end; ++i)
      {
        bits += __builtin_popcount(words[i]);
      }
      occupied += bits;
    });
    this->Occupied += occupied;
    const double t0 = vtkTimerLog::GetUniversalTime();
    const bool ok = this->Target->AddTile(u0, v0, width, height, words, error);
    this->Seconds += vtkTimerLog::GetUniversalTime() - t0;
    return ok;
  }
  vtkSlicemapTileSink* Target;
  vtkIdType WordsPerColumn;
  vtkIdType Occupied = 0;
  double Seconds = 0.0;
};
}

void vtkSlicemapVoxelizerBase::SetTileSink(vtkSlicemapTileSink* sink)
{
  if (this->TileSink != sink)
  {
    this->TileSink = sink;
    this->Modified();
  }
}

bool vtkSlicemapVoxelizerBase::StreamTiles(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid,
  vtkInformationVector* outputVector)
{
  this->SetOutputGeometry(grid, outputVector);
  CountingSink counter(this->TileSink, grid.WordsPerColumn());
  std::string error;
  if (!counter.BeginGrid(grid, error))
  {
    vtkErrorMacro("The tile sink refused the grid: " << error);
    return false;
  }
  // no triangles, no tiles: every column is empty
  if (!triangles.empty() && !this->ComputeSlicemapTiles(points, triangles, grid, &counter))
  {
    return false;
  }
  this->AddStage("tiles", counter.Seconds);
  this->NumberOfOccupiedVoxels = counter.Occupied;
  if (this->Mode == SOLID)
  {
    this->SolidVolume =
      grid.Spacing(0) * grid.Spacing(1) * grid.Spacing(2) * this->NumberOfOccupiedVoxels;
  }
  return true;
}

bool vtkSlicemapVoxelizerBase::ComputeSlicemapTiles(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, vtkSlicemapTileSink* sink)
{
  std::vector<uint32_t> planes(grid.NumberOfPlaneWords(), 0u);
  if (!this->ComputeFusedSlicemap(points, triangles, grid, planes.data()))
  {
    return false;
  }
  grid.ClearPadding(planes.data());
  std::string error;
  if (!sink->AddTile(0, 0, grid.NU(), grid.NV(), planes.data(), error))
  {
    vtkErrorMacro("The tile sink failed: " << error);
    return false;
  }
  return true;
}

double vtkSlicemapVoxelizerBase::TileBytesHeld(const vtkSlicemapGrid& grid, vtkIdType)
{
  return 4.0 * static_cast<double>(grid.NumberOfPlaneWords());
}

bool vtkSlicemapVoxelizerBase::ComputeFusedSlicemap(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, uint32_t* planes)
{
  if (!this->FuseAxes)
  {
    return this->ComputeSlicemap(points, triangles, grid, planes);
  }
  // Votes per voxel, x fastest; one axis's slicemap at a time.
  const vtkIdType numVoxels = grid.NumberOfVoxels();
  std::vector<unsigned char> votes(numVoxels, 0), one(numVoxels);
  for (int axis = 0; axis < 3; ++axis)
  {
    vtkSlicemapGrid axisGrid = grid;
    axisGrid.Axis = axis;
    std::vector<uint32_t> axisPlanes(axisGrid.NumberOfPlaneWords(), 0u);
    if (!this->ComputeSlicemap(points, triangles, axisGrid, axisPlanes.data()))
    {
      return false;
    }
    const double t0 = vtkTimerLog::GetUniversalTime();
    axisGrid.ClearPadding(axisPlanes.data());
    axisGrid.Unpack(axisPlanes.data(), one.data());
    vtkSMPTools::For(0, numVoxels, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        votes[i] += one[i];
      }
    });
    this->AddStage("fuse", vtkTimerLog::GetUniversalTime() - t0);
  }
  const double t0 = vtkTimerLog::GetUniversalTime();
  const unsigned char needed = this->Mode == SOLID ? 2 : 1;
  vtkSMPTools::For(0, numVoxels, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      votes[i] = votes[i] >= needed ? 1 : 0;
    }
  });
  grid.Pack(votes.data(), planes);
  this->AddStage("fuse", vtkTimerLog::GetUniversalTime() - t0);
  return true;
}

namespace
{
// Edges shared by an odd number of triangles (open) and by more than two
// (non-manifold), point ids mapped through `canonical` when given. Linear:
// edges are bucketed by their lower point id, each (small) bucket sorted.
void CountBadEdges(const std::vector<vtkIdType>& triangles, const std::vector<vtkIdType>* canonical,
  vtkIdType numPoints, vtkIdType& open, vtkIdType& nonManifold)
{
  const size_t numTriangles = triangles.size() / 3;
  auto edgeOf = [&](size_t t, int k, vtkIdType& lo, vtkIdType& hi) {
    vtkIdType ids[3] = { triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2] };
    if (canonical)
    {
      for (vtkIdType& id : ids)
      {
        id = (*canonical)[id];
      }
    }
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[2] == ids[0])
    {
      return false; // a collapsed triangle bounds nothing
    }
    lo = std::min(ids[k], ids[(k + 1) % 3]);
    hi = std::max(ids[k], ids[(k + 1) % 3]);
    return true;
  };
  std::vector<vtkIdType> offsets(numPoints + 1, 0);
  for (size_t t = 0; t < numTriangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      vtkIdType lo, hi;
      if (edgeOf(t, k, lo, hi))
      {
        ++offsets[lo + 1];
      }
    }
  }
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    offsets[p + 1] += offsets[p];
  }
  std::vector<vtkIdType> others(offsets[numPoints]);
  std::vector<vtkIdType> cursor(offsets.begin(), offsets.end() - 1);
  for (size_t t = 0; t < numTriangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      vtkIdType lo, hi;
      if (edgeOf(t, k, lo, hi))
      {
        others[cursor[lo]++] = hi;
      }
    }
  }
  std::atomic<vtkIdType> openCount(0), nonManifoldCount(0);
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    vtkIdType localOpen = 0, localNonManifold = 0;
    for (vtkIdType p = begin; p < end; ++p)
    {
      auto first = others.begin() + offsets[p], last = others.begin() + offsets[p + 1];
      std::sort(first, last);
      while (first != last)
      {
        auto run = std::upper_bound(first, last, *first);
        const auto count = run - first;
        localOpen += count % 2;
        localNonManifold += count > 2;
        first = run;
      }
    }
    openCount += localOpen;
    nonManifoldCount += localNonManifold;
  });
  open = openCount;
  nonManifold = nonManifoldCount;
}
}

void vtkSlicemapVoxelizerBase::CheckClosedSurface(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, std::vector<vtkIdType>& canonical)
{
  vtkIdType open = 0, nonManifold = 0;
  // Most meshes share their points: closed by point ids is closed, no welding.
  const vtkIdType numPoints = points->GetNumberOfPoints();
  canonical.clear();
  CountBadEdges(triangles, nullptr, numPoints, open, nonManifold);
  if (open > 0 || nonManifold > 0)
  {
    // Weld by exact coordinates: readers and sources often duplicate points
    // along seams and face borders (vtkCubeSource), which closes nothing.
    canonical = vtkSlicemapComponents::WeldedIds(points);
    CountBadEdges(triangles, &canonical, numPoints, open, nonManifold);
  }
  this->NumberOfOpenEdges = open;
  this->NumberOfNonManifoldEdges = nonManifold;
  if (this->CheckClosed && (open > 0 || nonManifold > 0))
  {
    vtkWarningMacro("The input is not a closed manifold surface: "
      << open << " open edges (shared by an odd number of triangles) and " << nonManifold
      << " non-manifold edges (more than two triangles). Solid parity is undefined where "
         "columns pass through holes; FuseAxes (2-of-3 vote) is the robust option.");
  }
}

vtkIdType vtkSlicemapVoxelizerBase::CountOpenEdges(vtkPolyData* input)
{
  if (!input || !input->GetPoints() || input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    return -1;
  }
  vtkSmartPointer<vtkPolyData> surface = Triangulated(input);
  std::vector<vtkIdType> triangles;
  const vtkIdType numPoints = surface->GetNumberOfPoints();
  auto iter = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* ids;
    iter->GetCurrentCell(npts, ids);
    if (npts == 3 && std::all_of(ids, ids + 3, [numPoints](vtkIdType id) {
          return id >= 0 && id < numPoints;
        }))
    {
      triangles.insert(triangles.end(), ids, ids + 3);
    }
  }
  if (triangles.empty())
  {
    return -1;
  }
  vtkIdType open = 0, nonManifold = 0;
  CountBadEdges(triangles, nullptr, numPoints, open, nonManifold);
  if (open > 0)
  {
    const std::vector<vtkIdType> canonical = vtkSlicemapComponents::WeldedIds(surface->GetPoints());
    CountBadEdges(triangles, &canonical, numPoints, open, nonManifold);
  }
  return open;
}

void vtkSlicemapVoxelizerBase::CheckOrientation(
  vtkPoints* points, std::vector<vtkIdType>& triangles, const std::vector<vtkIdType>& canonical)
{
  const bool nonZero = this->FillRule == NONZERO;
  const vtkSlicemapComponents::Report report = vtkSlicemapComponents::Analyze(
    points, triangles, canonical.empty() ? nullptr : &canonical, nonZero);
  this->NumberOfComponents = report.Components;
  this->NumberOfInconsistentComponents = report.Inconsistent;
  this->NumberOfInwardComponents = report.Inward;
  this->NumberOfReversedComponents = report.Reversed;
  if (report.Inconsistent > 0)
  {
    vtkWarningMacro(<< report.Inconsistent << " of " << report.Components
                    << " components are inconsistently oriented (neighbouring triangles "
                       "disagree on which side is out): "
                    << (nonZero ? "their winding number, and the nonzero solid, are undefined"
                                : "parity ignores orientation")
                    << ".");
  }
  if (nonZero && report.Reversed > 0)
  {
    vtkWarningMacro(<< report.Reversed << " closed components face inward everywhere and do not "
                                          "lie inside the others: reversed, so they fill.");
  }
}

void vtkSlicemapVoxelizerBase::BuildAdaptiveGrid(const vtkSlicemapGrid& grid,
  const std::vector<double>& nearDepths, const std::vector<double>& farDepths,
  vtkDataArray* occupancy, vtkStructuredGrid* output)
{
  output->SetDimensions(grid.Dims);
  const int au = grid.AxisU(), av = grid.AxisV(), aa = grid.Axis;
  const int nu = grid.NU(), ns = grid.NS();
  const vtkIdType nx = grid.Dims[0], ny = grid.Dims[1];
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(grid.NumberOfVoxels());
  float* xyz = static_cast<float*>(points->GetVoidPointer(0));
  vtkSMPTools::For(0, grid.Dims[2], [&](vtkIdType kb, vtkIdType ke) {
    int index[3];
    double x[3];
    for (vtkIdType k = kb; k < ke; ++k)
    {
      index[2] = static_cast<int>(k);
      x[2] = grid.Center(2, k);
      for (int j = 0; j < grid.Dims[1]; ++j)
      {
        index[1] = j;
        x[1] = grid.Center(1, j);
        for (int i = 0; i < grid.Dims[0]; ++i)
        {
          index[0] = i;
          x[0] = grid.Center(0, i);
          const vtkIdType column = static_cast<vtkIdType>(index[av]) * nu + index[au];
          const double n = nearDepths[column];
          x[aa] = n + (index[aa] + 0.5) * (farDepths[column] - n) / ns;
          float* p = xyz + 3 * ((k * ny + j) * nx + i);
          p[0] = static_cast<float>(x[0]);
          p[1] = static_cast<float>(x[1]);
          p[2] = static_cast<float>(x[2]);
        }
      }
    }
  });
  output->SetPoints(points);
  if (occupancy)
  {
    output->GetPointData()->SetScalars(occupancy);
  }
}

void vtkSlicemapVoxelizerBase::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: (" << this->Dimensions[0] << ", " << this->Dimensions[1] << ", "
     << this->Dimensions[2] << ")\n";
  os << indent << "ModelBounds: (" << this->ModelBounds[0] << ", " << this->ModelBounds[1] << ", "
     << this->ModelBounds[2] << ", " << this->ModelBounds[3] << ", " << this->ModelBounds[4]
     << ", " << this->ModelBounds[5] << ")\n";
  os << indent << "BoundsPadding: " << this->BoundsPadding << "\n";
  os << indent << "TileSink: " << static_cast<void*>(this->TileSink) << "\n";
  os << indent << "Mode: " << this->GetModeAsString() << "\n";
  os << indent << "FillRule: " << this->GetFillRuleAsString() << "\n";
  os << indent << "SlicingAxis: " << this->SlicingAxis << "\n";
  os << indent << "GenerateOccupancy: " << this->GenerateOccupancy << "\n";
  os << indent << "GeneratePackedSlicemap: " << this->GeneratePackedSlicemap << "\n";
  os << indent << "FuseAxes: " << this->FuseAxes << "\n";
  os << indent << "CheckClosed: " << this->CheckClosed << "\n";
  os << indent << "GridType: " << this->GetGridTypeAsString() << "\n";
  os << indent << "GenerateAdaptiveGrid: " << this->GenerateAdaptiveGrid << "\n";
  os << indent << "ColumnNear: " << this->ColumnNear.Get() << "\n";
  os << indent << "ColumnFar: " << this->ColumnFar.Get() << "\n";
  os << indent << "NumberOfOpenEdges: " << this->NumberOfOpenEdges << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "NumberOfInconsistentComponents: " << this->NumberOfInconsistentComponents
     << "\n";
  os << indent << "NumberOfInwardComponents: " << this->NumberOfInwardComponents << "\n";
  os << indent << "NumberOfReversedComponents: " << this->NumberOfReversedComponents << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
  os << indent << "NumberOfOccupiedVoxels: " << this->NumberOfOccupiedVoxels << "\n";
  os << indent << "SolidVolume: " << this->SolidVolume << "\n";
  for (const auto& stage : this->Stages)
  {
    os << indent << "Stage " << stage.first << ": " << stage.second << " s\n";
  }
}
