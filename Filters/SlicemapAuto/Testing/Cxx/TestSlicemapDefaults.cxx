// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The one set of defaults (vtkSlicemapVoxelizerBase): with no option set,
// vtkSlicemapAutoVoxelizer, vtkSlicemapVoxelizer and vtkSlicemapExactVoxelizer
// voxelize on 256 voxels along the longest side (cubic voxels), a closed mesh
// as a nonzero solid, an open one that encloses a volume as a winding solid
// and a sheet conservatively; the same dims, mode and voxels through each
// (the GPU up to ties), equal to those options set by hand. CGAL's camel.off
// gives the command line's figure (748,275 voxels at 78 x 250 x 256). Then
// LongestDimension and its rounding (half to even, as the command line's rule
// before), and Auto refused on the adaptive grid for open meshes.
#include "SlicemapTestUtilities.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkSlicemapAutoVoxelizer.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkSphereSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Expect;

struct Result
{
  int Dims[3];
  int Mode;
  int FillRule;
  double Bounds[6];
  vtkIdType Occupied;
  std::vector<unsigned char> Occupancy;
};

Result Run(vtkSlicemapVoxelizerBase* filter, vtkPolyData* mesh)
{
  filter->SetInputData(mesh);
  filter->Update();
  Result r;
  filter->GetResolvedDimensions(r.Dims);
  r.Mode = filter->GetResolvedMode();
  r.FillRule = filter->GetResolvedFillRule();
  filter->GetGridBounds(r.Bounds);
  r.Occupied = filter->GetNumberOfOccupiedVoxels();
  r.Occupancy = SlicemapTest::Occupancy(filter->GetOutput());
  return r;
}

bool SameGrid(const Result& a, const Result& b)
{
  return std::equal(a.Dims, a.Dims + 3, b.Dims) && std::equal(a.Bounds, a.Bounds + 6, b.Bounds);
}

void ExpectDefaultOptions(vtkSlicemapVoxelizerBase* filter)
{
  const int* dims = filter->GetDimensions();
  Expect(dims[0] == 0 && dims[1] == 0 && dims[2] == 0 && filter->GetLongestDimension() == 256,
    std::string(filter->GetClassName()) + ": default Dimensions (0, 0, 0), LongestDimension 256");
  Expect(filter->GetMode() == vtkSlicemapVoxelizerBase::AUTO_MODE &&
      filter->GetFillRule() == vtkSlicemapVoxelizerBase::NONZERO,
    std::string(filter->GetClassName()) + ": default Mode Auto, FillRule NonZero");
}

// Every filter with no option on `mesh`: `dims`, `mode` and `fillRule`; the
// same voxels.
void CheckMesh(const std::string& name, vtkPolyData* mesh, const int dims[3], int mode,
  int fillRule, vtkIdType occupied)
{
  vtkNew<vtkSlicemapAutoVoxelizer> automatic;
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  vtkNew<vtkSlicemapVoxelizer> gpu;
  for (vtkSlicemapVoxelizerBase* filter :
    std::vector<vtkSlicemapVoxelizerBase*>{ automatic, exact, gpu })
  {
    ExpectDefaultOptions(filter);
  }
  const Result a = Run(automatic, mesh);
  const Result e = Run(exact, mesh);
  const bool ranExact = automatic->GetLastBackend() == vtkSlicemapAutoVoxelizer::EXACT;
  std::printf("%s: %d x %d x %d, %s, %lld voxels (auto ran %s)\n", name.c_str(), e.Dims[0],
    e.Dims[1], e.Dims[2], exact->GetResolvedModeAsString(), static_cast<long long>(e.Occupied),
    ranExact ? "exact" : "gpu");
  Expect(std::equal(dims, dims + 3, e.Dims), name + ": dims from LongestDimension");
  Expect(e.Mode == mode && a.Mode == mode, name + ": the mode Auto chose");
  Expect(e.FillRule == fillRule && a.FillRule == fillRule, name + ": the fill rule Auto chose");
  Expect(occupied < 0 || e.Occupied == occupied, name + ": the command line's voxels");
  Expect(SameGrid(a, e), name + ": auto and exact on one grid");
  // auto = the backend it ran, bit for bit; the GPU = exact up to ties
  const SlicemapTest::Comparison c = SlicemapTest::CompareWithExact(gpu, mesh, 0.01);
  Expect(c.Disagreements >= 0 && c.NonTies() == 0, name + ": the GPU's voxels are exact's");
  Expect(gpu->GetResolvedMode() == mode, name + ": the GPU's mode");
  Expect(a.Occupancy == (ranExact ? e.Occupancy : SlicemapTest::Occupancy(gpu->GetOutput())),
    name + ": auto's voxels are its backend's");
  // the defaults are these options set by hand
  vtkNew<vtkSlicemapExactVoxelizer> explicitly;
  explicitly->SetDimensions(e.Dims);
  explicitly->SetMode(mode);
  explicitly->SetFillRule(fillRule);
  const Result x = Run(explicitly, mesh);
  Expect(SameGrid(x, e) && x.Occupancy == e.Occupancy, name + ": the defaults set by hand");
}

// LongestDimension, cubic voxels, half to even; Dimensions given win.
void CheckLongestDimension()
{
  vtkSmartPointer<vtkPolyData> box = SlicemapTest::MakeBox(2.0, 1.0, 0.5);
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  exact->SetLongestDimension(10);
  const Result r = Run(exact, box);
  Expect(r.Dims[0] == 10 && r.Dims[1] == 5 && r.Dims[2] == 2,
    "LongestDimension 10 on 2 x 1 x 0.5: 10 x 5 x 2 (2.5 rounds to even)");
  exact->SetModelBounds(0, 4, 0, 1, 0, 1);
  const Result bounded = Run(exact, box);
  Expect(bounded.Dims[0] == 10 && bounded.Dims[1] == 2 && bounded.Dims[2] == 2,
    "dims from the ModelBounds given: 10 x 2 x 2 (2.5 rounds to even)");
  exact->SetDimensions(7, 8, 9);
  const Result given = Run(exact, box);
  Expect(given.Dims[0] == 7 && given.Dims[1] == 8 && given.Dims[2] == 9, "Dimensions given");
  exact->SetDimensions(0, 8, 9);
  Expect(SlicemapTest::UpdateErrors(exact).find("must be positive") != std::string::npos,
    "a zero among given Dimensions is refused");
}

// `longest` voxels along the longest side of `mesh`, cubic voxels (the oracle).
void LongestSide(vtkPolyData* mesh, int dims[3], double longest = 256.0)
{
  double bounds[6];
  mesh->GetBounds(bounds);
  const double top =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = static_cast<int>(std::nearbyint(longest * (bounds[2 * a + 1] - bounds[2 * a]) / top));
  }
}

// From a source not yet updated, the whole extent is the input's already at
// UpdateInformation (the input is brought up to date first), so that pieces
// split the right grid: piece 1 of 2 is that box of the whole volume.
void CheckPipelineInput()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(2.0);
  sphere->SetCenter(1.0, 0.0, 0.0);
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  exact->SetInputConnection(sphere->GetOutputPort());
  exact->SetLongestDimension(40);
  exact->UpdateInformation();
  int whole[6];
  exact->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  int dims[3];
  sphere->Update();
  LongestSide(sphere->GetOutput(), dims, 40.0);
  Expect(whole[1] + 1 == dims[0] && whole[3] + 1 == dims[1] && whole[5] + 1 == dims[2],
    "the whole extent from the input's bounds before its first update");
  exact->UpdatePiece(1, 2, 0);
  const std::vector<unsigned char> piece = SlicemapTest::Occupancy(exact->GetOutput());
  int extent[6];
  exact->GetOutput()->GetExtent(extent);
  vtkNew<vtkSlicemapExactVoxelizer> all;
  all->SetInputConnection(sphere->GetOutputPort());
  all->SetLongestDimension(40);
  all->Update();
  const std::vector<unsigned char> volume = SlicemapTest::Occupancy(all->GetOutput());
  const int* n = all->GetResolvedDimensions();
  bool same = !piece.empty() && piece.size() < volume.size();
  size_t p = 0;
  for (int k = extent[4]; k <= extent[5] && same; ++k)
  {
    for (int j = extent[2]; j <= extent[3] && same; ++j)
    {
      for (int i = extent[0]; i <= extent[1] && same; ++i)
      {
        same = piece[p++] == volume[(static_cast<size_t>(k) * n[1] + j) * n[0] + i];
      }
    }
  }
  Expect(same, "piece 1 of 2 is its box of the whole volume");
}

// Auto chooses the winding rule for an open mesh and conservative for a
// sheet, which the adaptive grid refuses.
void CheckAdaptiveOpen(vtkPolyData* open, vtkPolyData* sheet)
{
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  exact->SetGridTypeToAdaptive();
  exact->SetInputData(open);
  Expect(
    SlicemapTest::UpdateErrors(exact).find("FillRule Winding on an open mesh") != std::string::npos,
    "adaptive grid, Auto, open mesh: refused");
  exact->SetInputData(sheet);
  Expect(
    SlicemapTest::UpdateErrors(exact).find("Mode Auto chose conservative") != std::string::npos,
    "adaptive grid, Auto, sheet: refused");
}
}

int TestSlicemapDefaults(int argc, char* argv[])
{
  vtkSmartPointer<vtkPolyData> camel = SlicemapTest::ReadCGALMesh(argc, argv, "camel");
  const int camelDims[3] = { 78, 250, 256 };
  const int nonzero = vtkSlicemapVoxelizerBase::NONZERO;
  CheckMesh("camel", camel, camelDims, vtkSlicemapVoxelizerBase::SOLID, nonzero, 748275);
  // a generated closed shape, and the same sphere opened at its poles
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetCenter(0.3, -0.2, 0.1);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  int dims[3];
  LongestSide(sphere->GetOutput(), dims);
  CheckMesh("sphere", sphere->GetOutput(), dims, vtkSlicemapVoxelizerBase::SOLID, nonzero, -1);
  vtkNew<vtkSphereSource> open;
  open->SetRadius(1.0);
  open->SetThetaResolution(24);
  open->SetPhiResolution(16);
  open->SetStartPhi(20.0);
  open->SetEndPhi(160.0);
  open->Update();
  LongestSide(open->GetOutput(), dims);
  CheckMesh("open sphere", open->GetOutput(), dims, vtkSlicemapVoxelizerBase::SOLID,
    vtkSlicemapVoxelizerBase::WINDING, -1);
  // a sheet: a wavy patch (its cap, the patch's outline, has most of its area)
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(20, 12);
  plane->SetNormal(0.2, 0.1, 1.0);
  plane->Update();
  LongestSide(plane->GetOutput(), dims);
  CheckMesh("sheet", plane->GetOutput(), dims, vtkSlicemapVoxelizerBase::CONSERVATIVE, nonzero, -1);
  CheckLongestDimension();
  CheckPipelineInput();
  CheckAdaptiveOpen(open->GetOutput(), plane->GetOutput());
  return SlicemapTest::Failures() == 0 ? 0 : 1;
}
