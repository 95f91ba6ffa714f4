// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Bad input gets a clear error (or, for empty input, a warning and an empty
// volume) before any allocation; nothing crashes. Files: every format empty,
// truncated and garbage, through its reader into the filter; flat and
// degenerate meshes with default bounds; bounds that miss or are inverted.
#include "SlicemapTestUtilities.h"

#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSlicemapOFFReader.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"
#include "vtkTestUtilities.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>

namespace
{
using SlicemapTest::Expect;

// Update and return the error (or warning) text the filter reported.
std::string Run(vtkSlicemapVoxelizer* filter, bool warning = false)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  const unsigned long event = warning ? vtkCommand::WarningEvent : vtkCommand::ErrorEvent;
  filter->AddObserver(event, observer);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->Update();
  filter->RemoveObservers(event);
  filter->GetExecutive()->RemoveObservers(vtkCommand::ErrorEvent);
  return warning ? observer->GetWarningMessage() : observer->GetErrorMessage();
}

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

void WriteFile(const std::string& path, const std::string& contents)
{
  std::ofstream(path, std::ios::binary) << contents;
}

// Read `path` with `reader` into a voxelizer; return the reader's error, and
// the filter's warning (it must get an empty mesh, never a crash).
template <typename Reader>
std::string ReadThrough(const std::string& path, std::string& filterWarning)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkTest::ErrorObserver> readerErrors;
  reader->AddObserver(vtkCommand::ErrorEvent, readerErrors);
  reader->AddObserver(vtkCommand::WarningEvent, readerErrors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, readerErrors);
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetModeToSurface();
  filter->SetFillRuleToParity();
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetDimensions(8, 8, 8);
  vtkNew<vtkTest::ErrorObserver> filterMessages;
  filter->AddObserver(vtkCommand::WarningEvent, filterMessages);
  filter->AddObserver(vtkCommand::ErrorEvent, filterMessages);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, filterMessages);
  filter->Update();
  filterWarning = filterMessages->GetWarningMessage() + filterMessages->GetErrorMessage();
  Expect(filter->GetNumberOfOccupiedVoxels() == 0, path + " gives no voxels");
  return readerErrors->GetErrorMessage() + readerErrors->GetWarningMessage();
}

// empty input: a warning, an empty volume of the requested size
void CheckEmptyInput()
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetModeToSurface();
  filter->SetFillRuleToParity();
  filter->SetInputData(empty);
  filter->SetDimensions(8, 9, 10);
  const std::string warning = Run(filter, true);
  Expect(Contains(warning, "no polygons"), "empty input warns: '" + warning + "'");
  int dims[3];
  filter->GetOutput()->GetDimensions(dims);
  Expect(dims[0] == 8 && dims[1] == 9 && dims[2] == 10, "empty input gives 8x9x10");
  Expect(filter->GetNumberOfOccupiedVoxels() == 0, "empty input gives an empty volume");
}

// NaN or infinite coordinates: refused, naming them
void CheckNonFiniteCoordinates(vtkSphereSource* sphere)
{
  for (double bad :
    { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    vtkNew<vtkPolyData> mesh;
    mesh->DeepCopy(sphere->GetOutput());
    mesh->GetPoints()->SetPoint(3, 0.0, bad, 0.0);
    vtkNew<vtkSlicemapVoxelizer> filter;
    filter->SetDimensions(128, 128, 128);
    filter->SetModeToSurface();
    filter->SetFillRuleToParity();
    filter->SetInputData(mesh);
    const std::string error = Run(filter);
    Expect(Contains(error, "NaN or infinite"), "non-finite coordinates: '" + error + "'");
  }
}

// zero or negative dimensions: refused
void CheckNonPositiveDimensions(vtkSphereSource* sphere)
{
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetModeToSurface();
  filter->SetFillRuleToParity();
  filter->SetInputConnection(sphere->GetOutputPort());
  filter->SetDimensions(16, 0, 16);
  const std::string error = Run(filter);
  Expect(Contains(error, "must be positive"), "zero dims: '" + error + "'");
  filter->SetDimensions(16, 16, -3);
  Expect(Contains(Run(filter), "must be positive"), "negative dims");
}

// 2^20 cubed voxels: refused before allocation, naming the memory
void CheckAbsurdDimensions(vtkSphereSource* sphere)
{
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetModeToSurface();
  filter->SetFillRuleToParity();
  filter->SetInputConnection(sphere->GetOutputPort());
  filter->SetDimensions(1 << 20, 1 << 20, 1 << 20);
  const std::string error = Run(filter);
  Expect(Contains(error, "MiB") || Contains(error, "too large"), "absurd dims: '" + error + "'");
}

// infinite model bounds: refused
void CheckInfiniteBounds(vtkSphereSource* sphere)
{
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetDimensions(128, 128, 128);
  filter->SetFillRuleToParity();
  filter->SetInputConnection(sphere->GetOutputPort());
  filter->SetModelBounds(0, 1, 0, std::numeric_limits<double>::infinity(), 0, 1);
  Expect(Contains(Run(filter), "finite"), "infinite bounds");
}

// lines and vertices only: a warning, an empty volume
void CheckLinesOnly()
{
  vtkNew<vtkPolyData> lines;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 1, 1);
  lines->SetPoints(points);
  lines->AllocateEstimate(1, 2);
  vtkIdType ids[2] = { 0, 1 };
  lines->InsertNextCell(VTK_LINE, 2, ids);
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetDimensions(128, 128, 128);
  filter->SetModeToSurface();
  filter->SetFillRuleToParity();
  filter->SetInputData(lines);
  const std::string warning = Run(filter, true);
  Expect(Contains(warning, "lines") || Contains(warning, "no polygons"),
    "lines only warns: '" + warning + "'");
}

// OFF (Slicemap's reader): empty, truncated, garbage, NaN; the reader names the problem
void CheckBadOFFFiles(const std::string& tmp)
{
  const std::string cases[][2] = {
    { "empty.off", "" },
    { "truncated.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n" },
    { "truncated-face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n" },
    { "garbage.off", "this is not a mesh\n" },
    { "binary.off", std::string("\x01\x02\xff\x00\x7f OFF", 10) },
    { "bad-index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n" },
    { "bad-count.off", "OFF\n-3 1 0\n" },
  };
  for (const auto& c : cases)
  {
    WriteFile(tmp + c[0], c[1]);
    std::string warning;
    const std::string error = ReadThrough<vtkSlicemapOFFReader>(tmp + c[0], warning);
    Expect(Contains(error, "Cannot read OFF file"), c[0] + ": '" + error + "'");
  }
  WriteFile(tmp + "nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n");
  vtkNew<vtkSlicemapOFFReader> reader;
  reader->SetFileName((tmp + "nan.off").c_str());
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetDimensions(128, 128, 128);
  filter->SetModeToSurface();
  filter->SetFillRuleToParity();
  filter->SetInputConnection(reader->GetOutputPort());
  const std::string error = Run(filter);
  Expect(Contains(error, "NaN or infinite"), "NaN in an OFF file: '" + error + "'");
}

// VTK's readers: garbage and truncated files reach the filter as no
// polygons (a warning), or the reader reports an error; nothing crashes.
// (VTK 9.1's PLY reader aborts on truncated files: the command line checks
// them first, see slicemap/meshcheck.py; only a header-less file is safe.)
void CheckBadFilesOfVTKReaders(const std::string& tmp)
{
  std::string warning;
  WriteFile(tmp + "garbage.stl", "this is not a mesh\n");
  std::string error = ReadThrough<vtkSTLReader>(tmp + "garbage.stl", warning);
  Expect(!error.empty() || Contains(warning, "no polygons"), "garbage STL: '" + warning + "'");
  WriteFile(tmp + "empty.obj", "");
  ReadThrough<vtkOBJReader>(tmp + "empty.obj", warning);
  Expect(Contains(warning, "no polygons"), "empty OBJ: '" + warning + "'");
  WriteFile(tmp + "garbage.obj", "this is not a mesh\n");
  ReadThrough<vtkOBJReader>(tmp + "garbage.obj", warning);
  Expect(Contains(warning, "no polygons"), "garbage OBJ: '" + warning + "'");
  WriteFile(tmp + "garbage.ply", "this is not a mesh\n");
  error = ReadThrough<vtkPLYReader>(tmp + "garbage.ply", warning);
  Expect(!error.empty() || Contains(warning, "no polygons"), "garbage PLY: '" + warning + "'");
  // (bad .vtp files: VTK's XML parser prints errors no observer can take, which
  // fail a C++ test; TestSlicemapBadFiles.py covers them through the command line)
}

// flat meshes with default bounds: the flat axis borrows a voxel size, and
// the GPU matches the exact reference on them (a square, and triangles on a line)
void CheckFlatMeshes()
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(2, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(2, 1, 0);
  vtkNew<vtkPolyData> square;
  square->SetPoints(points);
  square->AllocateEstimate(2, 3);
  vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 1, 3, 2 };
  square->InsertNextCell(VTK_TRIANGLE, 3, a);
  square->InsertNextCell(VTK_TRIANGLE, 3, b);
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetModeToSurface();
  filter->SetFillRuleToParity();
  for (int axis = 0; axis < 3; ++axis)
  {
    for (const std::array<int, 3>& dims :
      { std::array<int, 3>{ 20, 10, 1 }, std::array<int, 3>{ 16, 16, 16 } })
    {
      filter->SetDimensions(dims[0], dims[1], dims[2]);
      filter->SetSlicingAxis(axis);
      const auto r = SlicemapTest::CompareWithExact(filter, square, 0.01);
      Expect(r.Disagreements >= 0 && r.NonTies() == 0, "flat square agrees with exact");
      // seen along z it covers every inner column; along x or y it is parallel
      Expect(axis != 2 || r.ExactOccupied > 0, "flat square seen along z is voxelized");
    }
  }
  vtkNew<vtkPolyData> line; // all points on the x axis: zero area
  vtkNew<vtkPoints> onLine;
  for (int i = 0; i < 3; ++i)
  {
    onLine->InsertNextPoint(i, 0, 0);
  }
  line->SetPoints(onLine);
  line->AllocateEstimate(1, 3);
  vtkIdType t[3] = { 0, 1, 2 };
  line->InsertNextCell(VTK_TRIANGLE, 3, t);
  filter->SetInputData(line);
  filter->SetDimensions(8, 8, 8);
  const std::string error = Run(filter);
  Expect(error.empty() && filter->GetNumberOfOccupiedVoxels() == 0,
    "a zero-area mesh gives an empty volume: '" + error + "'");
}

// user bounds that miss the mesh: a warning naming the axis, an empty volume
void CheckBadBounds(vtkSphereSource* sphere)
{
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetFillRuleToParity();
  filter->SetInputConnection(sphere->GetOutputPort());
  filter->SetDimensions(8, 8, 8);
  filter->SetModelBounds(-1, 1, 2, 3, -1, 1);
  const std::string warning = Run(filter, true);
  Expect(Contains(warning, "miss the input on y"), "bounds missing the mesh: '" + warning + "'");
  Expect(filter->GetNumberOfOccupiedVoxels() == 0, "bounds missing the mesh: empty");
  // inverted on some axes only: refused
  filter->SetModelBounds(-1, 1, 1, -1, -1, 1);
  const std::string error = Run(filter);
  Expect(Contains(error, "min >= max on y only"), "partly inverted bounds: '" + error + "'");
  // inverted on every axis: the input's bounds (the documented default)
  filter->SetModelBounds(1, -1, 1, -1, 1, -1);
  Expect(Run(filter).empty() && filter->GetNumberOfOccupiedVoxels() > 0,
    "bounds inverted on every axis mean automatic bounds");
}
}

int TestSlicemapBadInput(int argc, char* argv[])
{
  char* tempDir =
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary");
  const std::string tmp = std::string(tempDir) + "/TestSlicemapBadInput-";
  delete[] tempDir;
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  CheckEmptyInput();
  CheckNonFiniteCoordinates(sphere);
  CheckNonPositiveDimensions(sphere);
  CheckAbsurdDimensions(sphere);
  CheckInfiniteBounds(sphere);
  CheckLinesOnly();
  CheckBadOFFFiles(tmp);
  CheckBadFilesOfVTKReaders(tmp);
  CheckFlatMeshes();
  CheckBadBounds(sphere);
  return SlicemapTest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
