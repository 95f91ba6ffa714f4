// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// VTK streaming (update extents, pieces) and interruption of both backends.
//
// 1. Pieces: the GPU and the exact filter, along x, y and z, in surface,
//    solid (parity and nonzero) and conservative mode, updated piece by piece
//    (UpdatePiece, 3 and 7 pieces of an odd 31 x 35 x 23 grid, split as
//    vtkExtentTranslator does) give each piece's extent, computed alone
//    (GetComputedExtent), equal bit for bit to the same sub-box of the whole
//    volume. Slabs not aligned to 32 or 128 slices, FuseAxes, GPU tiles of
//    16 pixels and more than 1024 slices (two slice passes) too.
// 2. Downstream: vtkImageDataStreamer (7 divisions) and vtkXMLImageDataWriter
//    with 3 pieces give the whole volume; the filter computed pieces only.
// 3. Outputs that are whole by nature: with GeneratePackedSlicemap or the
//    adaptive grid a piece request computes the whole extent.
// 4. Progress per tile and pass (monotone, one event a tile at least), and
//    AbortExecute from a progress observer: an error naming the abort, an
//    empty output, and the next update correct again (no GL state left).
#include "SlicemapTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkExtentTranslator.h"
#include "vtkImageData.h"
#include "vtkImageDataStreamer.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapGPUVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkSphereSource.h"
#include "vtkTestUtilities.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
// Voxels of `piece` (an extent of the whole's) that differ from the whole's.
long long DifferInBox(vtkImageData* whole, vtkImageData* piece, const int box[6])
{
  long long differ = 0;
  for (int k = box[4]; k <= box[5]; ++k)
  {
    for (int j = box[2]; j <= box[3]; ++j)
    {
      for (int i = box[0]; i <= box[1]; ++i)
      {
        const auto* a = static_cast<unsigned char*>(whole->GetScalarPointer(i, j, k));
        const auto* b = static_cast<unsigned char*>(piece->GetScalarPointer(i, j, k));
        differ += !a || !b || *a != *b;
      }
    }
  }
  return differ;
}

std::string Label(vtkSlicemapVoxelizerBase* filter, const char* what)
{
  return std::string(filter->GetClassName()) + " " + filter->GetModeAsString() +
    (filter->GetMode() == vtkSlicemapVoxelizerBase::SOLID ? filter->GetFillRuleAsString() : "") +
    " axis " + "xyz"[filter->GetSlicingAxis()] + (filter->GetFuseAxes() ? " fused" : "") + ": " +
    what;
}

// Whole update, then pieces of it and explicit slabs: each equal to the whole's sub-box.
void CheckPieces(vtkSlicemapVoxelizerBase* filter)
{
  filter->UpdateWholeExtent();
  vtkNew<vtkImageData> whole;
  whole->DeepCopy(filter->GetOutput());
  int wholeExtent[6];
  whole->GetExtent(wholeExtent);
  SlicemapTest::Expect(SlicemapTest::CountOccupied(whole) > 0, Label(filter, "whole is empty"));
  // 7 pieces (small blocks, split twice on some axes) along z only, to keep
  // the test short; the slabs below cut the slicing axis of every axis
  for (int pieces : { 3, 7 })
  {
    if (pieces == 7 && filter->GetSlicingAxis() != 2)
    {
      continue;
    }
    // point extents: neighbouring pieces share their boundary layer
    std::vector<unsigned char> covered(whole->GetNumberOfPoints(), 0);
    for (int p = 0; p < pieces; ++p)
    {
      filter->UpdatePiece(p, pieces, 0);
      int expected[6], got[6], computed[6];
      vtkNew<vtkExtentTranslator> translator;
      translator->PieceToExtentThreadSafe(
        p, pieces, 0, wholeExtent, expected, vtkExtentTranslator::BLOCK_MODE, 0);
      filter->GetOutput()->GetExtent(got);
      filter->GetComputedExtent(computed);
      const std::string what = "piece " + std::to_string(p) + " of " + std::to_string(pieces);
      SlicemapTest::Expect(
        std::equal(expected, expected + 6, got) && std::equal(expected, expected + 6, computed),
        Label(filter, (what + ": not the translator's extent").c_str()));
      const long long differ = DifferInBox(whole, filter->GetOutput(), expected);
      SlicemapTest::Expect(differ == 0,
        Label(filter, (what + ": " + std::to_string(differ) + " voxels differ").c_str()));
      for (int k = expected[4]; k <= expected[5]; ++k)
      {
        for (int j = expected[2]; j <= expected[3]; ++j)
        {
          for (int i = expected[0]; i <= expected[1]; ++i)
          {
            const int ijk[3] = { i, j, k };
            covered[whole->ComputePointId(const_cast<int*>(ijk))] = 1;
          }
        }
      }
    }
    SlicemapTest::Expect(std::count(covered.begin(), covered.end(), 0) == 0,
      Label(filter, "the pieces do not cover the whole"));
  }
  // slabs along the slicing axis that start and end inside words and passes
  const int a = filter->GetSlicingAxis();
  const int n = wholeExtent[2 * a + 1] + 1;
  const int slabs[2][2] = { { 1, 2 }, { n / 3, n - 2 } };
  for (const auto& slab : slabs)
  {
    int box[6];
    std::copy(wholeExtent, wholeExtent + 6, box);
    box[2 * a] = slab[0];
    box[2 * a + 1] = slab[1];
    box[2 * ((a + 1) % 3)] = 3; // and a few columns off the corner
    filter->UpdatePiece(0, 1, 0, box);
    int got[6];
    filter->GetOutput()->GetExtent(got);
    SlicemapTest::Expect(std::equal(box, box + 6, got), Label(filter, "not the slab's extent"));
    const long long differ = DifferInBox(whole, filter->GetOutput(), box);
    SlicemapTest::Expect(differ == 0,
      Label(filter,
        ("slab " + std::to_string(slab[0]) + ".." + std::to_string(slab[1]) + ": " +
          std::to_string(differ) + " voxels differ")
          .c_str()));
  }
}

void CheckModes(vtkSlicemapVoxelizerBase* filter, vtkPolyData* mesh)
{
  filter->SetInputData(mesh);
  filter->SetDimensions(31, 35, 23);
  for (int axis = 0; axis < 3; ++axis)
  {
    filter->SetSlicingAxis(axis);
    filter->SetModeToSurface();
    CheckPieces(filter);
    filter->SetModeToConservative();
    CheckPieces(filter);
    filter->SetModeToSolid();
    filter->SetFillRuleToParity();
    CheckPieces(filter);
    filter->SetFillRuleToNonZero();
    CheckPieces(filter);
  }
  filter->SetSlicingAxis(2);
  filter->SetFuseAxes(true);
  CheckPieces(filter);
  filter->SetFuseAxes(false);
}

// A sphere with a curved slot cut in its side (a hole whose cap is not flat,
// so that some centres need samples of the caps' winding number).
vtkSmartPointer<vtkPolyData> SlottedSphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(18);
  sphere->Update();
  vtkPolyData* closed = sphere->GetOutput();
  vtkNew<vtkCellArray> kept;
  for (vtkIdType c = 0; c < closed->GetNumberOfCells(); ++c)
  {
    double bounds[6];
    closed->GetCellBounds(c, bounds);
    if (bounds[0] < 0.15 || std::fabs(bounds[4] + bounds[5]) > 0.3)
    {
      kept->InsertNextCell(closed->GetCell(c));
    }
  }
  auto open = vtkSmartPointer<vtkPolyData>::New();
  open->SetPoints(closed->GetPoints());
  open->SetPolys(kept);
  return open;
}

// The winding rule on an open mesh (its samples near the hole): pieces on
// each axis, fused axes, and (GPU) 16-pixel tiles.
void CheckWinding(vtkSlicemapVoxelizerBase* filter, vtkPolyData* open)
{
  filter->SetInputData(open);
  filter->SetDimensions(31, 35, 23);
  filter->SetModeToSolid();
  filter->SetFillRuleToWinding();
  for (int axis = 0; axis < 3; ++axis)
  {
    filter->SetSlicingAxis(axis);
    CheckPieces(filter);
    SlicemapTest::Expect(
      filter->GetNumberOfWindingSamples() > 0, Label(filter, "the hole needs samples"));
  }
  filter->SetSlicingAxis(2);
  filter->SetFuseAxes(true);
  CheckPieces(filter);
  filter->SetFuseAxes(false);
  if (auto* gpu = vtkSlicemapVoxelizer::SafeDownCast(filter))
  {
    gpu->GetGPUVoxelizer()->SetTileSizeLimit(16);
    CheckPieces(gpu);
    gpu->GetGPUVoxelizer()->SetTileSizeLimit(0);
  }
}

// GPU tiles and passes: 16-pixel tiles, 1100 slices (two passes of 1024).
void CheckTilesAndPasses(vtkPolyData* mesh)
{
  vtkNew<vtkSlicemapVoxelizer> gpu;
  gpu->SetInputData(mesh);
  gpu->GetGPUVoxelizer()->SetTileSizeLimit(16);
  gpu->SetDimensions(45, 35, 21);
  gpu->SetModeToSolid();
  CheckPieces(gpu);
  gpu->GetGPUVoxelizer()->SetTileSizeLimit(0);
  gpu->SetDimensions(9, 7, 1100);
  gpu->SetModeToSolid();
  gpu->SetFillRuleToParity();
  CheckPieces(gpu);
  gpu->SetModeToSurface();
  CheckPieces(gpu);
}

// vtkImageDataStreamer and a piecewise XML writer: the whole volume, from pieces.
void CheckDownstream(vtkSlicemapVoxelizerBase* filter, const std::string& tempDir)
{
  filter->SetSlicingAxis(1);
  filter->SetModeToSolid();
  filter->UpdateWholeExtent();
  vtkNew<vtkImageData> whole;
  whole->DeepCopy(filter->GetOutput());
  filter->Modified(); // else the whole output already holds every division
  vtkNew<vtkImageDataStreamer> streamer;
  streamer->SetInputConnection(filter->GetOutputPort());
  streamer->SetNumberOfStreamDivisions(7);
  streamer->Update();
  int extent[6], computed[6];
  whole->GetExtent(extent);
  filter->GetComputedExtent(computed);
  SlicemapTest::Expect(DifferInBox(whole, streamer->GetOutput(), extent) == 0,
    Label(filter, "vtkImageDataStreamer's volume differs from the whole"));
  SlicemapTest::Expect(!std::equal(extent, extent + 6, computed),
    Label(filter, "vtkImageDataStreamer: the filter computed the whole extent"));

  const std::string file = tempDir + "/TestSlicemapStreaming_" + filter->GetClassName() + ".vti";
  filter->Modified();
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputConnection(filter->GetOutputPort());
  writer->SetFileName(file.c_str());
  writer->SetNumberOfPieces(3);
  SlicemapTest::Expect(writer->Write() == 1, Label(filter, "the piecewise writer failed"));
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  SlicemapTest::Expect(DifferInBox(whole, reader->GetOutput(), extent) == 0,
    Label(filter, "the file written in 3 pieces differs from the whole"));
  std::remove(file.c_str());
}

// The packed slicemap and the adaptive grid are whole: so is what a piece computes.
void CheckWholeOutputs(vtkSlicemapVoxelizerBase* filter)
{
  int whole[6] = { 0, 30, 0, 34, 0, 22 }, computed[6];
  filter->SetModeToSurface();
  filter->GeneratePackedSlicemapOn();
  filter->UpdatePiece(1, 3, 0);
  filter->GetComputedExtent(computed);
  SlicemapTest::Expect(std::equal(whole, whole + 6, computed),
    Label(filter, "with the packed slicemap a piece did not compute the whole"));
  filter->GeneratePackedSlicemapOff();
  filter->SetGridTypeToAdaptive();
  filter->UpdatePiece(1, 3, 0);
  filter->GetComputedExtent(computed);
  SlicemapTest::Expect(std::equal(whole, whole + 6, computed),
    Label(filter, "on the adaptive grid a piece did not compute the whole"));
  filter->SetGridTypeToUniform();
}

struct Watch
{
  std::vector<double> Progress;
  std::string Errors;
  double AbortAt = 2.0; // abort at the first progress past this
};

void OnProgress(vtkObject* caller, unsigned long, void* client, void*)
{
  auto* filter = static_cast<vtkSlicemapVoxelizerBase*>(caller);
  auto* watch = static_cast<Watch*>(client);
  watch->Progress.push_back(filter->GetProgress());
  if (filter->GetProgress() > watch->AbortAt)
  {
    filter->AbortExecuteOn();
  }
}

void OnError(vtkObject*, unsigned long, void* client, void* message)
{
  static_cast<Watch*>(client)->Errors += static_cast<const char*>(message);
}

void CheckProgressAndAbort(vtkSlicemapVoxelizerBase* filter, int minimumEvents)
{
  filter->SetModeToSolid();
  filter->SetFillRuleToParity();
  filter->SetDimensions(64, 64, 64);
  Watch watch;
  vtkNew<vtkCallbackCommand> progress, error;
  progress->SetCallback(OnProgress);
  progress->SetClientData(&watch);
  error->SetCallback(OnError);
  error->SetClientData(&watch);
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  filter->AddObserver(vtkCommand::ErrorEvent, error);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, error); // "returned failure"
  filter->UpdateWholeExtent();
  vtkNew<vtkImageData> whole;
  whole->DeepCopy(filter->GetOutput());
  SlicemapTest::Expect(static_cast<int>(watch.Progress.size()) >= minimumEvents,
    Label(filter, ("only " + std::to_string(watch.Progress.size()) + " progress events").c_str()));
  SlicemapTest::Expect(std::is_sorted(watch.Progress.begin(), watch.Progress.end()) &&
      !watch.Progress.empty() && watch.Progress.back() == 1.0,
    Label(filter, "progress not monotone to 1"));

  watch.Progress.clear();
  watch.AbortAt = 0.2;
  filter->Modified();
  filter->UpdateWholeExtent();
  SlicemapTest::Expect(watch.Errors.find("aborted") != std::string::npos,
    Label(filter, ("no error naming the abort: '" + watch.Errors + "'").c_str()));
  SlicemapTest::Expect(filter->GetOutput()->GetNumberOfPoints() == 0,
    Label(filter, "an aborted update left an output"));
  SlicemapTest::Expect(watch.Progress.back() < 0.5, Label(filter, "the abort was not prompt"));

  watch.AbortAt = 2.0;
  watch.Errors.clear();
  filter->Modified();
  filter->UpdateWholeExtent();
  int extent[6];
  whole->GetExtent(extent);
  SlicemapTest::Expect(watch.Errors.empty() && DifferInBox(whole, filter->GetOutput(), extent) == 0,
    Label(filter, "the update after an abort differs"));
  filter->RemoveObserver(progress);
  filter->RemoveObserver(error);
  filter->GetExecutive()->RemoveObserver(error);
}
}

int TestSlicemapStreaming(int argc, char* argv[])
{
  const auto bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  if (!bunny)
  {
    return EXIT_FAILURE;
  }
  char* tempDir =
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary");
  vtkNew<vtkSlicemapVoxelizer> gpu;
  gpu->SetDimensions(128, 128, 128);
  gpu->SetModeToSurface();
  gpu->SetFillRuleToParity();
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  exact->SetDimensions(128, 128, 128);
  exact->SetModeToSurface();
  exact->SetFillRuleToParity();
  const vtkSmartPointer<vtkPolyData> open = SlottedSphere();
  for (vtkSlicemapVoxelizerBase* filter :
    { static_cast<vtkSlicemapVoxelizerBase*>(gpu), static_cast<vtkSlicemapVoxelizerBase*>(exact) })
  {
    CheckWinding(filter, open);
    CheckModes(filter, bunny);
    CheckDownstream(filter, tempDir);
    CheckWholeOutputs(filter);
  }
  CheckTilesAndPasses(bunny);
  // 16-pixel tiles of a 64 x 64 image: 16 tiles; the exact backend: ~32 chunks
  gpu->GetGPUVoxelizer()->SetTileSizeLimit(16);
  CheckProgressAndAbort(gpu, 16);
  CheckProgressAndAbort(exact, 16);
  delete[] tempDir;
  std::printf("streaming: %d failures\n", SlicemapTest::Failures());
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
