// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapVoxelizerBase.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapBackend.h"
#include "vtkSlicemapBoundaryWinding.h"
#include "vtkSlicemapComponents.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapGridResolution.h"
#include "vtkSlicemapOccupancyAllocation.h"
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
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <tuple>

vtkSlicemapVoxelizerBase::vtkSlicemapVoxelizerBase()
{
  // (0, 0, 0): LongestDimension voxels along the longest side of the bounds
  this->Dimensions[0] = this->Dimensions[1] = this->Dimensions[2] = 0;
  this->LongestDimension = 256;
  // min >= max: use the input's bounds, grown so nothing touches the border
  for (int i = 0; i < 3; ++i)
  {
    this->ModelBounds[2 * i] = 0.0;
    this->ModelBounds[2 * i + 1] = -1.0;
  }
  this->BoundsPadding = 1.0;
  this->Mode = AUTO_MODE;
  this->FillRule = NONZERO;
  this->SlicingAxis = 2;
  this->GenerateOccupancy = 1;
  this->GeneratePackedSlicemap = 0;
  this->FuseAxes = 0;
  this->CheckClosed = 1;
  this->GridType = UNIFORM_GRID;
  this->GenerateAdaptiveGrid = 1;
  this->SetNumberOfOutputPorts(3);
}

vtkSlicemapVoxelizerBase::~vtkSlicemapVoxelizerBase()
{
  this->SetLabelArrayName(nullptr);
}

int vtkSlicemapVoxelizerBase::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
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

namespace
{
const char* FillRuleName(int fillRule)
{
  switch (fillRule)
  {
    case vtkSlicemapModes::NONZERO:
      return "NonZero";
    case vtkSlicemapModes::WINDING:
      return "Winding";
    default:
      return "Parity";
  }
}
}

const char* vtkSlicemapVoxelizerBase::GetFillRuleAsString()
{
  return FillRuleName(this->FillRule);
}

const char* vtkSlicemapVoxelizerBase::GetResolvedFillRuleAsString()
{
  return this->ResolvedFillRule < 0 ? "" : FillRuleName(this->ResolvedFillRule);
}

namespace
{
const char* ModeName(int mode)
{
  switch (mode)
  {
    case vtkSlicemapVoxelizerBase::SURFACE:
      return "Surface";
    case vtkSlicemapVoxelizerBase::SOLID:
      return "Solid";
    case vtkSlicemapVoxelizerBase::CONSERVATIVE:
      return "Conservative";
    case vtkSlicemapVoxelizerBase::AUTO_MODE:
      return "Auto";
    default:
      return "";
  }
}
}

const char* vtkSlicemapVoxelizerBase::GetModeAsString()
{
  return ModeName(this->Mode);
}

const char* vtkSlicemapVoxelizerBase::GetResolvedModeAsString()
{
  return ModeName(this->ResolvedMode);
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
  vtkSlicemapGridResolution::Options options;
  options.Dimensions = this->Dimensions;
  options.LongestDimension = this->LongestDimension;
  options.ModelBounds = this->ModelBounds;
  options.BoundsPadding = this->BoundsPadding;
  options.SlicingAxis = this->SlicingAxis;
  return vtkSlicemapGridResolution::Resolve(options, input, grid, error);
}

int vtkSlicemapVoxelizerBase::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkSlicemapGrid grid;
  std::string error;
  // Dimensions from LongestDimension: the whole extent depends on the input's
  // bounds, so the input is brought up to date first (a no-op when it is).
  int producerPort = 0;
  vtkAlgorithm* producer = this->GetNumberOfInputConnections(0) > 0
    ? this->GetInputAlgorithm(0, 0, producerPort)
    : nullptr;
  if (producer && this->Dimensions[0] == 0 && this->Dimensions[1] == 0 && this->Dimensions[2] == 0)
  {
    producer->GetExecutive()->Update(producerPort);
  }
  vtkSmartPointer<vtkPolyData> input =
    this->InputSurface(vtkDataObject::GetData(inputVector[0]), true);
  // With default bounds (and given Dimensions) the grid's origin and spacing
  // depend on the input's data; they are set again in RequestData.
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
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, this->AnnouncedScalarType(input), 1);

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
  // Pieces and sub-extents of output 0 (the executive translates pieces with
  // vtkExtentTranslator); the packed slicemap and the adaptive grid are whole.
  if (this->CanProduceSubExtent())
  {
    outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  }
  else
  {
    outInfo->Remove(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT());
  }
  return 1;
}

int vtkSlicemapVoxelizerBase::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every piece of the volume needs the whole scene (a column's parity counts
  // crossings anywhere below it): ask the input for all of it, not a piece.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo)
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

bool vtkSlicemapVoxelizerBase::CanProduceSubExtent() const
{
  // a tile sink takes the whole grid (see SetTileSink)
  return this->GridType == UNIFORM_GRID && !this->GeneratePackedSlicemap && !this->TileSink;
}

void vtkSlicemapVoxelizerBase::RequestedExtent(
  const vtkSlicemapGrid& grid, vtkInformationVector* outputVector, int extent[6]) const
{
  int whole[6];
  double origin[3], spacing[3];
  grid.GetImageGeometry(whole, origin, spacing);
  std::copy(whole, whole + 6, extent);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!this->CanProduceSubExtent() ||
    !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    return;
  }
  int requested[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
  for (int a = 0; a < 3; ++a)
  {
    // within the whole extent; an empty request stays empty
    extent[2 * a] = std::max(requested[2 * a], whole[2 * a]);
    extent[2 * a + 1] = std::min(requested[2 * a + 1], whole[2 * a + 1]);
  }
}

vtkStandardNewMacro(vtkSlicemapVoxelizerBase);

// What a backend reports during a run (see RunBackend): this filter's.
class vtkSlicemapVoxelizerBase::BackendHost : public vtkSlicemapBackend::Host
{
public:
  explicit BackendHost(vtkSlicemapVoxelizerBase* filter)
    : Filter(filter)
  {
  }
  bool ReportProgress(double done) override { return this->Filter->ReportProgress(done); }
  void AddStage(const char* name, double seconds, bool excludeFromTotal) override
  {
    this->Filter->AddStage(name, seconds, excludeFromTotal);
  }
  vtkObject* GetMessenger() override { return this->Filter; }

private:
  vtkSlicemapVoxelizerBase* Filter;
};

void vtkSlicemapVoxelizerBase::SetSlicemapBackend(vtkSlicemapBackend* backend)
{
  if (this->SlicemapBackend != backend)
  {
    this->SlicemapBackend = backend;
    this->Modified();
  }
}

vtkSlicemapBackend* vtkSlicemapVoxelizerBase::GetSlicemapBackend()
{
  return this->SlicemapBackend;
}

vtkMTimeType vtkSlicemapVoxelizerBase::GetMTime()
{
  const vtkMTimeType own = this->Superclass::GetMTime();
  return this->SlicemapBackend ? std::max(own, this->SlicemapBackend->GetMTime()) : own;
}

bool vtkSlicemapVoxelizerBase::RunBackend(const std::function<bool(vtkSlicemapBackend&)>& work)
{
  BackendHost host(this);
  vtkSlicemapBackend* backend = this->SlicemapBackend; // kept alive by this filter during the run
  // The mode this update resolved; before it is resolved (the memory check, before the
  // mesh is surveyed) Auto counts as solid, which may hold the most (the exact backend's
  // Side_of_triangle_mesh path holds the whole slicemap).
  const int mode = this->ResolvedMode == AUTO_MODE ? SOLID : this->ResolvedMode;
  const int fillRule = this->ResolvedFillRule < 0 ? this->FillRule : this->ResolvedFillRule;
  backend->BeginRun(&host, mode, fillRule, this->BoundaryWinding.get());
  const bool done = work(*backend);
  backend->EndRun();
  return done;
}

namespace
{
// Whether predicate(values[i], i) holds for every i in [0, n): blocks in
// parallel, each without an early exit, so that its loop vectorizes (these
// checks see every input once: 3.6M point ids for a 1.2M-triangle mesh).
template <typename Values, typename Predicate>
bool AllOf(Values values, vtkIdType n, const Predicate& predicate)
{
  std::atomic<bool> all(true);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      bool ok = true;
      for (vtkIdType i = begin; i < end; ++i)
      {
        ok &= predicate(values[i], i);
      }
      if (!ok)
      {
        all = false;
      }
    });
  return all;
}

// f(pointer, size) on the typed connectivity (which) or offsets array of `cells`.
template <typename F>
bool OnCellArray(vtkCellArray* cells, bool offsets, const F& f)
{
  if (cells->IsStorage64Bit())
  {
    vtkTypeInt64Array* a = offsets ? cells->GetOffsetsArray64() : cells->GetConnectivityArray64();
    return f(a->GetPointer(0), a->GetNumberOfValues());
  }
  vtkTypeInt32Array* a = offsets ? cells->GetOffsetsArray32() : cells->GetConnectivityArray32();
  return f(a->GetPointer(0), a->GetNumberOfValues());
}

bool AllFinite(vtkPoints* points)
{
  vtkDataArray* data = points->GetData();
  auto finite = [](auto x, vtkIdType)
  { return std::fabs(static_cast<double>(x)) <= std::numeric_limits<double>::max(); };
  const vtkIdType n = data->GetNumberOfValues();
  if (auto* floats = vtkFloatArray::SafeDownCast(data))
  {
    return AllOf(floats->GetPointer(0), n, finite);
  }
  if (auto* doubles = vtkDoubleArray::SafeDownCast(data))
  {
    return AllOf(doubles->GetPointer(0), n, finite);
  }
  const auto range = vtk::DataArrayValueRange(data); // any other type, virtually
  return AllOf(range.begin(), n, finite);
}

// Whether `cells` refers to a point outside [0, numberOfPoints), and which
// (a reader that takes any index, such as VTK 9.1's PLY reader, passes such
// indices on: every later step would read out of bounds).
bool HasBadPointId(vtkCellArray* cells, vtkIdType numberOfPoints, vtkIdType& badId)
{
  if (!cells)
  {
    return false;
  }
  const auto limit = static_cast<std::uint64_t>(numberOfPoints);
  auto inRange = [limit](auto id, vtkIdType) { return static_cast<std::uint64_t>(id) < limit; };
  return !OnCellArray(cells, false,
    [&](const auto* ids, vtkIdType n)
    {
      if (AllOf(ids, n, inRange))
      {
        return true;
      }
      badId = *std::find_if_not(ids, ids + n, [&](auto id) { return inRange(id, 0); });
      return false;
    });
}

// `input` itself when it holds only triangles; otherwise its polygons and
// strips through vtkTriangleFilter (lines and vertices dropped), with
// `cellLabels` carried through as `carriedName`, and the input's cell id of
// each triangle as cell data `sourceCells` when named.
vtkSmartPointer<vtkPolyData> Triangulated(
  vtkPolyData* input, vtkDataArray* cellLabels, const char* carriedName, const char* sourceCells)
{
  bool onlyTriangles = input->GetNumberOfStrips() == 0;
  if (onlyTriangles && input->GetPolys())
  {
    onlyTriangles = OnCellArray(input->GetPolys(), true,
      [](const auto* offsets, vtkIdType n)
      { return AllOf(offsets, n, [](auto offset, vtkIdType c) { return offset == 3 * c; }); });
  }
  if (onlyTriangles)
  {
    return input;
  }
  vtkNew<vtkPolyData> shallow;
  shallow->SetPoints(input->GetPoints());
  shallow->SetPolys(input->GetPolys());
  shallow->SetStrips(input->GetStrips());
  // polygons then strips, after the vertices and lines
  const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
  if (cellLabels)
  {
    vtkSmartPointer<vtkDataArray> carried;
    carried.TakeReference(cellLabels->NewInstance());
    carried->SetName(carriedName);
    carried->InsertTuples(0, shallow->GetNumberOfCells(), first, cellLabels);
    shallow->GetCellData()->AddArray(carried);
  }
  if (sourceCells)
  {
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName(sourceCells);
    ids->SetNumberOfValues(shallow->GetNumberOfCells());
    std::iota(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfValues(), first);
    shallow->GetCellData()->AddArray(ids);
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(shallow);
  triangulate->PassLinesOff();
  triangulate->PassVertsOff();
  triangulate->Update();
  return triangulate->GetOutput();
}

// Each triangle's label: `cellLabels` (of the input's cells) at its cell, or
// (triangulated) carried through as LabelCellArray.
void TriangleLabels(vtkPolyData* input, vtkPolyData* surface, vtkDataArray* cellLabels,
  const char* carriedName, std::vector<vtkIdType>& labels)
{
  vtkDataArray* values =
    surface == input ? cellLabels : surface->GetCellData()->GetArray(carriedName);
  const vtkIdType first = surface->GetNumberOfVerts() + surface->GetNumberOfLines();
  labels.resize(static_cast<size_t>(surface->GetNumberOfPolys()));
  for (size_t t = 0; t < labels.size(); ++t) // (GetTuple1 is not thread-safe)
  {
    labels[t] = static_cast<vtkIdType>(values->GetTuple1(first + static_cast<vtkIdType>(t)));
  }
}

// Every output emptied (an update that fails leaves them so).
void ClearOutputs(vtkInformationVector* outputVector)
{
  vtkImageData::GetData(outputVector, 0)->Initialize();
  vtkImageData::GetData(outputVector, 1)->Initialize();
  if (vtkStructuredGrid* adaptiveOutput = vtkStructuredGrid::GetData(outputVector, 2))
  {
    adaptiveOutput->Initialize();
  }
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
  auto input = this->InputSurface(vtkDataObject::GetData(inputVector[0]), false);
  vtkSlicemapOccupancyAllocation occupancy(vtkImageData::GetData(outputVector, 0));
  ClearOutputs(outputVector);
  vtkSlicemapGrid grid;
  vtkSmartPointer<vtkPolyData> surface;
  vtkSmartPointer<vtkPoints> points; // the surface's, or (winding) a copy with the caps' apexes
  std::vector<vtkIdType> triangles;
  if (!this->ValidateInput(input, grid) || !this->ValidateLabels(input))
  {
    return 0;
  }
  int extent[6];
  this->RequestedExtent(grid, outputVector, extent);
  if (extent[0] > extent[1] || extent[2] > extent[3] || extent[4] > extent[5])
  {
    // an empty piece (more pieces than voxels): nothing to compute
    std::copy(extent, extent + 6, this->ComputedExtent);
    return 1;
  }
  const vtkSlicemapGrid block = grid.SubGrid(extent);
  if (!this->ValidateGridSize(block))
  {
    return 0;
  }
  if (this->LabelSource != LABELS_NONE) // a backend run a label (vtkSlicemapLabelRule.cxx)
  {
    return this->ComputeLabels(input, grid, extent, outputVector, occupancy, start);
  }
  this->ExtractTriangles(input, surface, triangles);
  this->NumberOfTriangles = static_cast<vtkIdType>(triangles.size() / 3);
  this->AddStage("triangulate", vtkTimerLog::GetUniversalTime() - start);
  points = surface->GetPoints();
  if (!this->ResolveMode(points, triangles, grid, extent) || !this->CheckDistanceMode() ||
    !this->CheckFractionMesh(points, triangles))
  {
    this->ReportAbort();
    return 0;
  }
  this->UpdateProgress(0.1);
  if (this->TileSink) // the extent is the whole grid's (see CanProduceSubExtent)
  {
    return this->StreamTiles(points, triangles, grid, extent, outputVector) &&
      this->FinishUpdate(start);
  }

  if (this->GenerateOccupancy)
  {
    occupancy.Start(block.NumberOfVoxels());
  }
  // The packed planes of the block: kept as output 1 when asked for.
  vtkNew<vtkUnsignedIntArray> planes;
  planes->SetName("Slicemap");
  planes->SetNumberOfValues(block.NumberOfPlaneWords());
  uint32_t* words = reinterpret_cast<uint32_t*>(planes->GetPointer(0));
  std::fill(words, words + block.NumberOfPlaneWords(), 0u);
  std::vector<double> nearDepths, farDepths;
  if (!this->ComputePlanes(points, triangles, grid, extent, words, nearDepths, farDepths))
  {
    this->ReportAbort();
    return 0;
  }
  block.ClearPadding(words);
  this->UpdateProgress(0.8);

  const double unpackStart = vtkTimerLog::GetUniversalTime();
  this->ComputeStatistics(block, words, nearDepths, farDepths);
  this->FillOutputs(grid, extent, planes, nearDepths, farDepths, occupancy.Finish(), outputVector);
  std::copy(extent, extent + 6, this->ComputedExtent);
  this->AddStage("unpack", vtkTimerLog::GetUniversalTime() - unpackStart);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->AddAttributes(input, surface, triangles, grid, extent, output);
  this->AddVolumeFraction(points, triangles, grid, extent, output);
  this->AddSignedDistance(surface, triangles, grid, extent, words, output);
  return this->FinishUpdate(start);
}

bool vtkSlicemapVoxelizerBase::FinishUpdate(double start)
{
  this->AddStage("voxelize", vtkTimerLog::GetUniversalTime() - start - this->ExcludedSeconds);
  this->UpdateProgress(1.0);
  return true;
}

std::pair<int, int> vtkSlicemapVoxelizerBase::ModeForMesh(
  bool hasTriangles, bool open, bool sheet, int fillRule)
{
  if (!hasTriangles)
  {
    return { CONSERVATIVE, fillRule };
  }
  if (!open)
  {
    return { SOLID, fillRule };
  }
  return sheet || fillRule == PARITY ? std::make_pair(CONSERVATIVE, fillRule)
                                     : std::make_pair(SOLID, WINDING);
}

bool vtkSlicemapVoxelizerBase::ResolveMode(vtkSmartPointer<vtkPoints>& points,
  std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6])
{
  if (this->NumberOfTriangles == 0)
  {
    vtkWarningMacro("The input has no polygons or strips: the volume is empty.");
  }
  if (this->Mode != AUTO_MODE)
  {
    this->ResolvedMode = this->Mode;
    this->CheckSolidInput(points, triangles, nullptr);
    return this->PrepareWinding(points, triangles, grid, extent, nullptr);
  }
  const double start = vtkTimerLog::GetUniversalTime();
  vtkSlicemapComponents::EdgeSurvey survey;
  if (this->NumberOfTriangles > 0)
  {
    survey = vtkSlicemapComponents::SurveyEdges(points, triangles);
    this->NumberOfOpenEdges = survey.Edges.Open;
    this->NumberOfNonManifoldEdges = survey.Edges.NonManifold;
  }
  std::tie(this->ResolvedMode, this->ResolvedFillRule) =
    ModeForMesh(this->NumberOfTriangles > 0, survey.Edges.Open > 0, false, this->FillRule);
  this->AddStage("check", vtkTimerLog::GetUniversalTime() - start);
  this->CheckSolidInput(points, triangles, &survey);
  if (!this->PrepareWinding(points, triangles, grid, extent, &survey))
  {
    return false;
  }
  if (this->GridType == ADAPTIVE_GRID && this->ResolvedMode == CONSERVATIVE &&
    this->NumberOfTriangles > 0)
  {
    vtkErrorMacro("Mode Auto chose conservative for this open mesh ("
      << this->NumberOfOpenEdges
      << " open edges), which the adaptive grid does not support: set Mode Surface or Solid, "
         "or use the uniform grid.");
    return false;
  }
  return true;
}

void vtkSlicemapVoxelizerBase::CheckSolidInput(vtkPoints* points, std::vector<vtkIdType>& triangles,
  const vtkSlicemapComponents::EdgeSurvey* counted)
{
  if (this->ResolvedMode != SOLID ||
    !(this->CheckClosed || vtkSlicemapModes::NeedsOrientation(this->ResolvedFillRule)) ||
    this->NumberOfTriangles == 0)
  {
    return;
  }
  const double checkStart = vtkTimerLog::GetUniversalTime();
  this->CheckSurface(points, triangles, counted);
  this->AddStage("check", vtkTimerLog::GetUniversalTime() - checkStart);
}

void vtkSlicemapVoxelizerBase::ResetStatistics()
{
  this->Stages.clear();
  this->ExcludedSeconds = 0.0;
  this->ProgressStart = 0.1;
  this->ProgressSpan = 0.7;
  this->ComputedExtent[0] = this->ComputedExtent[2] = this->ComputedExtent[4] = 0;
  this->ComputedExtent[1] = this->ComputedExtent[3] = this->ComputedExtent[5] = -1;
  this->NumberOfTriangles = 0;
  this->NumberOfOccupiedVoxels = 0;
  this->NumberOfLabels = this->NumberOfContestedVoxels = 0;
  this->NumberOfBandVoxels = 0;
  this->SolidVolume = -1.0;
  this->FractionVolume = -1.0;
  this->NumberOfCrossingTriangles = -1;
  this->ResolvedMode = this->Mode;
  this->ResolvedFillRule = this->FillRule;
  this->NumberOfBoundaryLoops = this->NumberOfWindingSamples = -1;
  this->CapAreaFraction = -1.0;
  this->BoundaryWinding.reset();
  this->WeldedIds.clear();
  this->BoundaryPoints.clear();
  std::fill(this->ResolvedDimensions, this->ResolvedDimensions + 3, 0);
  this->NumberOfOpenEdges = this->NumberOfNonManifoldEdges = -1;
  this->NumberOfComponents = this->NumberOfInconsistentComponents = -1;
  this->NumberOfInwardComponents = this->NumberOfReversedComponents = -1;
  this->NumberOfRepairedComponents = this->NumberOfNonOrientableComponents = -1;
  this->NumberOfFlippedTriangles = -1;
}

bool vtkSlicemapVoxelizerBase::ValidateInput(vtkPolyData* input, vtkSlicemapGrid& grid)
{
  if (!input)
  {
    vtkErrorMacro("The input is not a vtkPolyData or a vtkCompositeDataSet.");
    return false;
  }
  if (!this->SlicemapBackend)
  {
    vtkErrorMacro("No backend: give one with SetSlicemapBackend (a vtkSlicemapGPUBackend or a "
                  "vtkSlicemapExactBackend), or use vtkSlicemapAutoVoxelizer.");
    return false;
  }
  // Refuse bad input before allocating anything.
  vtkPoints* points = input->GetPoints();
  if (points && points->GetNumberOfPoints() > 0 && !AllFinite(points))
  {
    vtkErrorMacro("The input has NaN or infinite point coordinates.");
    return false;
  }
  const vtkIdType numberOfPoints = points ? points->GetNumberOfPoints() : 0;
  for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
  {
    vtkIdType bad = 0;
    if (HasBadPointId(cells, numberOfPoints, bad))
    {
      vtkErrorMacro("The input's polygons refer to point " << bad << " but it has "
                                                           << numberOfPoints << " points.");
      return false;
    }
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
  std::copy(grid.Bounds, grid.Bounds + 6, this->GridBounds);
  std::copy(grid.Dims, grid.Dims + 3, this->ResolvedDimensions);
  if (points && points->GetNumberOfPoints() > 0)
  {
    this->WarnIfGridMissesInput(points, grid);
  }
  return this->ValidateAttributes(input) && this->ValidateFraction() &&
    this->ValidateDistance(grid);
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
  if (this->TileSink && this->LabelSource != LABELS_NONE)
  {
    // the labels' packed solids (a grid's words at least), then one slab of
    // labels and claims (see StreamLabels)
    const double slab = this->TileSink->MaximumTileWords > 0
      ? 4.0 * this->TileSink->MaximumTileWords
      : 5.0 * grid.NumberOfVoxels();
    needed = 4.0 * grid.NumberOfPlaneWords() + slab + fused;
    what << "the labels' packed solids and a slab of labels (" << std::llround(slab / mib)
         << " MiB), besides the sparse grid, which grows with the labels";
  }
  else if (this->TileSink)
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
    needed = this->DenseBytesNeeded(grid, fused, what);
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

double vtkSlicemapVoxelizerBase::DenseBytesNeeded(
  const vtkSlicemapGrid& grid, double fused, std::ostream& what)
{
  const double mib = 1024.0 * 1024.0;
  const double voxels = static_cast<double>(grid.NumberOfVoxels());
  const double occupancy = this->GenerateOccupancy ? voxels : 0.0;
  const double adaptive =
    this->GridType == ADAPTIVE_GRID && this->GenerateAdaptiveGrid ? 12.0 * voxels : 0.0;
  // labels: the Labels array (up to 4 bytes a voxel) and the claims (a byte)
  const double labels = this->LabelSource != LABELS_NONE ? 5.0 * voxels : 0.0;
  const double attributes = this->AttributeBytesPerVoxel * voxels;
  // fractions: the array, and with labels a part's block of doubles (up to the grid)
  const double fraction = this->GenerateVolumeFraction
    ? ((this->VolumeFractionPrecision == vtkAlgorithm::DOUBLE_PRECISION ? 8.0 : 4.0) +
        (this->LabelSource != LABELS_NONE ? 8.0 : 0.0)) *
      voxels
    : 0.0;
  const double distance = this->DistanceBytesPerVoxel * voxels;
  what << "the dense volume (" << std::llround(occupancy / mib) << " MiB), the packed slicemap ("
       << std::llround(4.0 * grid.NumberOfPlaneWords() / mib) << " MiB)"
       << (labels > 0.0 ? ", the labels" : "")
       << (this->FuseAxes ? ", the three axes' volumes" : "")
       << (attributes > 0.0 ? ", the attribute arrays" : "")
       << (fraction > 0.0 ? ", the volume fractions" : "")
       << (distance > 0.0 ? ", the signed distance" : "")
       << (adaptive > 0.0 ? ", the adaptive grid's points" : "")
       << "; a sparse output (.vdb) needs only a tile's";
  return occupancy + 4.0 * grid.NumberOfPlaneWords() + fused + adaptive + labels + attributes +
    fraction + distance;
}

void vtkSlicemapVoxelizerBase::WarnIfGridMissesInput(vtkPoints* points, const vtkSlicemapGrid& grid)
{
  double inputBounds[6];
  points->GetBounds(inputBounds);
  for (int a = 0; a < 3; ++a)
  {
    if (inputBounds[2 * a] > grid.Bounds[2 * a + 1] || inputBounds[2 * a + 1] < grid.Bounds[2 * a])
    {
      vtkWarningMacro("The grid's bounds miss the input on "
        << "xyz"[a] << ": the input spans [" << inputBounds[2 * a] << ", " << inputBounds[2 * a + 1]
        << "], the grid [" << grid.Bounds[2 * a] << ", " << grid.Bounds[2 * a + 1]
        << "]; the volume is empty.");
      return;
    }
  }
}

void vtkSlicemapVoxelizerBase::ExtractTriangles(vtkPolyData* input,
  vtkSmartPointer<vtkPolyData>& surface, std::vector<vtkIdType>& triangles,
  vtkDataArray* cellLabels, std::vector<vtkIdType>* triangleLabels)
{
  // Triangulate: triangles as they are, other polygons and strips through
  // vtkTriangleFilter; lines and vertices are not surfaces.
  if (input->GetNumberOfLines() > 0 || input->GetNumberOfVerts() > 0)
  {
    vtkWarningMacro("Ignoring " << input->GetNumberOfLines() << " lines and "
                                << input->GetNumberOfVerts() << " vertices: only polygons and "
                                << "strips are voxelized.");
  }
  surface = Triangulated(input, cellLabels, LabelCellArray,
    this->AttributeArrays.empty() ? nullptr : SOURCE_CELLS_ARRAY_NAME);
  vtkCellArray* polys = surface->GetPolys();
  if (!polys)
  {
    return;
  }
  if (cellLabels)
  {
    TriangleLabels(input, surface, cellLabels, LabelCellArray, *triangleLabels);
  }
  // Triangulated gives triangles only, their point ids checked by ValidateInput:
  // the connectivity as it is, copied by threads
  auto copy = [&](auto* connectivity)
  {
    const auto* ids = connectivity->GetPointer(0);
    triangles.resize(static_cast<size_t>(connectivity->GetNumberOfValues()));
    vtkSMPTools::For(0, connectivity->GetNumberOfValues(),
      [&](vtkIdType begin, vtkIdType end)
      { std::copy(ids + begin, ids + end, triangles.begin() + begin); });
  };
  if (polys->IsStorage64Bit())
  {
    copy(polys->GetConnectivityArray64());
  }
  else
  {
    copy(polys->GetConnectivityArray32());
  }
}

bool vtkSlicemapVoxelizerBase::ComputePlanes(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  uint32_t* words, std::vector<double>& nearDepths, std::vector<double>& farDepths)
{
  const bool hasTriangles = !triangles.empty();
  if (this->GridType != ADAPTIVE_GRID)
  {
    return !hasTriangles ||
      this->RunBackend([&](vtkSlicemapBackend&)
        { return this->ComputeFusedSlicemap(points, triangles, grid, extent, words); });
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
    !this->RunBackend(
      [&](vtkSlicemapBackend& backend)
      {
        return backend.ComputeAdaptiveSlicemap(
          points, triangles, grid, !given, nearDepths.data(), farDepths.data(), words);
      }))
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

void vtkSlicemapVoxelizerBase::ComputeStatistics(const vtkSlicemapGrid& grid, const uint32_t* words,
  const std::vector<double>& nearDepths, const std::vector<double>& farDepths)
{
  this->NumberOfOccupiedVoxels = vtkSlicemapGrid::CountSetBits(words, grid.NumberOfPlaneWords());
  if (this->ResolvedMode != SOLID)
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
  const vtkSlicemapGrid& grid, const int extent[6], vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  int whole[6];
  double origin[3], spacing[3];
  grid.GetImageGeometry(whole, origin, spacing);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  output->SetExtent(const_cast<int*>(extent));
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
}

void vtkSlicemapVoxelizerBase::FillOutputs(const vtkSlicemapGrid& grid, const int extent[6],
  vtkUnsignedIntArray* planes, const std::vector<double>& nearDepths,
  const std::vector<double>& farDepths, vtkUnsignedCharArray* occupancy,
  vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkImageData* packedOutput = vtkImageData::GetData(outputVector, 1);
  vtkStructuredGrid* adaptiveOutput = vtkStructuredGrid::GetData(outputVector, 2);
  this->SetOutputGeometry(grid, extent, outputVector);
  if (this->GenerateOccupancy)
  {
    const vtkSlicemapGrid block = grid.SubGrid(extent);
    block.Unpack(
      reinterpret_cast<const uint32_t*>(planes->GetPointer(0)), occupancy->GetPointer(0));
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

void vtkSlicemapVoxelizerBase::ReportAbort()
{
  if (this->GetAbortExecute())
  {
    vtkErrorMacro("Voxelization aborted (AbortExecute) at "
      << static_cast<int>(100 * this->GetProgress()) << "%: the output is empty.");
  }
}

bool vtkSlicemapVoxelizerBase::ReportProgress(double done)
{
  this->UpdateProgress(
    this->ProgressStart + this->ProgressSpan * std::min(std::max(done, 0.0), 1.0));
  return !this->GetAbortExecute();
}

bool vtkSlicemapVoxelizerBase::ComputeBlock(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  uint32_t* planes)
{
  int columns[6];
  grid.ColumnExtent(extent, columns);
  if (std::equal(columns, columns + 6, extent))
  {
    return this->SlicemapBackend->ComputeSlicemap(points, triangles, grid, extent, planes);
  }
  // whole columns of the block's (u, v), then its slices
  const vtkSlicemapGrid columnBlock = grid.SubGrid(columns);
  std::vector<uint32_t> columnPlanes(columnBlock.NumberOfPlaneWords(), 0u);
  if (!this->SlicemapBackend->ComputeSlicemap(points, triangles, grid, extent, columnPlanes.data()))
  {
    return false;
  }
  grid.SubGrid(extent).CopySlices(
    columnPlanes.data(), columnBlock.WordsPerColumn(), extent[2 * grid.Axis], planes);
  return true;
}

bool vtkSlicemapVoxelizerBase::ComputeFusedSlicemap(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  uint32_t* planes)
{
  if (!this->FuseAxes)
  {
    return this->ComputeBlock(points, triangles, grid, extent, planes);
  }
  // Votes per voxel of the block, x fastest; one axis's slicemap at a time.
  const vtkSlicemapGrid block = grid.SubGrid(extent);
  const vtkIdType numVoxels = block.NumberOfVoxels();
  std::vector<unsigned char> votes(numVoxels, 0), one(numVoxels);
  // each axis a third of the progress span (a label's, with labels)
  const double start = this->ProgressStart, span = this->ProgressSpan;
  for (int axis = 0; axis < 3; ++axis)
  {
    vtkSlicemapGrid axisGrid = grid;
    axisGrid.Axis = axis;
    const vtkSlicemapGrid axisBlock = axisGrid.SubGrid(extent);
    std::vector<uint32_t> axisPlanes(axisBlock.NumberOfPlaneWords(), 0u);
    this->ProgressStart = start + span * axis / 3.0;
    this->ProgressSpan = span / 3.0;
    if (!this->ComputeBlock(points, triangles, axisGrid, extent, axisPlanes.data()))
    {
      this->ProgressStart = start;
      this->ProgressSpan = span;
      return false;
    }
    const double t0 = vtkTimerLog::GetUniversalTime();
    axisBlock.ClearPadding(axisPlanes.data());
    axisBlock.Unpack(axisPlanes.data(), one.data());
    vtkSMPTools::For(0, numVoxels,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          votes[i] += one[i];
        }
      });
    this->AddStage("fuse", vtkTimerLog::GetUniversalTime() - t0);
  }
  this->ProgressStart = start;
  this->ProgressSpan = span;
  const double t0 = vtkTimerLog::GetUniversalTime();
  const unsigned char needed = this->ResolvedMode == SOLID ? 2 : 1;
  vtkSMPTools::For(0, numVoxels,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        votes[i] = votes[i] >= needed ? 1 : 0;
      }
    });
  block.Pack(votes.data(), planes);
  this->AddStage("fuse", vtkTimerLog::GetUniversalTime() - t0);
  return true;
}

void vtkSlicemapVoxelizerBase::CheckSurface(vtkPoints* points, std::vector<vtkIdType>& triangles,
  const vtkSlicemapComponents::EdgeSurvey* counted)
{
  // Parity needs the open edges only; nonzero and winding the components and
  // their orientation as well, found in the same pass over the edges.
  const bool orient = vtkSlicemapModes::NeedsOrientation(this->ResolvedFillRule);
  vtkSlicemapComponents::Report report;
  if (!orient)
  {
    report.Edges =
      counted ? counted->Edges : vtkSlicemapComponents::SurveyEdges(points, triangles).Edges;
  }
  else if (counted)
  {
    // through the ids the edges were counted with
    report = vtkSlicemapComponents::Analyze(
      points, triangles, counted->Welded.empty() ? nullptr : &counted->Welded);
    this->WeldedIds = counted->Welded;
  }
  else
  {
    // Most meshes share their points: closed by point ids is closed, no welding.
    report = vtkSlicemapComponents::Analyze(points, triangles, nullptr);
    if (report.Edges.Open > 0 || report.Edges.NonManifold > 0)
    {
      this->WeldedIds = vtkSlicemapComponents::WeldedIds(points);
      report = vtkSlicemapComponents::Analyze(points, triangles, &this->WeldedIds);
    }
  }
  this->NumberOfOpenEdges = report.Edges.Open;
  this->NumberOfNonManifoldEdges = report.Edges.NonManifold;
  // (the winding rule is defined for open meshes: PrepareWinding reports their holes)
  if (this->CheckClosed && this->ResolvedFillRule != WINDING &&
    (report.Edges.Open > 0 || report.Edges.NonManifold > 0))
  {
    vtkWarningMacro("The input is not a closed manifold surface: "
      << report.Edges.Open << " open edges (shared by an odd number of triangles) and "
      << report.Edges.NonManifold
      << " non-manifold edges (more than two triangles). Solid parity is undefined where "
         "columns pass through holes; FuseAxes (2-of-3 vote) is the robust option.");
  }
  if (orient)
  {
    this->NumberOfComponents = report.Components;
    this->NumberOfInconsistentComponents = report.Inconsistent;
    this->NumberOfRepairedComponents = report.Repaired;
    this->NumberOfNonOrientableComponents = report.NonOrientable;
    this->NumberOfFlippedTriangles = static_cast<vtkIdType>(report.ToFlip.size());
    this->NumberOfInwardComponents = report.Inward;
    this->NumberOfReversedComponents = report.Reversed;
    vtkSlicemapComponents::Reverse(triangles, report);
    this->BoundaryPoints = std::move(report.BoundaryPoints);
    this->WarnOrientation();
  }
}

void vtkSlicemapVoxelizerBase::WarnOrientation()
{
  if (this->NumberOfInconsistentComponents > 0)
  {
    vtkWarningMacro(<< this->NumberOfInconsistentComponents << " of " << this->NumberOfComponents
                    << " components were inconsistently oriented (neighbouring triangles "
                       "disagreed on which side is out): "
                    << this->NumberOfFlippedTriangles
                    << " triangles flipped to agree with the majority of each (by area); "
                    << this->NumberOfRepairedComponents << " consistent now.");
  }
  const vtkIdType unresolved =
    this->NumberOfInconsistentComponents - this->NumberOfRepairedComponents;
  if (unresolved > 0)
  {
    vtkWarningMacro(<< unresolved << " components stay inconsistently oriented ("
                    << this->NumberOfNonOrientableComponents
                    << " not orientable, like a Moebius strip; the others at edges of more "
                       "than two triangles): left as given there, their winding number, and "
                       "the solid, are undefined.");
  }
  if (this->NumberOfReversedComponents > 0)
  {
    vtkWarningMacro(<< this->NumberOfReversedComponents
                    << " closed components face inward everywhere and do not "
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
  vtkSMPTools::For(0, grid.Dims[2],
    [&](vtkIdType kb, vtkIdType ke)
    {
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
  os << indent << "LongestDimension: " << this->LongestDimension << "\n";
  os << indent << "ResolvedDimensions: (" << this->ResolvedDimensions[0] << ", "
     << this->ResolvedDimensions[1] << ", " << this->ResolvedDimensions[2] << ")\n";
  os << indent << "ModelBounds: (" << this->ModelBounds[0] << ", " << this->ModelBounds[1] << ", "
     << this->ModelBounds[2] << ", " << this->ModelBounds[3] << ", " << this->ModelBounds[4] << ", "
     << this->ModelBounds[5] << ")\n";
  os << indent << "BoundsPadding: " << this->BoundsPadding << "\n";
  os << indent << "TileSink: " << static_cast<void*>(this->TileSink) << "\n";
  os << indent << "Mode: " << this->GetModeAsString() << "\n";
  os << indent << "ResolvedMode: " << this->GetResolvedModeAsString() << "\n";
  os << indent << "FillRule: " << this->GetFillRuleAsString() << "\n";
  os << indent << "ResolvedFillRule: " << this->GetResolvedFillRuleAsString() << "\n";
  os << indent << "SlicingAxis: " << this->SlicingAxis << "\n";
  os << indent << "GenerateOccupancy: " << this->GenerateOccupancy << "\n";
  os << indent << "GeneratePackedSlicemap: " << this->GeneratePackedSlicemap << "\n";
  os << indent << "FuseAxes: " << this->FuseAxes << "\n";
  os << indent << "CheckClosed: " << this->CheckClosed << "\n";
  os << indent << "GridType: " << this->GetGridTypeAsString() << "\n";
  os << indent << "GenerateAdaptiveGrid: " << this->GenerateAdaptiveGrid << "\n";
  os << indent << "ColumnNear: " << this->ColumnNear.Get() << "\n";
  os << indent << "ColumnFar: " << this->ColumnFar.Get() << "\n";
  os << indent << "AttributeArrays:";
  for (const std::string& name : this->AttributeArrays)
  {
    os << " " << name;
  }
  os << "\n" << indent << "AttributeReduction: " << this->GetAttributeReductionAsString() << "\n";
  os << indent << "AttributeFillValue: " << this->AttributeFillValue << "\n";
  os << indent << "GenerateVolumeFraction: " << this->GenerateVolumeFraction << "\n";
  os << indent << "VolumeFractionPrecision: " << this->VolumeFractionPrecision << "\n";
  os << indent << "FractionVolume: " << this->FractionVolume << "\n";
  os << indent << "NumberOfCrossingTriangles: " << this->NumberOfCrossingTriangles << "\n";
  os << indent << "GenerateSignedDistance: " << this->GenerateSignedDistance << "\n";
  os << indent << "DistanceBand: " << this->DistanceBand << "\n";
  os << indent << "NumberOfBandVoxels: " << this->NumberOfBandVoxels << "\n";
  os << indent << "NumberOfOpenEdges: " << this->NumberOfOpenEdges << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "NumberOfInconsistentComponents: " << this->NumberOfInconsistentComponents
     << "\n";
  os << indent << "NumberOfRepairedComponents: " << this->NumberOfRepairedComponents << "\n";
  os << indent << "NumberOfNonOrientableComponents: " << this->NumberOfNonOrientableComponents
     << "\n";
  os << indent << "NumberOfFlippedTriangles: " << this->NumberOfFlippedTriangles << "\n";
  os << indent << "NumberOfInwardComponents: " << this->NumberOfInwardComponents << "\n";
  os << indent << "NumberOfReversedComponents: " << this->NumberOfReversedComponents << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
  os << indent << "NumberOfBoundaryLoops: " << this->NumberOfBoundaryLoops << "\n";
  os << indent << "CapAreaFraction: " << this->CapAreaFraction << "\n";
  os << indent << "NumberOfWindingSamples: " << this->NumberOfWindingSamples << "\n";
  os << indent << "LabelSource: " << this->LabelSource << "\n";
  os << indent << "LabelArrayName: " << (this->LabelArrayName ? this->LabelArrayName : "(none)")
     << "\n";
  os << indent << "OverlapPolicy: " << this->OverlapPolicy << "\n";
  os << indent << "NumberOfLabels: " << this->NumberOfLabels << "\n";
  os << indent << "NumberOfContestedVoxels: " << this->NumberOfContestedVoxels << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
  os << indent << "NumberOfOccupiedVoxels: " << this->NumberOfOccupiedVoxels << "\n";
  os << indent << "SolidVolume: " << this->SolidVolume << "\n";
  os << indent << "ComputedExtent: (" << this->ComputedExtent[0] << ", " << this->ComputedExtent[1]
     << ", " << this->ComputedExtent[2] << ", " << this->ComputedExtent[3] << ", "
     << this->ComputedExtent[4] << ", " << this->ComputedExtent[5] << ")\n";
  for (const auto& stage : this->Stages)
  {
    os << indent << "Stage " << stage.first << ": " << stage.second << " s\n";
  }
}
