// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// OpenVDB writer and reader: voxelized real meshes and synthetic volumes come
// back as the same vtkImageData (extent, origin, spacing, direction, array
// name, type and every value), in every grid type; a label grid keeps its
// table, a level set its band; bad input gives errors.
#include "SlicemapTestUtilities.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkShortArray.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapOpenVDBReader.h"
#include "vtkSlicemapOpenVDBWriter.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
using SlicemapTest::Expect;

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

// Write `image` and read it back; compare everything bit for bit.
void RoundTrip(vtkImageData* image, const std::string& path, int gridType, vtkIdType expectedActive,
  const std::string& what)
{
  vtkNew<vtkSlicemapOpenVDBWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->SetGridType(gridType);
  Expect(writer->Write() == 1, what + ": Write() succeeds");
  Expect(writer->GetNumberOfActiveVoxels() == expectedActive,
    what + ": writer's active voxels " + std::to_string(writer->GetNumberOfActiveVoxels()) +
      " == " + std::to_string(expectedActive));

  vtkNew<vtkSlicemapOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* back = reader->GetOutput();
  Expect(reader->GetWrittenBySlicemap(), what + ": metadata found");
  Expect(reader->GetNumberOfActiveVoxels() == expectedActive, what + ": reader's active voxels");
  Expect(std::string(reader->GetGridValueType()) == (gridType ? "float" : "bool"),
    what + ": grid value type " + reader->GetGridValueType());
  int e0[6], e1[6];
  image->GetExtent(e0);
  back->GetExtent(e1);
  Expect(std::memcmp(e0, e1, sizeof(e0)) == 0, what + ": extent");
  for (int a = 0; a < 3; ++a)
  {
    Expect(image->GetOrigin()[a] == back->GetOrigin()[a], what + ": origin bit for bit");
    Expect(image->GetSpacing()[a] == back->GetSpacing()[a], what + ": spacing bit for bit");
  }
  for (int i = 0; i < 9; ++i)
  {
    Expect(std::fabs(image->GetDirectionMatrix()->GetData()[i] -
             back->GetDirectionMatrix()->GetData()[i]) < 1e-15,
      what + ": direction");
  }
  vtkDataArray* a0 = image->GetPointData()->GetScalars();
  vtkDataArray* a1 = back->GetPointData()->GetScalars();
  Expect(a1 != nullptr, what + ": scalars read");
  if (!a1)
  {
    return;
  }
  Expect(std::string(a0->GetName()) == a1->GetName(), what + ": array name " + a1->GetName());
  Expect(
    a0->GetDataType() == a1->GetDataType(), what + ": array type " + a1->GetDataTypeAsString());
  Expect(a0->GetNumberOfTuples() == a1->GetNumberOfTuples(), what + ": value count");
  if (a0->GetDataType() == a1->GetDataType() && a0->GetNumberOfTuples() == a1->GetNumberOfTuples())
  {
    Expect(std::memcmp(a0->GetVoidPointer(0), a1->GetVoidPointer(0),
             a0->GetNumberOfTuples() * a0->GetDataTypeSize()) == 0,
      what + ": every value");
  }
  // World positions survive: the same point of both images is at the same place.
  double p0[3], p1[3];
  const vtkIdType last = image->GetNumberOfPoints() - 1;
  image->GetPoint(last, p0);
  back->GetPoint(last, p1);
  Expect(p0[0] == p1[0] && p0[1] == p1[1] && p0[2] == p1[2], what + ": world position of a point");
}

// What OpenVDB's vdb_print -l prints of `path` (empty without it).
std::string VdbPrint(const std::string& path)
{
  std::string text;
  if (FILE* pipe = popen(("vdb_print -l '" + path + "' 2>&1").c_str(), "r"))
  {
    char line[512];
    while (std::fgets(line, sizeof(line), pipe))
    {
      text += line;
    }
    pclose(pipe);
  }
  return text;
}

std::string ReadError(const std::string& file, const char* grid = nullptr)
{
  vtkNew<vtkSlicemapOpenVDBReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetGridName(grid);
  vtkNew<vtkTest::ErrorObserver> observer;
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->Update();
  Expect(reader->GetOutput()->GetNumberOfPoints() == 0, file + ": output left empty");
  return observer->GetErrorMessage();
}

std::string WriteError(
  vtkImageData* image, const std::string& file, int gridType = vtkSlicemapOpenVDBWriter::BOOL_GRID)
{
  vtkNew<vtkSlicemapOpenVDBWriter> writer;
  writer->SetFileName(file.c_str());
  writer->SetInputData(image);
  writer->SetGridType(gridType);
  vtkNew<vtkTest::ErrorObserver> observer;
  writer->AddObserver(vtkCommand::ErrorEvent, observer);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  Expect(writer->Write() == 0, file + ": Write() reports failure");
  return observer->GetErrorMessage();
}

// Voxelized real meshes: the GPU's solid bunny on an odd grid with clipping
// user bounds (the volume touches the border), the exact surface of the lion
// with default bounds. False when a mesh could not be read.
bool CheckVoxelizedMeshes(int argc, char* argv[], const std::string& dir)
{
  vtkSmartPointer<vtkPolyData> bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  vtkSmartPointer<vtkPolyData> lion = SlicemapTest::ReadCGALMesh(argc, argv, "lion");
  if (!bunny || !lion)
  {
    return false;
  }
  vtkNew<vtkSlicemapVoxelizer> gpu;
  gpu->SetFillRuleToParity();
  gpu->SetInputData(bunny);
  gpu->SetDimensions(61, 47, 53);
  double b[6];
  bunny->GetBounds(b);
  gpu->SetModelBounds(b[0] + 0.1 * (b[1] - b[0]), b[1], b[2], b[3], b[4], b[5] + 0.01);
  gpu->SetModeToSolid();
  gpu->Update();
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  exact->SetFillRuleToParity();
  exact->SetInputData(lion);
  exact->SetDimensions(72, 40, 56);
  exact->SetModeToSurface();
  exact->Update();
  for (auto* filter : { static_cast<vtkSlicemapVoxelizerBase*>(gpu.Get()),
         static_cast<vtkSlicemapVoxelizerBase*>(exact.Get()) })
  {
    vtkImageData* image = filter->GetOutput();
    const vtkIdType occupied = SlicemapTest::CountOccupied(image);
    Expect(occupied > 1000 && occupied == filter->GetNumberOfOccupiedVoxels(),
      "voxelized volume is not trivial");
    const std::string name = filter == gpu.Get() ? "bunny-solid" : "lion-surface";
    RoundTrip(image, dir + "/" + name + "-bool.vdb", vtkSlicemapOpenVDBWriter::BOOL_GRID, occupied,
      name + " bool");
    RoundTrip(image, dir + "/" + name + "-fog.vdb", vtkSlicemapOpenVDBWriter::FOG_GRID, occupied,
      name + " fog");
  }
  return true;
}

// Synthetic: a shifted extent, uneven spacing, a far origin, random shorts
// (seed 5; a third of them 0, some negative), an empty slab at the border.
// `nonzero` gets the number of values that are not 0.
vtkSmartPointer<vtkImageData> MakeSynthetic(vtkIdType& nonzero)
{
  auto synthetic = vtkSmartPointer<vtkImageData>::New();
  synthetic->SetExtent(-3, 20, 5, 17, 2, 9);
  synthetic->SetSpacing(0.25, 0.5, 1.5);
  synthetic->SetOrigin(-10.125, 3.3, 1e6 + 0.1);
  vtkNew<vtkShortArray> values;
  values->SetName("label");
  values->SetNumberOfTuples(synthetic->GetNumberOfPoints());
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(5);
  nonzero = 0;
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    random->Next();
    const double r = random->GetValue();
    short v = r < 1.0 / 3.0 ? 0 : static_cast<short>(std::floor((r - 0.5) * 2000.0));
    if (i < 24 * 13)
    {
      v = 0; // the first z slab is empty
    }
    values->SetValue(i, v);
    nonzero += v != 0;
  }
  synthetic->GetPointData()->SetScalars(values);
  return synthetic;
}

// A rotated copy of `synthetic`: world positions survive through an affine map.
void CheckRotated(vtkImageData* synthetic, const std::string& dir)
{
  vtkNew<vtkImageData> rotated;
  rotated->DeepCopy(synthetic);
  const double c = 0.6, s = 0.8;
  const double direction[9] = { c, -s, 0, s, c, 0, 0, 0, 1 };
  rotated->SetDirectionMatrix(direction);
  const std::string path = dir + "/rotated.vdb";
  vtkNew<vtkSlicemapOpenVDBWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(rotated);
  writer->SetGridTypeToFog();
  Expect(writer->Write() == 1, "rotated: written");
  vtkNew<vtkSlicemapOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* back = reader->GetOutput();
  double worst = 0;
  for (vtkIdType i = 0; i < rotated->GetNumberOfPoints(); i += 97)
  {
    double p0[3], p1[3];
    rotated->GetPoint(i, p0);
    back->GetPoint(i, p1);
    for (int a = 0; a < 3; ++a)
    {
      worst = std::max(worst, std::fabs(p0[a] - p1[a]) / (1.0 + std::fabs(p0[a])));
    }
  }
  Expect(
    worst < 1e-14, "rotated: world positions within 1e-14 relative, got " + std::to_string(worst));
  vtkDataArray* values = synthetic->GetPointData()->GetScalars();
  Expect(back->GetPointData()->GetScalars() &&
      std::memcmp(back->GetPointData()->GetScalars()->GetVoidPointer(0), values->GetVoidPointer(0),
        values->GetNumberOfTuples() * sizeof(short)) == 0,
    "rotated: every value");
}

// A label grid: values above 255 in an Int32Grid named "labels", the array
// type and the table back; a voxelizer's output written dense, not from its
// tiles; float and negative labels refused.
void CheckLabelGridErrors(
  vtkImageData* synthetic, const std::string& dir, vtkSlicemapOpenVDBWriter* writer);

void CheckLabelGrid(vtkImageData* synthetic, const std::string& dir)
{
  vtkNew<vtkImageData> labels;
  labels->CopyStructure(synthetic);
  vtkNew<vtkUnsignedShortArray> values;
  values->SetName("Labels");
  values->SetNumberOfTuples(labels->GetNumberOfPoints());
  vtkIdType nonzero = 0;
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    values->SetValue(i, static_cast<unsigned short>((i * 7) % 3 == 0 ? 0 : (i * 13) % 700));
    nonzero += values->GetValue(i) != 0;
  }
  labels->GetPointData()->SetScalars(values);
  const std::string path = dir + "/labels.vdb";
  const std::string table = R"({"labels": [{"id": 1, "name": "a"}], "contested_voxels": 0})";
  vtkNew<vtkSlicemapOpenVDBWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(labels);
  writer->SetGridTypeToLabels();
  writer->SetLabelTable(table.c_str());
  Expect(writer->Write() == 1 && writer->GetNumberOfActiveVoxels() == nonzero, "labels: written");
  vtkNew<vtkSlicemapOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkDataArray* back = reader->GetOutput()->GetPointData()->GetScalars();
  Expect(std::string(reader->GetGridValueType()) == "int32", "labels: an int32 grid");
  Expect(std::string(reader->GetLabelTable()) == table, "labels: the table as metadata");
  Expect(back && std::string(back->GetName()) == "Labels" &&
      back->GetDataType() == VTK_UNSIGNED_SHORT &&
      std::memcmp(back->GetVoidPointer(0), values->GetVoidPointer(0),
        values->GetNumberOfTuples() * sizeof(unsigned short)) == 0,
    "labels: Labels (a table was written), unsigned short, every value");
  vtkFieldData* fields = reader->GetOutput()->GetFieldData();
  auto* names = vtkStringArray::SafeDownCast(fields->GetAbstractArray("LabelNames"));
  vtkDataArray* ids = fields->GetArray("LabelIds");
  vtkDataArray* contested = fields->GetArray("ContestedVoxels");
  Expect(ids && ids->GetNumberOfTuples() == 1 && ids->GetTuple1(0) == 1 && names &&
      names->GetValue(0) == "a" && contested && contested->GetTuple1(0) == 0 &&
      !fields->GetArray("LabelVoxelCounts"),
    "labels: the table in field data, the columns it has");
  CheckLabelGridErrors(synthetic, dir, writer);
}

// A label grid's bad table fails its read; a voxelizer's dense output is
// written; negative and float labels are refused.
void CheckLabelGridErrors(
  vtkImageData* synthetic, const std::string& dir, vtkSlicemapOpenVDBWriter* writer)
{
  writer->SetLabelTable("[1, 2]");
  Expect(writer->Write() == 1, "labels: any string is written");
  vtkNew<vtkTest::ErrorObserver> badTable;
  vtkNew<vtkSlicemapOpenVDBReader> rereader;
  rereader->AddObserver(vtkCommand::ErrorEvent, badTable);
  rereader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, badTable);
  rereader->SetFileName(writer->GetFileName());
  rereader->Update();
  Expect(badTable->GetErrorMessage().find("label table is not a JSON object") != std::string::npos,
    "labels: a bad table is named: " + badTable->GetErrorMessage());

  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkSlicemapExactVoxelizer> voxelizer;
  voxelizer->SetInputConnection(sphere->GetOutputPort());
  voxelizer->SetDimensions(20, 20, 20);
  voxelizer->SetModeToSolid();
  writer->SetInputConnection(voxelizer->GetOutputPort());
  writer->SetFileName((dir + "/labels-voxelized.vdb").c_str());
  Expect(writer->Write() == 1 &&
      writer->GetNumberOfActiveVoxels() == voxelizer->GetNumberOfOccupiedVoxels() &&
      voxelizer->GetOutput()->GetPointData()->GetScalars(),
    "labels: a voxelizer's dense output written");

  vtkNew<vtkSlicemapOpenVDBWriter> bad;
  bad->SetGridTypeToLabels();
  bad->SetFileName((dir + "/labels-bad.vdb").c_str());
  vtkNew<vtkTest::ErrorObserver> observer;
  bad->AddObserver(vtkCommand::ErrorEvent, observer);
  bad->SetInputData(synthetic); // shorts, some negative
  Expect(bad->Write() == 0 && Contains(observer->GetErrorMessage(), "do not fit"),
    "labels: negative values refused");
  vtkNew<vtkImageData> floats;
  floats->CopyStructure(synthetic);
  vtkNew<vtkFloatArray> f;
  f->SetNumberOfTuples(floats->GetNumberOfPoints());
  f->Fill(1.5);
  floats->GetPointData()->SetScalars(f);
  bad->SetInputData(floats);
  Expect(bad->Write() == 0 && Contains(observer->GetErrorMessage(), "integers, not float"),
    "labels: float values refused");
}

// Bad input: clear errors, no crash, nothing half-read or half-written.
// A narrow-band level set: the distances to a sphere on cubic voxels,
// clamped to 3 voxels, come back bit for bit (the band active, the rest at
// -/+ the clamp); beside an unsigned char Occupancy as the active scalars the
// writer takes the SignedDistance array; OpenVDB's vdb_print sees a level set.
void CheckLevelSet(const std::string& dir)
{
  const double h = 0.05;
  const float band = static_cast<float>(3 * h);
  vtkNew<vtkImageData> image;
  image->SetExtent(-2, 37, 0, 39, 1, 40);
  image->SetOrigin(-0.9, -1.0, -1.05);
  image->SetSpacing(h, h, h);
  vtkNew<vtkFloatArray> distance;
  distance->SetName("SignedDistance");
  distance->SetNumberOfTuples(image->GetNumberOfPoints());
  vtkIdType inBand = 0;
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    const float d = static_cast<float>(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 0.6);
    distance->SetValue(i, std::max(-band, std::min(band, d)));
    inBand += std::fabs(d) < band;
  }
  image->GetPointData()->SetScalars(distance);
  const std::string path = dir + "/level-set.vdb";
  RoundTrip(image, path, vtkSlicemapOpenVDBWriter::LEVEL_SET_GRID, inBand, "level set");
  Expect(Contains(VdbPrint(path), "level set"), "vdb_print names the class: " + VdbPrint(path));

  vtkNew<vtkImageData> both;
  both->DeepCopy(image);
  vtkNew<vtkUnsignedCharArray> occupancy;
  occupancy->SetName("Occupancy");
  occupancy->SetNumberOfTuples(both->GetNumberOfPoints());
  for (vtkIdType i = 0; i < both->GetNumberOfPoints(); ++i)
  {
    occupancy->SetValue(i, distance->GetValue(i) < 0 ? 1 : 0);
  }
  both->GetPointData()->AddArray(occupancy);
  both->GetPointData()->SetActiveScalars("Occupancy");
  vtkNew<vtkSlicemapOpenVDBWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(both);
  writer->SetGridTypeToLevelSet();
  Expect(writer->Write() == 1 && writer->GetNumberOfActiveVoxels() == inBand,
    "level set: SignedDistance beside the active Occupancy");

  vtkNew<vtkImageData> stretched;
  stretched->DeepCopy(image);
  stretched->SetSpacing(h, h, 2 * h);
  vtkNew<vtkSlicemapOpenVDBWriter> warned;
  warned->SetFileName((dir + "/stretched.vdb").c_str());
  warned->SetInputData(stretched);
  warned->SetGridTypeToLevelSet();
  vtkNew<vtkTest::ErrorObserver> observer;
  warned->AddObserver(vtkCommand::WarningEvent, observer);
  Expect(warned->Write() == 1 && Contains(observer->GetWarningMessage(), "not cubes"),
    "level set on non-cubic voxels written, with a warning");
  stretched->GetPointData()->RemoveArray("SignedDistance");
  stretched->GetPointData()->SetScalars(occupancy);
  stretched->SetSpacing(h, h, h);
  Expect(Contains(WriteError(
                    stretched, dir + "/no-distance.vdb", vtkSlicemapOpenVDBWriter::LEVEL_SET_GRID),
           "float or double"),
    "level set of occupancy refused");
}

void CheckBadInput(vtkImageData* synthetic, const std::string& dir)
{
  Expect(Contains(ReadError(dir + "/no-such-file.vdb"), "no-such-file.vdb"), "missing file");
  const std::string text = dir + "/not-a-vdb.vdb";
  std::ofstream(text) << "this is not an OpenVDB file\n";
  Expect(Contains(ReadError(text), "Cannot read"), "not an OpenVDB file");
  Expect(Contains(ReadError(dir + "/synthetic-fog.vdb", "nope"), "no grid named 'nope'"),
    "unknown grid name lists the grids");
  vtkNew<vtkImageData> vectors;
  vectors->SetDimensions(4, 4, 4);
  vtkNew<vtkFloatArray> v3;
  v3->SetName("v");
  v3->SetNumberOfComponents(3);
  v3->SetNumberOfTuples(64);
  v3->Fill(1.0);
  vectors->GetPointData()->SetScalars(v3);
  Expect(Contains(WriteError(vectors, dir + "/vectors.vdb"), "3 components"),
    "multi-component array refused");
  vtkNew<vtkImageData> flat;
  flat->DeepCopy(synthetic);
  flat->SetSpacing(1, 0, 1);
  Expect(Contains(WriteError(flat, dir + "/flat.vdb"), "spacing"), "zero spacing refused");
  vtkNew<vtkImageData> bare;
  bare->SetDimensions(4, 4, 4);
  Expect(Contains(WriteError(bare, dir + "/bare.vdb"), "no point scalars"), "no scalars");
  Expect(Contains(WriteError(synthetic, dir + "/no-such-folder/x.vdb"), "Cannot write"),
    "unwritable path");
}
}

int TestSlicemapOpenVDBRoundTrip(int argc, char* argv[])
{
  char* tempDir =
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary");
  const std::string dir = tempDir;
  delete[] tempDir;
  if (!CheckVoxelizedMeshes(argc, argv, dir))
  {
    return EXIT_FAILURE;
  }
  vtkIdType nonzero = 0;
  const vtkSmartPointer<vtkImageData> synthetic = MakeSynthetic(nonzero);
  RoundTrip(synthetic, dir + "/synthetic-fog.vdb", vtkSlicemapOpenVDBWriter::FOG_GRID, nonzero,
    "synthetic fog");
  CheckRotated(synthetic, dir);
  CheckLabelGrid(synthetic, dir);
  CheckLevelSet(dir);
  CheckBadInput(synthetic, dir);
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
