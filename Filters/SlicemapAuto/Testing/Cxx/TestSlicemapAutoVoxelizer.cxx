// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapAutoVoxelizer runs the backend it names, voxel for voxel.
//
// 1. Auto: the renderer decides (EXACT on Mesa's llvmpipe, softpipe, swrast or
//    with no context; GPU otherwise), and on bunny00 (solid parity and
//    nonzero, surface along x, conservative, adaptive) the volume, packed
//    slicemap and statistics are that backend filter's, bit for bit.
// 2. Backend GPU and Exact forced: the GPU filter's and the exact filter's volumes.
// 3. Streaming: piece 1 of 3 and an explicit slab give the backend's same
//    piece, with the piece's extent as ComputedExtent.
// 4. Messages: an error in the backend's RequestData (conservative on an
//    adaptive grid) fails the update with this filter's ErrorEvent naming the
//    problem; an exact-only option in surface mode gives its warning here.
// 5. Progress reaches 1 through this filter's ProgressEvent, and AbortExecute
//    set on this filter stops the backend with an error naming the abort.
#include "SlicemapTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSlicemapAutoVoxelizer.h"
#include "vtkSlicemapBackend.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Case;
using SlicemapTest::Expect;
using SlicemapTest::Packed;

void Configure(vtkSlicemapVoxelizerBase* filter, vtkPolyData* mesh, const Case& c)
{
  SlicemapTest::ConfigureCase(filter, mesh, c);
  filter->SetGridType(c.GridType);
  filter->SetGeneratePackedSlicemap(c.GridType == vtkSlicemapVoxelizerBase::UNIFORM_GRID);
}

// `auto_` (already updated) against `reference`, a backend filter updated here.
void ExpectSame(vtkSlicemapVoxelizerBase* auto_, vtkSlicemapVoxelizerBase* reference,
  vtkPolyData* mesh, const Case& c, const std::string& label)
{
  Configure(reference, mesh, c);
  reference->Update();
  const std::string what = label + " " + c.Name + ": ";
  const std::vector<unsigned char> got = SlicemapTest::Occupancy(auto_->GetOutput());
  Expect(!got.empty() && got == SlicemapTest::Occupancy(reference->GetOutput()),
    what + "the volume is not the backend's");
  Expect(SlicemapTest::CountOccupied(auto_->GetOutput()) > 0, what + "empty volume");
  Expect(Packed(auto_) == Packed(reference), what + "the packed slicemap is not the backend's");
  Expect(auto_->GetNumberOfOccupiedVoxels() == reference->GetNumberOfOccupiedVoxels() &&
      auto_->GetSolidVolume() == reference->GetSolidVolume() &&
      auto_->GetNumberOfOpenEdges() == reference->GetNumberOfOpenEdges() &&
      auto_->GetNumberOfComponents() == reference->GetNumberOfComponents() &&
      auto_->GetNumberOfTriangles() == reference->GetNumberOfTriangles(),
    what + "statistics are not the backend's");
  double a[6], b[6];
  auto_->GetGridBounds(a);
  reference->GetGridBounds(b);
  Expect(std::equal(a, a + 6, b), what + "grid bounds are not the backend's");
  Expect(auto_->GetStageSeconds("voxelize") > 0.0, what + "no voxelize stage");
}

void CheckBackends(vtkPolyData* mesh)
{
  const Case cases[] = {
    { "solid", vtkSlicemapVoxelizerBase::SOLID, vtkSlicemapVoxelizerBase::PARITY, 2,
      vtkSlicemapVoxelizerBase::UNIFORM_GRID },
    { "solid nonzero", vtkSlicemapVoxelizerBase::SOLID, vtkSlicemapVoxelizerBase::NONZERO, 1,
      vtkSlicemapVoxelizerBase::UNIFORM_GRID },
    { "surface x", vtkSlicemapVoxelizerBase::SURFACE, vtkSlicemapVoxelizerBase::PARITY, 0,
      vtkSlicemapVoxelizerBase::UNIFORM_GRID },
    { "conservative", vtkSlicemapVoxelizerBase::CONSERVATIVE, vtkSlicemapVoxelizerBase::PARITY, 2,
      vtkSlicemapVoxelizerBase::UNIFORM_GRID },
    { "solid adaptive", vtkSlicemapVoxelizerBase::SOLID, vtkSlicemapVoxelizerBase::PARITY, 2,
      vtkSlicemapVoxelizerBase::ADAPTIVE_GRID },
  };
  const bool software =
    vtkSlicemapAutoVoxelizer::IsSoftwareRenderer(vtkSlicemapAutoVoxelizer::GetRendererString());
  const int expected = software ? vtkSlicemapAutoVoxelizer::EXACT : vtkSlicemapAutoVoxelizer::GPU;
  std::cout << "renderer \"" << vtkSlicemapAutoVoxelizer::GetRendererString() << "\": auto is "
            << (software ? "exact" : "gpu") << "\n";
  vtkNew<vtkSlicemapAutoVoxelizer> voxelizer;
  Expect(voxelizer->GetBackend() == vtkSlicemapAutoVoxelizer::AUTO &&
      voxelizer->GetLastBackend() == vtkSlicemapAutoVoxelizer::AUTO &&
      !voxelizer->GetSlicemapBackend(),
    "defaults: Backend AUTO, no last backend");
  for (int backend : { vtkSlicemapAutoVoxelizer::AUTO, vtkSlicemapAutoVoxelizer::GPU,
         vtkSlicemapAutoVoxelizer::EXACT })
  {
    voxelizer->SetBackend(backend);
    const int runs = backend == vtkSlicemapAutoVoxelizer::AUTO ? expected : backend;
    Expect(voxelizer->GetResolvedBackend() == runs, "GetResolvedBackend");
    for (const Case& c : cases)
    {
      Configure(voxelizer, mesh, c);
      voxelizer->Update();
      Expect(voxelizer->GetLastBackend() == runs, std::string("LastBackend ") + c.Name);
      vtkSmartPointer<vtkSlicemapVoxelizerBase> reference;
      if (runs == vtkSlicemapAutoVoxelizer::GPU)
      {
        reference = vtkSmartPointer<vtkSlicemapVoxelizer>::New();
      }
      else
      {
        reference = vtkSmartPointer<vtkSlicemapExactVoxelizer>::New();
      }
      Expect(voxelizer->GetSlicemapBackend()->IsA(reference->GetSlicemapBackend()->GetClassName()),
        std::string("GetSlicemapBackend ") + c.Name);
      ExpectSame(voxelizer, reference, mesh, c, voxelizer->GetBackendAsString());
    }
  }
}

void CheckPieces(vtkPolyData* mesh)
{
  const Case solid = { "solid", vtkSlicemapVoxelizerBase::SOLID, vtkSlicemapVoxelizerBase::PARITY,
    2, vtkSlicemapVoxelizerBase::UNIFORM_GRID };
  vtkNew<vtkSlicemapAutoVoxelizer> voxelizer;
  voxelizer->SetDimensions(128, 128, 128);
  voxelizer->SetModeToSurface();
  voxelizer->SetFillRuleToParity();
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  exact->SetDimensions(128, 128, 128);
  exact->SetModeToSurface();
  exact->SetFillRuleToParity();
  for (vtkSlicemapVoxelizerBase* filter : { static_cast<vtkSlicemapVoxelizerBase*>(voxelizer),
         static_cast<vtkSlicemapVoxelizerBase*>(exact) })
  {
    Configure(filter, mesh, solid);
    filter->SetGeneratePackedSlicemap(false); // a whole output: no pieces
  }
  voxelizer->SetBackendToExact();
  const int slab[6] = { 0, 35, 4, 30, 10, 20 };
  for (int request = 0; request < 2; ++request)
  {
    if (request == 0)
    {
      voxelizer->UpdatePiece(1, 3, 0);
      exact->UpdatePiece(1, 3, 0);
    }
    else
    {
      voxelizer->UpdatePiece(0, 1, 0, slab);
      exact->UpdatePiece(0, 1, 0, slab);
    }
    int got[6], computed[6], expected[6];
    voxelizer->GetOutput()->GetExtent(got);
    voxelizer->GetComputedExtent(computed);
    exact->GetOutput()->GetExtent(expected);
    const std::string what = request == 0 ? "piece 1 of 3: " : "slab: ";
    Expect(std::equal(got, got + 6, expected) && std::equal(computed, computed + 6, expected),
      what + "not the backend's extent");
    Expect(SlicemapTest::Occupancy(voxelizer->GetOutput()) ==
        SlicemapTest::Occupancy(exact->GetOutput()),
      what + "not the backend's voxels");
  }
}

void CheckMessages(vtkPolyData* mesh)
{
  vtkNew<vtkSlicemapAutoVoxelizer> voxelizer;
  voxelizer->SetFillRuleToParity();
  voxelizer->SetInputData(mesh);
  voxelizer->SetDimensions(16, 16, 16);
  vtkNew<vtkTest::ErrorObserver> observer;
  voxelizer->AddObserver(vtkCommand::ErrorEvent, observer);
  voxelizer->AddObserver(vtkCommand::WarningEvent, observer);
  vtkNew<vtkTest::ErrorObserver> executiveObserver; // the update's "returned failure"
  voxelizer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveObserver);
  voxelizer->SetModeToConservative();
  voxelizer->SetGridTypeToAdaptive();
  voxelizer->Update();
  Expect(
    observer->GetError() && observer->GetErrorMessage().find("onservative") != std::string::npos,
    "the backend's error is not this filter's: " + observer->GetErrorMessage());
  Expect(observer->GetErrorMessage().find("vtkSlicemapAutoVoxelizer") != std::string::npos,
    "the error does not name this filter: " + observer->GetErrorMessage());
  Expect(executiveObserver->GetError(), "the failed update is not reported");
  observer->Clear();
  voxelizer->SetGridTypeToUniform();
  voxelizer->SetModeToSurface();
  voxelizer->SetBackendToExact();
  voxelizer->UseSideOfTriangleMeshOn();
  voxelizer->Update();
  Expect(!observer->GetError() && observer->GetWarning() &&
      observer->GetWarningMessage().find("UseSideOfTriangleMesh") != std::string::npos,
    "the exact backend's warning is not this filter's: " + observer->GetWarningMessage());
}

void CheckProgress(vtkPolyData* mesh)
{
  vtkNew<vtkSlicemapAutoVoxelizer> voxelizer;
  voxelizer->SetFillRuleToParity();
  voxelizer->SetInputData(mesh);
  voxelizer->SetDimensions(64, 64, 64);
  voxelizer->SetModeToSolid();
  struct Seen
  {
    double Last = -1.0;
    int Events = 0;
    bool Abort = false;
  } seen;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&seen);
  progress->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void*)
    {
      auto* s = static_cast<Seen*>(client);
      auto* filter = static_cast<vtkAlgorithm*>(caller);
      s->Last = filter->GetProgress();
      ++s->Events;
      if (s->Abort && s->Last > 0.1)
      {
        filter->AbortExecuteOn();
      }
    });
  voxelizer->AddObserver(vtkCommand::ProgressEvent, progress);
  voxelizer->Update();
  Expect(seen.Events > 3 && seen.Last == 1.0, "progress does not reach 1 through this filter");
  vtkNew<vtkTest::ErrorObserver> observer;
  voxelizer->AddObserver(vtkCommand::ErrorEvent, observer);
  voxelizer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  seen.Abort = true;
  voxelizer->Modified();
  voxelizer->Update();
  Expect(observer->GetError() && observer->GetErrorMessage().find("bort") != std::string::npos,
    "AbortExecute did not stop the backend: " + observer->GetErrorMessage());
  Expect(SlicemapTest::CountOccupied(voxelizer->GetOutput()) == 0, "an aborted update has voxels");
}
}

int TestSlicemapAutoVoxelizer(int argc, char* argv[])
{
  vtkSmartPointer<vtkPolyData> bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  CheckBackends(bunny);
  CheckPieces(bunny);
  CheckMessages(bunny);
  CheckProgress(bunny);
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
