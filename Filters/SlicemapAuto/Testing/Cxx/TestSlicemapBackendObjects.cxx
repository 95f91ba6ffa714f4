// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Backends as objects: vtkSlicemapVoxelizerBase runs any vtkSlicemapBackend.
//
// 0. The renderer query first: its hidden window is the one the first GPU
//    backend below takes (one GL context for both).
// 1. The base filter over a vtkSlicemapGPUBackend agrees with the exact
//    reference off ties (SlicemapTest::CompareWithExact, in solid parity,
//    solid nonzero, surface and conservative mode), and over a
//    vtkSlicemapExactBackend gives vtkSlicemapExactVoxelizer's volume and
//    packed slicemap bit for bit; a block (an update extent) through either
//    backend is the same sub-box of that backend's whole volume.
// 2. vtkSlicemapAutoVoxelizer (Backend AUTO, GPU, EXACT) gives bit for bit
//    the voxels of the base filter over a new backend of the class it chose,
//    and GetSlicemapBackend() is its own backend object of that class.
// 3. A backend's option modifies the filter that runs it (the update runs
//    again); without a backend an update fails with an error naming the fix.
#include "SlicemapTestUtilities.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSlicemapAutoVoxelizer.h"
#include "vtkSlicemapExactBackend.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapGPUBackend.h"

#include <algorithm>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Case;
using SlicemapTest::Expect;
using SlicemapTest::Packed;

constexpr double TieFraction = 0.01; // as TestSlicemapAgainstExact

const Case Cases[] = {
  { "solid", vtkSlicemapVoxelizerBase::SOLID, vtkSlicemapVoxelizerBase::PARITY, 2 },
  { "solid nonzero", vtkSlicemapVoxelizerBase::SOLID, vtkSlicemapVoxelizerBase::NONZERO, 1 },
  { "surface", vtkSlicemapVoxelizerBase::SURFACE, vtkSlicemapVoxelizerBase::PARITY, 0 },
  { "conservative", vtkSlicemapVoxelizerBase::CONSERVATIVE, vtkSlicemapVoxelizerBase::PARITY, 2 },
};

vtkSmartPointer<vtkSlicemapVoxelizerBase> Over(vtkSlicemapBackend* backend)
{
  auto filter = vtkSmartPointer<vtkSlicemapVoxelizerBase>::New();
  filter->SetSlicemapBackend(backend);
  return filter;
}

// The voxels of `extent` cut from a whole volume (x fastest).
std::vector<unsigned char> SubBox(
  const std::vector<unsigned char>& whole, const int dims[3], const int extent[6])
{
  std::vector<unsigned char> box;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        box.push_back(whole[(static_cast<size_t>(k) * dims[1] + j) * dims[0] + i]);
      }
    }
  }
  return box;
}

// The block `extent` through `filter` equals that sub-box of its whole volume.
void ExpectBlock(vtkSlicemapVoxelizerBase* filter, const std::string& what)
{
  filter->Update();
  const std::vector<unsigned char> whole = SlicemapTest::Occupancy(filter->GetOutput());
  int dims[3];
  filter->GetOutput()->GetDimensions(dims);
  const int extent[6] = { 3, 30, 5, 31, 8, 25 };
  filter->Modified(); // the whole volume holds the block: compute the block alone
  filter->UpdateExtent(extent);
  int computed[6];
  filter->GetComputedExtent(computed);
  Expect(std::equal(computed, computed + 6, extent), what + ": not the block computed");
  Expect(
    !whole.empty() && SlicemapTest::Occupancy(filter->GetOutput()) == SubBox(whole, dims, extent),
    what + ": a block is not the sub-box of the whole volume");
}

void CheckBaseOverBackends(vtkPolyData* mesh)
{
  for (const Case& c : Cases)
  {
    const std::string what = c.Name;
    vtkSmartPointer<vtkSlicemapVoxelizerBase> gpu = Over(vtkNew<vtkSlicemapGPUBackend>());
    SlicemapTest::ConfigureCase(gpu, mesh, c);
    const SlicemapTest::Comparison r = SlicemapTest::CompareWithExact(gpu, mesh, TieFraction);
    std::cout << what << ": exact " << r.ExactOccupied << ", gpu backend " << r.GPUOccupied
              << ", differ " << r.Disagreements << ", ties " << r.Ties << "\n";
    Expect(r.Disagreements >= 0 && r.NonTies() == 0 && r.ExactOccupied > 0,
      what + ": the GPU backend disagrees with the exact reference off ties");
    ExpectBlock(gpu, what + " (gpu backend)");

    vtkSmartPointer<vtkSlicemapVoxelizerBase> exact = Over(vtkNew<vtkSlicemapExactBackend>());
    vtkNew<vtkSlicemapExactVoxelizer> reference;
    for (vtkSlicemapVoxelizerBase* filter :
      { exact.Get(), static_cast<vtkSlicemapVoxelizerBase*>(reference) })
    {
      SlicemapTest::ConfigureCase(filter, mesh, c);
      filter->GeneratePackedSlicemapOn();
      filter->Update();
    }
    Expect(SlicemapTest::Occupancy(exact->GetOutput()) ==
          SlicemapTest::Occupancy(reference->GetOutput()) &&
        Packed(exact) == Packed(reference) && !Packed(exact).empty(),
      what + ": the exact backend is not vtkSlicemapExactVoxelizer's");
    exact->GeneratePackedSlicemapOff(); // a whole output: no blocks
    ExpectBlock(exact, what + " (exact backend)");
  }
}

void CheckAutoAgainstItsChoice(vtkPolyData* mesh)
{
  vtkNew<vtkSlicemapAutoVoxelizer> voxelizer;
  for (int backend : { vtkSlicemapAutoVoxelizer::AUTO, vtkSlicemapAutoVoxelizer::GPU,
         vtkSlicemapAutoVoxelizer::EXACT })
  {
    voxelizer->SetBackend(backend);
    for (const Case& c : Cases)
    {
      const std::string what = std::string(voxelizer->GetBackendAsString()) + " " + c.Name;
      SlicemapTest::ConfigureCase(voxelizer, mesh, c);
      voxelizer->GeneratePackedSlicemapOn();
      voxelizer->Update();
      const bool gpu = voxelizer->GetLastBackend() == vtkSlicemapAutoVoxelizer::GPU;
      vtkSlicemapBackend* own = gpu
        ? static_cast<vtkSlicemapBackend*>(voxelizer->GetGPUBackend())
        : static_cast<vtkSlicemapBackend*>(voxelizer->GetExactBackend());
      Expect(voxelizer->GetSlicemapBackend() == own, what + ": not its own backend object");
      vtkSmartPointer<vtkSlicemapBackend> fresh;
      if (gpu)
      {
        fresh = vtkSmartPointer<vtkSlicemapGPUBackend>::New();
      }
      else
      {
        fresh = vtkSmartPointer<vtkSlicemapExactBackend>::New();
      }
      vtkSmartPointer<vtkSlicemapVoxelizerBase> explicit_ = Over(fresh);
      SlicemapTest::ConfigureCase(explicit_, mesh, c);
      explicit_->GeneratePackedSlicemapOn();
      explicit_->Update();
      const std::vector<unsigned char> got = SlicemapTest::Occupancy(voxelizer->GetOutput());
      Expect(!got.empty() && got == SlicemapTest::Occupancy(explicit_->GetOutput()) &&
          Packed(voxelizer) == Packed(explicit_),
        what + ": auto's voxels are not those of the backend it chose");
    }
  }
}

void CheckOptionsAndErrors(vtkPolyData* mesh)
{
  vtkNew<vtkSlicemapExactBackend> backend;
  vtkSmartPointer<vtkSlicemapVoxelizerBase> filter = Over(backend);
  SlicemapTest::ConfigureCase(filter, mesh, Cases[3]);
  filter->Update();
  const std::vector<unsigned char> filtered = SlicemapTest::Occupancy(filter->GetOutput());
  const vtkMTimeType updated = filter->GetOutput()->GetMTime();
  backend->UseConservativeFilterOff();
  filter->Update();
  Expect(filter->GetOutput()->GetMTime() > updated,
    "a backend's option does not make its filter update again");
  Expect(SlicemapTest::Occupancy(filter->GetOutput()) == filtered,
    "UseConservativeFilter changed the voxels");

  vtkNew<vtkSlicemapVoxelizerBase> none;
  none->SetInputData(mesh);
  const std::string errors = SlicemapTest::UpdateErrors(none);
  Expect(errors.find("SetSlicemapBackend") != std::string::npos,
    "no backend: the error does not name the fix: " + errors);
  Expect(SlicemapTest::CountOccupied(none->GetOutput()) == 0, "no backend, yet voxels");
}
}

int TestSlicemapBackendObjects(int argc, char* argv[])
{
  vtkSmartPointer<vtkPolyData> bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  std::cout << "renderer \"" << vtkSlicemapGPUBackend::GetRendererString() << "\"\n";
  Expect(vtkSlicemapGPUBackend::HasRendererQuery(), "the renderer query is not remembered");
  CheckBaseOverBackends(bunny);
  CheckAutoAgainstItsChoice(bunny);
  CheckOptionsAndErrors(bunny);
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
