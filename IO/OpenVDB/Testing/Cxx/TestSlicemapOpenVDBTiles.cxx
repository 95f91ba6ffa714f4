// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The .vdb built from a voxelizer's packed tiles (vtkSlicemapOpenVDBWriter
// fed by the voxelizer, StreamFromVoxelizer on) holds exactly the voxels of
// the dense write of its occupancy: real and random meshes, every mode and
// slicing axis, GPU (with tiles of 20 columns, so that leaves straddle them)
// and exact, bool and fog grids, wholly set 128^3 regions, fog grids of
// volume fractions and level sets of signed distances tile by tile, the
// nonzero fill rule,
// vtkSlicemapAutoVoxelizer (the sink passed to its backend), label grids from slabs of labels;
// OpenVDB's vdb_print counts the same active voxels; the memory check judges the output asked for
// (a dense write of a refused volume fails);
// into tiles the voxelizer reports progress per tile and AbortExecute stops it.
#include "SlicemapRandomShapes.h"
#include "SlicemapTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkSlicemapAutoVoxelizer.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapGPUVoxelizer.h"
#include "vtkSlicemapOpenVDBReader.h"
#include "vtkSlicemapOpenVDBWriter.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkTestErrorObserver.h"
#include "vtkTestUtilities.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Expect;

// The values, active count and label table (JSON) of a written grid, its
// VTK type in `type`.
std::vector<double> ReadBack(
  const std::string& path, vtkIdType& active, std::string* table = nullptr, int* type = nullptr)
{
  vtkNew<vtkSlicemapOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  active = reader->GetNumberOfActiveVoxels();
  std::vector<double> values;
  vtkDataArray* scalars = reader->GetOutput()->GetPointData()->GetScalars();
  if (table)
  {
    *table = reader->GetLabelTable();
    *type = scalars ? scalars->GetDataType() : -1;
  }
  for (vtkIdType i = 0; scalars && i < scalars->GetNumberOfTuples(); ++i)
  {
    values.push_back(scalars->GetTuple1(i));
  }
  return values;
}

// Active voxels as OpenVDB's own vdb_print counts them; -1 without it.
long long PrintedActiveVoxels(const std::string& path)
{
  FILE* pipe = popen(("vdb_print -l '" + path + "' 2>/dev/null").c_str(), "r");
  if (!pipe)
  {
    return -1;
  }
  long long count = -1;
  char line[512];
  while (std::fgets(line, sizeof(line), pipe))
  {
    const std::string text(line);
    const std::string key = "Number of active voxels:";
    if (text.find(key) != std::string::npos)
    {
      std::string digits;
      for (char c : text.substr(text.find(key) + key.size()))
      {
        if (c >= '0' && c <= '9')
        {
          digits += c;
        }
      }
      count = digits.empty() ? -1 : std::stoll(digits);
    }
  }
  pclose(pipe);
  return count;
}

// Write `voxelizer` dense and from its tiles (of at most `tileMiB` MiB);
// both must read back the same.
void CompareWrites(vtkSlicemapVoxelizerBase* voxelizer, int gridType, const std::string& dir,
  const std::string& what, int tileMiB = 1)
{
  const std::string dense = dir + "/SlicemapTilesDense.vdb", tiles = dir + "/SlicemapTiles.vdb";
  vtkNew<vtkSlicemapOpenVDBWriter> writer;
  writer->SetInputConnection(voxelizer->GetOutputPort());
  writer->SetGridType(gridType);
  writer->SetTileMemoryLimit(tileMiB); // 1: labels in slabs of 8 slices on CheckLabels' grid
  writer->SetFileName(dense.c_str());
  writer->StreamFromVoxelizerOff();
  Expect(writer->Write() == 1, what + ": dense write");
  const vtkIdType occupied = voxelizer->GetNumberOfOccupiedVoxels();
  writer->StreamFromVoxelizerOn();
  writer->SetFileName(tiles.c_str());
  Expect(writer->Write() == 1, what + ": write from tiles");
  Expect(voxelizer->GetOutput()->GetPointData()->GetScalars() == nullptr,
    what + ": no dense volume allocated");
  Expect(voxelizer->GetNumberOfOccupiedVoxels() == occupied, what + ": occupied voxels counted");
  vtkIdType denseActive = 0, tilesActive = 0;
  std::string denseTable, tilesTable;
  int denseType = 0, tilesType = 0;
  const std::vector<double> a = ReadBack(dense, denseActive, &denseTable, &denseType),
                            b = ReadBack(tiles, tilesActive, &tilesTable, &tilesType);
  Expect(!a.empty() && a == b, what + ": same voxels");
  Expect(denseTable == tilesTable && denseType == tilesType,
    what + ": same label table and type: " + tilesTable);
  if (gridType == vtkSlicemapOpenVDBWriter::LABEL_GRID)
  {
    const std::string contested =
      "\"contested_voxels\":" + std::to_string(voxelizer->GetNumberOfContestedVoxels());
    Expect(tilesTable.find(contested) != std::string::npos &&
        tilesTable.find("\"voxels\":") != std::string::npos,
      what + ": the table of the voxelizer's labels (" + contested + ")");
  }
  Expect(denseActive == occupied && tilesActive == occupied,
    what + ": active voxels " + std::to_string(tilesActive) + " == " + std::to_string(occupied));
  Expect(writer->GetNumberOfActiveVoxels() == occupied, what + ": writer's count");
  Expect(PrintedActiveVoxels(tiles) == occupied, what + ": vdb_print's count");
  voxelizer->Update();
  Expect(voxelizer->GetOutput()->GetPointData()->GetScalars() != nullptr,
    what + ": the next update builds the dense output again");
}

// The GPU filter (tiles of 20 columns, so that leaves straddle them) or the
// exact one.
vtkSmartPointer<vtkSlicemapVoxelizerBase> NewVoxelizer(bool gpu)
{
  if (!gpu)
  {
    return vtkSmartPointer<vtkSlicemapExactVoxelizer>::New();
  }
  vtkNew<vtkSlicemapVoxelizer> voxelizer;
  voxelizer->GetGPUVoxelizer()->SetTileSizeLimit(20);
  return voxelizer.Get();
}

void CheckMeshes(const std::vector<vtkSmartPointer<vtkPolyData>>& meshes, const std::string& dir)
{
  const char* names[] = { "surface", "solid", "conservative" };
  for (size_t m = 0; m < meshes.size(); ++m)
  {
    for (int backend = 0; backend < 2; ++backend)
    {
      for (int mode = 0; mode < 3; ++mode)
      {
        for (int axis = 0; axis < 3; ++axis)
        {
          vtkSmartPointer<vtkSlicemapVoxelizerBase> voxelizer = NewVoxelizer(backend == 0);
          voxelizer->SetInputData(meshes[m]);
          voxelizer->SetDimensions(37, 45, 70);
          voxelizer->SetMode(mode);
          voxelizer->SetFillRuleToParity();
          voxelizer->SetSlicingAxis(axis);
          CompareWrites(voxelizer, (mode + axis) % 2, dir,
            "mesh " + std::to_string(m) + (backend ? " exact " : " GPU ") + names[mode] + " axis " +
              std::to_string(axis));
        }
      }
    }
  }
}

// A solid with wholly set 128^3 regions (one tile of a level-2 node each, when
// a tile of columns holds the region) and regions that tiles of 1 MiB cut.
void CheckLargeSolid(const std::string& dir)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(-1.0, 1.3, -1.2, 1.0, -0.9, 1.1);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(cube->GetOutputPort());
  for (const int tileMiB : { 1, 512 })
  {
    {
      const int axis = tileMiB == 1 ? 0 : 1;
      vtkNew<vtkSlicemapExactVoxelizer> voxelizer;
      voxelizer->SetInputConnection(triangles->GetOutputPort());
      voxelizer->SetDimensions(300, 290, 280);
      voxelizer->SetModeToSolid();
      voxelizer->SetSlicingAxis(axis);
      CompareWrites(voxelizer,
        tileMiB == 1 ? vtkSlicemapOpenVDBWriter::FOG_GRID : vtkSlicemapOpenVDBWriter::BOOL_GRID,
        dir,
        "300 x 290 x 280 box, axis " + std::to_string(axis) + ", tiles of " +
          std::to_string(tileMiB) + " MiB",
        tileMiB);
    }
  }
}

// An array of values (`name`, GridType `gridType`) written from the
// voxelizer tile by tile (tiles of 1 MiB, each a few columns) and from its
// dense output: the same voxels, values (to 1e-12) and active count, that of
// the dense array's voxels the grid keeps (`kept`).
template <typename Keep>
void CompareValueWrites(vtkSlicemapVoxelizerBase* voxelizer, const char* name, int gridType,
  Keep kept, const std::string& dir, const std::string& what)
{
  const std::string dense = dir + "/SlicemapValuesDense.vdb", tiles = dir + "/SlicemapValues.vdb";
  vtkNew<vtkSlicemapOpenVDBWriter> writer;
  writer->SetInputConnection(voxelizer->GetOutputPort());
  writer->SetGridType(gridType);
  writer->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
  writer->SetTileMemoryLimit(1);
  writer->SetFileName(dense.c_str());
  writer->StreamFromVoxelizerOff();
  Expect(writer->Write() == 1, what + ": dense write");
  vtkDataArray* array = voxelizer->GetOutput()->GetPointData()->GetArray(name);
  vtkIdType expected = 0;
  for (vtkIdType i = 0; array && i < array->GetNumberOfTuples(); ++i)
  {
    expected += kept(array->GetTuple1(i));
  }
  writer->StreamFromVoxelizerOn();
  writer->SetFileName(tiles.c_str());
  Expect(writer->Write() == 1, what + ": write from tiles");
  Expect(voxelizer->GetOutput()->GetPointData()->GetArray(name) == nullptr,
    what + ": no dense volume allocated");
  vtkIdType denseActive = 0, tilesActive = 0;
  const std::vector<double> a = ReadBack(dense, denseActive), b = ReadBack(tiles, tilesActive);
  // a tile's fractions are sums over the tile's extent, the dense volume's
  // over the grid's: the same values up to rounding
  bool same = !a.empty() && a.size() == b.size();
  for (size_t i = 0; same && i < a.size(); ++i)
  {
    same = std::fabs(a[i] - b[i]) <= 1e-12;
  }
  Expect(same, what + ": same values");
  Expect(denseActive == expected && tilesActive == expected,
    what + ": active voxels " + std::to_string(tilesActive) + " == " + std::to_string(expected));
}

// Fractions into a fog grid tile by tile, on both backends and two axes (a
// tile's columns along x too).
void CheckFractions(vtkPolyData* bunny, const std::string& dir)
{
  for (int axis : { 0, 2 })
  {
    for (int backend = 0; backend < 2; ++backend)
    {
      vtkSmartPointer<vtkSlicemapVoxelizerBase> voxelizer = NewVoxelizer(backend == 0);
      voxelizer->SetInputData(bunny);
      voxelizer->SetDimensions(47, 45, 39);
      voxelizer->SetModeToSolid();
      voxelizer->SetSlicingAxis(axis);
      voxelizer->GenerateVolumeFractionOn();
      CompareValueWrites(
        voxelizer, "VolumeFraction", vtkSlicemapOpenVDBWriter::FOG_GRID,
        [](double v) { return v != 0.0; }, dir,
        std::string("fractions, ") + (backend ? "exact" : "GPU") + ", axis " +
          std::to_string(axis));
    }
  }
}

// Distances into a narrow-band level set tile by tile: the band of K h
// active, the rest signed by flood fill, as the dense write gives them.
void CheckDistances(vtkPolyData* bunny, const std::string& dir)
{
  for (int axis : { 1, 2 })
  {
    vtkNew<vtkSlicemapExactVoxelizer> voxelizer;
    voxelizer->SetInputData(bunny);
    voxelizer->SetDimensions(41, 40, 33);
    voxelizer->SetModeToSolid();
    voxelizer->SetSlicingAxis(axis);
    voxelizer->GenerateSignedDistanceOn();
    voxelizer->SetDistanceBand(2.5);
    voxelizer->Update();
    const double* spacing = voxelizer->GetOutput()->GetSpacing();
    const double clamp = static_cast<float>(2.5 * std::max({ spacing[0], spacing[1], spacing[2] }));
    CompareValueWrites(
      voxelizer, "SignedDistance", vtkSlicemapOpenVDBWriter::LEVEL_SET_GRID,
      [clamp](double v) { return std::fabs(v) < clamp; }, dir,
      "distances, axis " + std::to_string(axis));
  }
}

// Labels into a label grid from slabs (of 8 slices here: a TileMemoryLimit of
// 1 MiB) read back as the dense write of the voxelizer's Labels, with its
// table and type, under every overlap policy, on both backends, for labels
// of a cell array up to 1 + 137 * regions (unsigned short beyond 255).
void CheckLabels(const std::string& dir)
{
  vtkNew<vtkPolyDataConnectivityFilter> regions;
  regions->SetInputData(SlicemapTest::RandomOverlappingScene(5));
  regions->SetExtractionModeToAllRegions();
  regions->ColorRegionsOn();
  regions->Update();
  vtkNew<vtkPolyData> scene;
  scene->ShallowCopy(regions->GetOutput());
  // a cell's region: that of its first point (VTK 9.1 colours points only)
  vtkDataArray* region = scene->GetPointData()->GetArray("RegionId");
  vtkNew<vtkIntArray> part;
  part->SetName("Part");
  for (vtkIdType c = 0; c < scene->GetNumberOfCells(); ++c)
  {
    const int id = static_cast<int>(region->GetTuple1(scene->GetCell(c)->GetPointId(0)));
    part->InsertNextValue(1 + 137 * id);
  }
  scene->GetCellData()->AddArray(part);
  const char* policies[] = { "last", "first", "smallest", "priority" };
  for (int backend = 0; backend < 2; ++backend)
  {
    for (int policy = 0; policy < 4; ++policy)
    {
      vtkSmartPointer<vtkSlicemapVoxelizerBase> voxelizer;
      if (backend == 0)
      {
        voxelizer = vtkSmartPointer<vtkSlicemapVoxelizer>::New();
      }
      else
      {
        voxelizer = vtkSmartPointer<vtkSlicemapExactVoxelizer>::New();
      }
      voxelizer->SetInputData(scene);
      voxelizer->SetDimensions(190, 170, 61);
      voxelizer->SetModeToSolid();
      voxelizer->SetLabelSourceToCellArray();
      voxelizer->SetLabelArrayName("Part");
      voxelizer->SetOverlapPolicy(policy);
      voxelizer->AddLabelPriority(1 + 137);
      CompareWrites(voxelizer, vtkSlicemapOpenVDBWriter::LABEL_GRID, dir,
        std::string(backend ? "exact" : "GPU") + " labels, overlap " + policies[policy]);
      Expect(voxelizer->GetNumberOfContestedVoxels() > 0 && voxelizer->GetNumberOfLabels() > 2,
        "the scene's parts overlap");
    }
  }
}

// The refusal names the output's need: a dense 65536^2 x 64 volume is
// refused, the same grid into tiles is not.
void CheckMemory(const std::string& dir)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkSlicemapVoxelizer> voxelizer;
  voxelizer->SetFillRuleToParity();
  voxelizer->SetInputData(empty);
  voxelizer->SetDimensions(65536, 65536, 64);
  voxelizer->SetModelBounds(0, 1, 0, 1, 0, 1);
  vtkNew<vtkTest::ErrorObserver> errors;
  voxelizer->AddObserver(vtkCommand::ErrorEvent, errors);
  voxelizer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  voxelizer->AddObserver(vtkCommand::WarningEvent, errors);
  voxelizer->Update();
  const std::string message = errors->GetErrorMessage();
  Expect(message.find("MiB") != std::string::npos &&
      message.find("the dense volume (262144 MiB)") != std::string::npos,
    "dense refusal names the dense volume: " + message);
  errors->Clear();
  vtkNew<vtkSlicemapOpenVDBWriter> writer;
  writer->SetInputConnection(voxelizer->GetOutputPort());
  writer->SetFileName((dir + "/SlicemapTilesLarge.vdb").c_str());
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  Expect(writer->Write() == 1, "the same grid into tiles is not refused");
  // (not read back: the reader would build the dense 256 GiB image)
  Expect(writer->GetNumberOfActiveVoxels() == 0 &&
      PrintedActiveVoxels(dir + "/SlicemapTilesLarge.vdb") == 0,
    "an empty 65536^2 x 64 grid");
  // the dense write of the refused volume fails (vtkWriter alone would say 1)
  const std::string refused = dir + "/SlicemapTilesRefused.vdb";
  std::remove(refused.c_str());
  writer->StreamFromVoxelizerOff();
  writer->SetFileName(refused.c_str());
  Expect(writer->Write() == 0 &&
      errors->GetErrorMessage().find("the input failed to update") != std::string::npos,
    "a dense write of a failed voxelizer fails: " + errors->GetErrorMessage());
  Expect(!std::ifstream(refused).good(), "and leaves no file");
}

// The voxelizer's progress while it streams tiles, aborted at event AbortAt (0: never).
struct ProgressLog
{
  std::vector<double> Values;
  size_t AbortAt = 0;
  static void Record(vtkObject* caller, unsigned long, void* self, void*)
  {
    ProgressLog& log = *static_cast<ProgressLog*>(self);
    vtkAlgorithm* algorithm = vtkAlgorithm::SafeDownCast(caller);
    log.Values.push_back(algorithm->GetProgress());
    if (log.Values.size() == log.AbortAt)
    {
      algorithm->AbortExecuteOn();
    }
  }
};

// Into tiles, ProgressEvent comes after each tile (6 tiles of at most 20 x 20
// columns here), rising; AbortExecute fails the write, names the abort and
// leaves no file.
void CheckProgressAndAbort(vtkPolyData* mesh, const std::string& dir)
{
  vtkNew<vtkSlicemapVoxelizer> voxelizer;
  voxelizer->SetFillRuleToParity();
  voxelizer->GetGPUVoxelizer()->SetTileSizeLimit(20);
  voxelizer->SetInputData(mesh);
  voxelizer->SetDimensions(37, 45, 70);
  voxelizer->SetModeToSolid();
  ProgressLog log;
  vtkNew<vtkCallbackCommand> record;
  record->SetCallback(ProgressLog::Record);
  record->SetClientData(&log);
  voxelizer->AddObserver(vtkCommand::ProgressEvent, record);
  const std::string path = dir + "/SlicemapTilesAborted.vdb";
  std::remove(path.c_str());
  vtkNew<vtkSlicemapOpenVDBWriter> writer;
  writer->SetInputConnection(voxelizer->GetOutputPort());
  writer->SetFileName(path.c_str());
  Expect(writer->Write() == 1, "streamed write with a progress observer");
  const size_t tileEvents = static_cast<size_t>(std::count_if(
    log.Values.begin(), log.Values.end(), [](double v) { return v > 0.1 && v < 1.0; }));
  Expect(tileEvents >= 6 && std::is_sorted(log.Values.begin(), log.Values.end()) &&
      log.Values.back() == 1.0,
    "progress per tile, rising to 1: " + std::to_string(tileEvents) + " tile events");
  std::remove(path.c_str());
  log.Values.clear();
  log.AbortAt = 3; // the executive's 0, the base's 0.1, the first tile
  vtkNew<vtkTest::ErrorObserver> errors;
  voxelizer->AddObserver(vtkCommand::ErrorEvent, errors);
  voxelizer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  voxelizer->Modified();
  Expect(writer->Write() == 0, "an aborted stream fails the write");
  Expect(
    log.Values.size() == 3, "no progress after the abort: " + std::to_string(log.Values.size()));
  Expect(errors->GetErrorMessage().find("aborted (AbortExecute)") != std::string::npos,
    "the error names the abort: " + errors->GetErrorMessage());
  Expect(!std::ifstream(path).good(), "an aborted write leaves no file");
}
}

int TestSlicemapOpenVDBTiles(int argc, char* argv[])
{
  char* tempDir =
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary");
  const std::string dir = tempDir;
  delete[] tempDir;
  vtkSmartPointer<vtkPolyData> bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  if (!bunny)
  {
    return EXIT_FAILURE;
  }
  CheckMeshes({ bunny, SlicemapTest::RandomUnion(7) }, dir);

  // the nonzero fill rule's winding path, into tiles
  vtkNew<vtkSlicemapVoxelizer> nonzero;
  nonzero->GetGPUVoxelizer()->SetTileSizeLimit(20);
  nonzero->SetInputData(SlicemapTest::RandomOverlappingScene(3));
  nonzero->SetDimensions(41, 33, 50);
  nonzero->SetModeToSolid();
  nonzero->SetFillRuleToNonZero();
  CompareWrites(nonzero, vtkSlicemapOpenVDBWriter::BOOL_GRID, dir, "nonzero solid");

  // the writer's tile sink set on vtkSlicemapAutoVoxelizer reaches the backend it runs
  vtkNew<vtkSlicemapAutoVoxelizer> chosen;
  chosen->SetFillRuleToParity();
  chosen->SetInputData(bunny);
  chosen->SetDimensions(40, 44, 36);
  chosen->SetModeToSolid();
  CompareWrites(chosen, vtkSlicemapOpenVDBWriter::BOOL_GRID, dir,
    std::string("auto backend (") +
      (chosen->GetResolvedBackend() == chosen->GPU ? "GPU" : "exact") + ") solid");

  CheckLargeSolid(dir);
  CheckFractions(bunny, dir);
  CheckDistances(bunny, dir);
  CheckLabels(dir);
  CheckMemory(dir);
  CheckProgressAndAbort(bunny, dir);
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
