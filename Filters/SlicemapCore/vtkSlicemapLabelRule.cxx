// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapVoxelizerBase's label volumes: composite inputs as one surface,
// each triangle's label (blocks, a cell array, components), one backend run
// per label over its own part of the extent, and the overlap policy
// (vtkSlicemapLabelOverlap) into "Labels" and the label table.
#include "vtkSlicemapVoxelizerBase.h"

#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGeometryFilter.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapBoundaryWinding.h"
#include "vtkSlicemapComponents.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapLabelOverlap.h"
#include "vtkSlicemapOccupancyAllocation.h"
#include "vtkSlicemapTileSink.h"
#include "vtkSlicemapVolumeFraction.h"
#include "vtkStringArray.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedIntArray.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <numeric>
#include <sstream>

const char* const vtkSlicemapVoxelizerBase::LabelCellArray = "vtkSlicemapBlockLabel";

void vtkSlicemapVoxelizerBase::SetLabelPriority(vtkIdTypeArray* labels)
{
  this->LabelPriority.clear();
  for (vtkIdType i = 0; labels && i < labels->GetNumberOfValues(); ++i)
  {
    this->LabelPriority.push_back(labels->GetValue(i));
  }
  this->Modified();
}

void vtkSlicemapVoxelizerBase::AddLabelPriority(vtkIdType label)
{
  this->LabelPriority.push_back(label);
  this->Modified();
}

void vtkSlicemapVoxelizerBase::RemoveAllLabelPriorities()
{
  if (!this->LabelPriority.empty())
  {
    this->LabelPriority.clear();
    this->Modified();
  }
}

namespace
{
using Base = vtkSlicemapVoxelizerBase;

// A shallow copy of `surface` with every cell labelled `label` (LabelCellArray).
vtkSmartPointer<vtkPolyData> Labelled(vtkPolyData* surface, vtkIdType label, const char* name)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(surface);
  vtkNew<vtkIdTypeArray> labels;
  labels->SetName(name);
  labels->SetNumberOfValues(surface->GetNumberOfCells());
  labels->FillValue(label);
  copy->GetCellData()->AddArray(labels);
  return copy;
}

// The names of the point and cell arrays of `leaf`.
std::vector<std::string> ArrayNames(vtkPolyData* leaf)
{
  std::vector<std::string> names;
  for (vtkFieldData* data : { static_cast<vtkFieldData*>(leaf->GetPointData()),
         static_cast<vtkFieldData*>(leaf->GetCellData()) })
  {
    for (int i = 0; i < data->GetNumberOfArrays(); ++i)
    {
      const char* name = data->GetArrayName(i);
      names.emplace_back(name ? name : "");
    }
  }
  return names;
}

// The names of the leaves under `node` (see GetLeafNames), `path` its own.
void LeafNames(vtkDataObject* node, const std::string& path, std::vector<std::string>& names)
{
  auto* tree = vtkDataObjectTree::SafeDownCast(node);
  if (!tree)
  {
    names.push_back(path);
    return;
  }
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(tree->NewTreeIterator());
  it->VisitOnlyLeavesOff();
  it->TraverseSubTreeOff();
  it->SkipEmptyNodesOff();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkInformation* meta = it->HasCurrentMetaData() ? it->GetCurrentMetaData() : nullptr;
    const std::string name =
      meta && meta->Has(vtkCompositeDataSet::NAME()) ? meta->Get(vtkCompositeDataSet::NAME()) : "";
    LeafNames(it->GetCurrentDataObject(),
      name.empty() ? path : (path.empty() ? name : path + "/" + name), names);
  }
}

// A leaf's surface: itself, a dataset's outer surface, or none.
vtkSmartPointer<vtkPolyData> LeafSurface(vtkDataObject* leaf)
{
  if (auto* poly = vtkPolyData::SafeDownCast(leaf))
  {
    return poly;
  }
  auto* dataset = vtkDataSet::SafeDownCast(leaf);
  if (!dataset || dataset->GetNumberOfCells() == 0)
  {
    return nullptr;
  }
  vtkNew<vtkGeometryFilter> outer;
  outer->SetInputData(dataset);
  outer->Update();
  return outer->GetOutput();
}
}

void vtkSlicemapVoxelizerBase::GetLeafNames(vtkDataObject* input, vtkStringArray* names)
{
  std::vector<std::string> leaves;
  if (input)
  {
    LeafNames(input, "", leaves);
  }
  names->Reset();
  for (const std::string& name : leaves)
  {
    names->InsertNextValue(name);
  }
}

vtkSmartPointer<vtkPolyData> vtkSlicemapVoxelizerBase::InputSurface(vtkDataObject* input, bool keep)
{
  AppendedInput kept = std::move(this->Appended);
  this->Appended = AppendedInput();
  if (!keep && kept.Surface && input == kept.Of && input->GetMTime() == kept.Time &&
    kept.LabelSource == this->LabelSource)
  {
    this->BlockNames = std::move(kept.BlockNames);
    this->LeafArrays = std::move(kept.LeafArrays);
    return kept.Surface;
  }
  this->BlockNames.clear();
  this->LeafArrays.clear();
  const bool blocks = this->LabelSource == LABELS_BLOCKS;
  auto* composite = vtkCompositeDataSet::SafeDownCast(input);
  if (!composite)
  {
    auto* poly = vtkPolyData::SafeDownCast(input);
    if (input && !poly)
    {
      vtkErrorMacro("The input is a " << input->GetClassName()
                                      << ", not a vtkPolyData or a vtkCompositeDataSet.");
    }
    if (!poly || !blocks)
    {
      return poly;
    }
    this->BlockNames.emplace_back("block 1");
    return Labelled(poly, 1, LabelCellArray);
  }
  vtkNew<vtkAppendPolyData> append;
  std::vector<std::string> names;
  LeafNames(composite, "", names);
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  it->SkipEmptyNodesOff();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    const auto label = static_cast<vtkIdType>(this->BlockNames.size() + 1);
    this->BlockNames.push_back(
      label <= static_cast<vtkIdType>(names.size()) && !names[label - 1].empty()
        ? names[label - 1]
        : "block " + std::to_string(label));
    vtkSmartPointer<vtkPolyData> leaf = LeafSurface(it->GetCurrentDataObject());
    if (leaf && leaf->GetNumberOfPoints() > 0)
    {
      append->AddInputData(blocks ? Labelled(leaf, label, LabelCellArray) : leaf);
      this->LeafArrays.emplace_back(this->BlockNames.back(), ArrayNames(leaf));
    }
  }
  if (append->GetNumberOfInputConnections(0) == 0)
  {
    return vtkSmartPointer<vtkPolyData>::New();
  }
  append->Update();
  if (keep)
  {
    this->Appended = { append->GetOutput(), input, input->GetMTime(), this->LabelSource,
      this->BlockNames, this->LeafArrays };
  }
  return append->GetOutput();
}

namespace
{
// The names of the cell arrays of `input`, for an error.
std::string CellArrayNames(vtkPolyData* input)
{
  std::ostringstream names;
  vtkCellData* cells = input->GetCellData();
  for (int i = 0; i < cells->GetNumberOfArrays(); ++i)
  {
    const char* name = cells->GetArrayName(i);
    names << (i ? ", " : "") << (name ? name : "(unnamed)");
  }
  return cells->GetNumberOfArrays() ? names.str() : "none";
}
}

std::string vtkSlicemapVoxelizerBase::BlocksLacking(const char* name) const
{
  std::vector<std::string> with, without;
  for (const auto& leaf : this->LeafArrays)
  {
    const bool has = std::find(leaf.second.begin(), leaf.second.end(), name) != leaf.second.end();
    (has ? with : without).push_back(leaf.first);
  }
  if (with.empty() || without.empty())
  {
    return std::string();
  }
  auto list = [](const std::vector<std::string>& blocks)
  {
    std::ostringstream text;
    for (size_t i = 0; i < blocks.size() && i < 5; ++i)
    {
      text << (i ? ", '" : "'") << blocks[i] << "'";
    }
    if (blocks.size() > 5)
    {
      text << " and " << blocks.size() - 5 << " more";
    }
    return text.str();
  };
  return " '" + std::string(name) + "' is on the blocks " + list(with) + " but not on " +
    list(without) + ": the blocks are appended into one surface, which keeps only the arrays " +
    "every block has.";
}

bool vtkSlicemapVoxelizerBase::ValidateLabels(vtkPolyData* input)
{
  if (this->LabelSource == LABELS_NONE)
  {
    return true;
  }
  if (this->GridType == ADAPTIVE_GRID)
  {
    vtkErrorMacro("Labels (LabelSource) need the uniform grid, not GridType Adaptive.");
    return false;
  }
  if (this->TileSink && !this->TileSink->AcceptsLabels())
  {
    vtkErrorMacro("Labels (LabelSource) need a dense output or a tile sink that takes labels "
                  "(a .vdb label grid); this tile sink takes packed bits only.");
    return false;
  }
  if (this->LabelSource != LABELS_CELL_ARRAY)
  {
    return true;
  }
  const char* name = this->LabelArrayName ? this->LabelArrayName : "";
  vtkAbstractArray* array = input->GetCellData()->GetAbstractArray(name);
  if (!array)
  {
    vtkErrorMacro("The label array '" << name << "' is not a cell array of the input; its cell "
                                      << "arrays: " << CellArrayNames(input) << "."
                                      << this->BlocksLacking(name));
    return false;
  }
  const int type = array->GetDataType();
  if (!vtkDataArray::SafeDownCast(array) || type == VTK_FLOAT || type == VTK_DOUBLE ||
    array->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The label array '" << name << "' is " << array->GetDataTypeAsString() << " with "
                                      << array->GetNumberOfComponents()
                                      << " components: labels need one integer component.");
    return false;
  }
  return true;
}

bool vtkSlicemapVoxelizerBase::LabelTable(vtkPolyData* input,
  vtkSmartPointer<vtkDataArray>& cellLabels, std::vector<vtkIdType>& ids,
  std::vector<std::string>& names)
{
  if (this->LabelSource == LABELS_BLOCKS)
  {
    cellLabels = input->GetCellData()->GetArray(LabelCellArray);
    for (size_t i = 0; i < this->BlockNames.size(); ++i)
    {
      ids.push_back(static_cast<vtkIdType>(i + 1));
    }
    names = this->BlockNames;
    return true;
  }
  if (this->LabelSource != LABELS_CELL_ARRAY)
  {
    return true; // components: after triangulation
  }
  cellLabels = input->GetCellData()->GetArray(this->LabelArrayName);
  for (vtkIdType c = 0; c < cellLabels->GetNumberOfTuples(); ++c)
  {
    const double value = cellLabels->GetTuple1(c);
    if (value < 0 || value > VTK_INT_MAX)
    {
      vtkErrorMacro("The label array '" << this->LabelArrayName << "' has " << value << " at cell "
                                        << c << ": labels are 0 (background) to " << VTK_INT_MAX
                                        << ".");
      return false;
    }
    ids.push_back(static_cast<vtkIdType>(value));
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (!ids.empty() && ids.front() == 0)
  {
    ids.erase(ids.begin());
  }
  for (vtkIdType id : ids)
  {
    names.push_back(std::string(this->LabelArrayName) + " " + std::to_string(id));
  }
  return true;
}

namespace
{
// Each label's triangles (indices), by the label's index in the ascending `ids`;
// triangles of a label not in `ids` (0: background) are left out.
std::vector<std::vector<vtkIdType>> Group(
  const std::vector<vtkIdType>& labels, const std::vector<vtkIdType>& ids)
{
  // 1 + each id's index, by id: a table while the ids are at most a million,
  // else a search (a search a triangle was a tenth of 1000 parts' update)
  std::vector<vtkIdType> table(ids.empty() || ids.back() > (1 << 20) ? 0 : ids.back() + 1, 0);
  for (size_t l = 0; l < ids.size() && !table.empty(); ++l)
  {
    table[ids[l]] = static_cast<vtkIdType>(l + 1);
  }
  auto slot = [&](vtkIdType label) -> vtkIdType
  {
    if (!table.empty())
    {
      return label >= 0 && label < static_cast<vtkIdType>(table.size()) ? table[label] : 0;
    }
    auto it = std::lower_bound(ids.begin(), ids.end(), label);
    return it != ids.end() && *it == label ? 1 + (it - ids.begin()) : 0;
  };
  // sizes first, then the triangles (the slots found twice: a fresh array of
  // them cost more in page faults)
  std::vector<vtkIdType> sizes(ids.size() + 1, 0);
  for (vtkIdType label : labels)
  {
    ++sizes[slot(label)];
  }
  std::vector<std::vector<vtkIdType>> groups(ids.size());
  for (size_t l = 0; l < ids.size(); ++l)
  {
    groups[l].reserve(static_cast<size_t>(sizes[l + 1]));
  }
  for (size_t t = 0; t < labels.size(); ++t)
  {
    if (const vtkIdType s = slot(labels[t]))
    {
      groups[s - 1].push_back(static_cast<vtkIdType>(t));
    }
  }
  return groups;
}

// The label table in field data: ids, names, voxels after the policy, volumes, contested.
void AddLabelTable(vtkFieldData* fields, const std::vector<vtkIdType>& ids,
  const std::vector<std::string>& names, const std::vector<vtkIdType>& counts, double voxelVolume,
  vtkIdType contested)
{
  vtkNew<vtkIntArray> idArray;
  vtkNew<vtkStringArray> nameArray;
  vtkNew<vtkIdTypeArray> countArray, contestedArray;
  vtkNew<vtkDoubleArray> volumeArray;
  idArray->SetName("LabelIds");
  nameArray->SetName("LabelNames");
  countArray->SetName("LabelVoxelCounts");
  volumeArray->SetName("LabelVolumes");
  contestedArray->SetName("ContestedVoxels");
  for (size_t l = 0; l < ids.size(); ++l)
  {
    idArray->InsertNextValue(static_cast<int>(ids[l]));
    nameArray->InsertNextValue(names[l]);
    countArray->InsertNextValue(counts[l + 1]);
    volumeArray->InsertNextValue(static_cast<double>(counts[l + 1]) * voxelVolume);
  }
  contestedArray->InsertNextValue(contested);
  for (vtkAbstractArray* array : std::initializer_list<vtkAbstractArray*>{
         idArray, nameArray, countArray, volumeArray, contestedArray })
  {
    fields->AddArray(array);
  }
}
}

bool vtkSlicemapVoxelizerBase::ComputeLabels(vtkPolyData* input, const vtkSlicemapGrid& grid,
  const int extent[6], vtkInformationVector* outputVector,
  vtkSlicemapOccupancyAllocation& occupancy, double updateStart)
{
  const double start = vtkTimerLog::GetUniversalTime();
  vtkSmartPointer<vtkDataArray> cellLabels;
  std::vector<vtkIdType> ids, labels, triangles;
  std::vector<std::string> names;
  vtkSmartPointer<vtkPolyData> surface;
  if (!this->LabelTable(input, cellLabels, ids, names))
  {
    return false;
  }
  this->ExtractTriangles(input, surface, triangles, cellLabels, &labels);
  // an input without points (an empty polydata, a composite of empty leaves) has no
  // vtkPoints: an empty set, so that its labels have no voxels instead of a crash
  vtkSmartPointer<vtkPoints> points = surface->GetPoints();
  if (!points)
  {
    points = vtkSmartPointer<vtkPoints>::New();
  }
  if (this->LabelSource == LABELS_COMPONENTS)
  {
    this->ComponentLabels(points, triangles, labels, ids, names);
  }
  if (!this->CheckPriority(ids))
  {
    return false;
  }
  this->AddStage("triangulate", vtkTimerLog::GetUniversalTime() - start);
  std::vector<vtkSlicemapLabelOverlap::Solid> solids(ids.size());
  std::vector<vtkSlicemapFractionPart> parts(this->GenerateVolumeFraction ? ids.size() : 0);
  for (size_t l = 0; l < parts.size(); ++l)
  {
    parts[l].Label = ids[l];
  }
  if (!this->ComputeSolids(points, triangles, Group(labels, ids), grid, extent, solids, parts))
  {
    this->ReportAbort();
    return false;
  }
  this->NumberOfTriangles = static_cast<vtkIdType>(triangles.size() / 3);
  this->NumberOfLabels = static_cast<vtkIdType>(ids.size());
  const double paintStart = vtkTimerLog::GetUniversalTime();
  if (this->TileSink) // the extent is the whole grid's (see CanProduceSubExtent)
  {
    const bool sent = this->StreamLabels(grid, extent, solids, ids, names, outputVector);
    this->AddStage("paint", vtkTimerLog::GetUniversalTime() - paintStart);
    return sent && this->FinishUpdate(updateStart);
  }
  this->FillLabelOutputs(grid, extent, solids, ids, names, outputVector, occupancy);
  this->AddStage("paint", vtkTimerLog::GetUniversalTime() - paintStart);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->AddAttributes(input, surface, triangles, grid, extent, output);
  this->AddLabelFractions(parts, solids, grid, extent, output);
  return this->FinishUpdate(updateStart);
}

void vtkSlicemapVoxelizerBase::ComponentLabels(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, std::vector<vtkIdType>& labels,
  std::vector<vtkIdType>& ids, std::vector<std::string>& names)
{
  // welded as the solid check welds: only when the point ids leave edges open
  const vtkSlicemapComponents::EdgeSurvey survey =
    vtkSlicemapComponents::SurveyEdges(points, triangles);
  labels = vtkSlicemapComponents::TriangleComponents(
    triangles, survey.Welded.empty() ? nullptr : &survey.Welded, points->GetNumberOfPoints());
  const vtkIdType count = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  for (vtkIdType k = 1; k <= count; ++k)
  {
    ids.push_back(k);
    names.push_back("component " + std::to_string(k));
  }
  for (vtkIdType& label : labels)
  {
    ++label;
  }
}

bool vtkSlicemapVoxelizerBase::CheckPriority(const std::vector<vtkIdType>& ids)
{
  if (this->OverlapPolicy != OVERLAP_PRIORITY)
  {
    return true;
  }
  for (vtkIdType label : this->LabelPriority)
  {
    if (!std::binary_search(ids.begin(), ids.end(), label))
    {
      vtkErrorMacro("LabelPriority names label " << label << ", which the input does not have ("
                                                 << ids.size() << " labels).");
      return false;
    }
  }
  return true;
}

void vtkSlicemapVoxelizerBase::FillLabelOutputs(const vtkSlicemapGrid& grid, const int extent[6],
  const std::vector<vtkSlicemapLabelOverlap::Solid>& solids, const std::vector<vtkIdType>& ids,
  const std::vector<std::string>& names, vtkInformationVector* outputVector,
  vtkSlicemapOccupancyAllocation& occupancy)
{
  const vtkSlicemapGrid block = grid.SubGrid(extent);
  // the claims (0, 1, 2) in Occupancy's array, then the union packed from them for the packed
  // output and the statistics, and unpacked back into Occupancy as 0/1
  std::vector<unsigned char> scratch;
  if (this->GenerateOccupancy)
  {
    occupancy.Start(block.NumberOfVoxels());
  }
  vtkUnsignedCharArray* occupied = occupancy.Finish();
  if (!occupied)
  {
    scratch.resize(static_cast<size_t>(block.NumberOfVoxels()));
  }
  unsigned char* claims = occupied ? occupied->GetPointer(0) : scratch.data();
  std::vector<vtkIdType> counts;
  vtkSmartPointer<vtkDataArray> labels = occupancy.TakeLabels();
  this->NumberOfContestedVoxels = vtkSlicemapLabelOverlap::Paint(grid, extent, solids,
    vtkSlicemapLabelOverlap::PaintOrder(this->OverlapPolicy, ids, solids, this->LabelPriority), ids,
    claims, counts, labels);
  vtkNew<vtkUnsignedIntArray> planes;
  planes->SetName("Slicemap");
  planes->SetNumberOfValues(block.NumberOfPlaneWords());
  uint32_t* words = reinterpret_cast<uint32_t*>(planes->GetPointer(0));
  block.Pack(claims, words);
  block.ClearPadding(words);
  const std::vector<double> none;
  this->ComputeStatistics(block, words, none, none);
  this->FillOutputs(grid, extent, planes, none, none, occupied, outputVector);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->GetPointData()->AddArray(labels);
  output->GetPointData()->SetActiveScalars("Labels");
  const double voxelVolume = grid.Spacing(0) * grid.Spacing(1) * grid.Spacing(2);
  AddLabelTable(
    output->GetFieldData(), ids, names, counts, voxelVolume, this->NumberOfContestedVoxels);
  std::copy(extent, extent + 6, this->ComputedExtent);
}

bool vtkSlicemapVoxelizerBase::StreamLabels(const vtkSlicemapGrid& grid, const int extent[6],
  const std::vector<vtkSlicemapLabelOverlap::Solid>& solids, const std::vector<vtkIdType>& ids,
  const std::vector<std::string>& names, vtkInformationVector* outputVector)
{
  std::string error;
  if (!this->TileSink->BeginGrid(grid, error))
  {
    vtkErrorMacro("The tile sink refused the grid: " << error);
    return false;
  }
  // slabs of whole z-slices, 8 at least (an OpenVDB leaf's depth, so that no
  // leaf spans two slabs), within the sink's bytes: up to 4 a label, 1 a claim
  const vtkIdType slice = static_cast<vtkIdType>(extent[1] - extent[0] + 1) *
    (extent[3] - extent[2] + 1) * (ids.empty() || ids.back() <= 255 ? 2 : 5);
  const vtkIdType limit = 4 * this->TileSink->MaximumTileWords;
  const int depth = limit > 0 ? static_cast<int>(std::max<vtkIdType>(1, limit / slice / 8) * 8)
                              : extent[5] - extent[4] + 1;
  const std::vector<size_t> order =
    vtkSlicemapLabelOverlap::PaintOrder(this->OverlapPolicy, ids, solids, this->LabelPriority);
  std::vector<vtkIdType> counts(ids.size() + 1, 0), slabCounts;
  std::vector<unsigned char> claims;
  this->NumberOfContestedVoxels = 0;
  for (int z = extent[4]; z <= extent[5]; z += depth)
  {
    const int slab[6] = { extent[0], extent[1], extent[2], extent[3], z,
      std::min(extent[5], z + depth - 1) };
    claims.resize(static_cast<size_t>(grid.SubGrid(slab).NumberOfVoxels()));
    vtkSmartPointer<vtkDataArray> labels;
    this->NumberOfContestedVoxels += vtkSlicemapLabelOverlap::Paint(
      grid, slab, solids, order, ids, claims.data(), slabCounts, labels);
    std::transform(
      counts.begin(), counts.end(), slabCounts.begin(), counts.begin(), std::plus<vtkIdType>());
    if (this->GetAbortExecute() || !this->TileSink->AddLabels(slab, labels, error))
    {
      if (!this->GetAbortExecute())
      {
        vtkErrorMacro("The tile sink refused the labels of slices " << slab[4] << " to " << slab[5]
                                                                    << ": " << error);
      }
      return false;
    }
  }
  this->SetOutputGeometry(grid, extent, outputVector);
  this->NumberOfOccupiedVoxels = std::accumulate(counts.begin() + 1, counts.end(), vtkIdType(0));
  const double voxelVolume = grid.Spacing(0) * grid.Spacing(1) * grid.Spacing(2);
  if (this->ResolvedMode == SOLID)
  {
    this->SolidVolume = voxelVolume * this->NumberOfOccupiedVoxels;
  }
  AddLabelTable(vtkImageData::GetData(outputVector, 0)->GetFieldData(), ids, names, counts,
    voxelVolume, this->NumberOfContestedVoxels);
  std::copy(extent, extent + 6, this->ComputedExtent);
  return true;
}

int vtkSlicemapVoxelizerBase::AnnouncedScalarType(vtkPolyData* input)
{
  // the largest label where it is known before RequestData (components are
  // counted there: announced as unsigned char)
  double largest = 0.0;
  if (this->LabelSource == LABELS_BLOCKS)
  {
    largest = static_cast<double>(this->BlockNames.size());
  }
  vtkDataArray* array = this->LabelSource == LABELS_CELL_ARRAY && input && this->LabelArrayName
    ? input->GetCellData()->GetArray(this->LabelArrayName)
    : nullptr;
  if (array && array->GetNumberOfComponents() == 1 && array->GetNumberOfTuples() > 0)
  {
    largest = array->GetRange(0)[1];
  }
  return vtkSlicemapLabelOverlap::LabelType(
    std::isfinite(largest) && largest > 0 ? static_cast<vtkIdType>(std::min(largest, 4e9)) : 0);
}
