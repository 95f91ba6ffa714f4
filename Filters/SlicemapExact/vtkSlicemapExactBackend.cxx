// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapExactBackend.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapExactConservative.h"
#include "vtkSlicemapExactSupport.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapTileSink.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSlicemapExactBackend);

using vtkSlicemapExactSupport::ChunkedFor;

bool vtkSlicemapExactSupport::GatherPoints(
  vtkPoints* points, int au, int av, int aa, std::vector<double>& out)
{
  const vtkIdType n = points->GetNumberOfPoints();
  out.resize(3 * static_cast<size_t>(n));
  vtkDataArray* data = points->GetData();
  if (!data || data->GetNumberOfComponents() != 3)
  {
    return false;
  }
  double* dst = out.data();
  // float and double points directly, any other type through GetTuple
  auto permute = [&](const auto* src)
  {
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          dst[3 * i] = src[3 * i + au];
          dst[3 * i + 1] = src[3 * i + av];
          dst[3 * i + 2] = src[3 * i + aa];
        }
      });
  };
  if (auto* fa = vtkFloatArray::SafeDownCast(data))
  {
    permute(fa->GetPointer(0));
  }
  else if (auto* da = vtkDoubleArray::SafeDownCast(data))
  {
    permute(da->GetPointer(0));
  }
  else
  {
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        double x[3];
        for (vtkIdType i = b; i < e; ++i)
        {
          data->GetTuple(i, x);
          dst[3 * i] = x[au];
          dst[3 * i + 1] = x[av];
          dst[3 * i + 2] = x[aa];
        }
      });
  }
  return true;
}

namespace
{
// Rows (along the grid's v axis) of one tile: as many as MaximumTileWords
// allows (0: all), at least one.
int TileRows(const vtkSlicemapGrid& grid, vtkIdType maximumTileWords)
{
  const vtkIdType rowWords = grid.WordsPerColumn() * grid.NU();
  const vtkIdType rows = maximumTileWords <= 0 ? grid.NV() : maximumTileWords / rowWords;
  return static_cast<int>(std::min<vtkIdType>(grid.NV(), std::max<vtkIdType>(1, rows)));
}

// The triangles (3 point ids each) of each band of `rows` rows along v: those
// whose extent on v meets the band's, widened by a voxel on each side (a
// superset of the triangles that touch a voxel or cover a column centre there).
std::vector<std::vector<vtkIdType>> TrianglesByBand(
  vtkPoints* points, const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, int rows)
{
  const int av = grid.AxisV(), nv = grid.NV();
  const double origin = grid.Bounds[2 * av], spacing = grid.Spacing(av);
  std::vector<std::vector<vtkIdType>> bands((nv + rows - 1) / rows);
  for (size_t t = 0; t < triangles.size(); t += 3)
  {
    double lo = VTK_DOUBLE_MAX, hi = VTK_DOUBLE_MIN;
    for (int k = 0; k < 3; ++k)
    {
      const double v = points->GetPoint(triangles[t + k])[av];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    // rows [first, last] with a voxel to spare; compared in double before any cast
    const double first = std::floor((lo - origin) / spacing) - 1;
    const double last = std::floor((hi - origin) / spacing) + 1;
    if (last < 0 || first > nv - 1)
    {
      continue;
    }
    const int firstBand = static_cast<int>(std::max(first, 0.0)) / rows;
    const int lastBand = static_cast<int>(std::min(last, nv - 1.0)) / rows;
    for (int b = firstBand; b <= lastBand; ++b)
    {
      bands[b].insert(bands[b].end(), triangles.begin() + t, triangles.begin() + t + 3);
    }
  }
  return bands;
}
} // namespace

//------------------------------------------------------------------------------
vtkSlicemapExactBackend::vtkSlicemapExactBackend()
{
  // Crossing parity is exact and fast; Side_of_triangle_mesh is a slower,
  // independent check.
  this->UseSideOfTriangleMesh = 0;
  // The double-precision filter gives the same voxels as CGAL alone, several
  // times faster.
  this->UseConservativeFilter = 1;
}

//------------------------------------------------------------------------------
vtkSlicemapExactBackend::~vtkSlicemapExactBackend() = default;

//------------------------------------------------------------------------------
void vtkSlicemapExactBackend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseSideOfTriangleMesh: " << (this->UseSideOfTriangleMesh ? "On" : "Off") << "\n";
  os << indent << "UseConservativeFilter: " << (this->UseConservativeFilter ? "On" : "Off") << "\n";
  os << indent << "NumberOfOddColumns: " << this->NumberOfOddColumns << "\n";
}

//------------------------------------------------------------------------------
vtkSlicemapBackend* vtkSlicemapExactBackend::NewConcurrentBackend()
{
  vtkSlicemapExactBackend* backend = vtkSlicemapExactBackend::New();
  backend->UseSideOfTriangleMesh = this->UseSideOfTriangleMesh;
  backend->UseConservativeFilter = this->UseConservativeFilter;
  return backend;
}

//------------------------------------------------------------------------------
bool vtkSlicemapExactBackend::ComputeSlicemap(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  uint32_t* planes)
{
  if (!this->ComputeBlockWords(points, triangles, grid, extent, planes))
  {
    return false;
  }
  const int au = grid.AxisU(), av = grid.AxisV();
  this->WarnIfOpen(static_cast<vtkIdType>(extent[2 * au + 1] - extent[2 * au] + 1) *
    (extent[2 * av + 1] - extent[2 * av] + 1));
  return true;
}

//------------------------------------------------------------------------------
bool vtkSlicemapExactBackend::ComputeBlockWords(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  uint32_t* planes)
{
  if (!points || !planes)
  {
    vtkErrorWithObjectMacro(
      this->GetMessenger(), "ComputeSlicemap: no points or no output buffer.");
    return false;
  }
  if (triangles.size() % 3 != 0)
  {
    vtkErrorWithObjectMacro(this->GetMessenger(),
      "ComputeSlicemap: triangle list size " << triangles.size() << " is not a multiple of 3.");
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    if (grid.Dims[i] < 1 || !(grid.Bounds[2 * i + 1] > grid.Bounds[2 * i]))
    {
      vtkErrorWithObjectMacro(
        this->GetMessenger(), "ComputeSlicemap: invalid grid on axis " << i << ".");
      return false;
    }
  }
  if (grid.Axis < 0 || grid.Axis > 2)
  {
    vtkErrorWithObjectMacro(
      this->GetMessenger(), "ComputeSlicemap: invalid slicing axis " << grid.Axis << ".");
    return false;
  }
  this->NumberOfOddColumns = -1;
  if (this->Mode == vtkSlicemapModes::CONSERVATIVE)
  {
    return this->ComputeConservative(points, triangles, grid, extent, planes);
  }
  if (this->UseSideOfTriangleMeshHere())
  {
    return this->ComputeBySideOfTriangleMesh(points, triangles, grid, extent, planes);
  }
  return this->ComputeByParity(points, triangles, grid, extent, planes);
}

//------------------------------------------------------------------------------
bool vtkSlicemapExactBackend::ComputeConservative(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  uint32_t* planes)
{
  const double t0 = vtkTimerLog::GetUniversalTime();
  std::vector<double> xyz; // contiguous doubles: no virtual call a vertex
  if (!vtkSlicemapExactSupport::GatherPoints(points, 0, 1, 2, xyz))
  {
    vtkErrorWithObjectMacro(this->GetMessenger(), "Points must have 3 components.");
    return false;
  }
  std::atomic<bool> idsInRange(true);
  const bool done = ChunkedFor(
    static_cast<vtkIdType>(triangles.size() / 3),
    [this](double f) { return this->BandProgress(f); },
    [&](vtkIdType b, vtkIdType e)
    {
      if (!vtkSlicemapExactConservative::Compute(
            xyz, triangles, b, e, grid, extent, planes, this->UseConservativeFilter != 0))
      {
        idsInRange = false;
      }
    });
  if (!idsInRange)
  {
    vtkErrorWithObjectMacro(this->GetMessenger(),
      "Triangle point ids out of range (" << points->GetNumberOfPoints() << " points).");
    return false;
  }
  this->AddStage("query", vtkTimerLog::GetUniversalTime() - t0);
  return done;
}

//------------------------------------------------------------------------------
bool vtkSlicemapExactBackend::UseSideOfTriangleMeshHere()
{
  if (!this->UseSideOfTriangleMesh)
  {
    return false;
  }
  if (this->Mode != vtkSlicemapModes::SOLID)
  {
    vtkWarningWithObjectMacro(this->GetMessenger(),
      "UseSideOfTriangleMesh applies to solid mode only; ignored in "
        << (this->Mode == vtkSlicemapModes::CONSERVATIVE ? "Conservative" : "Surface") << " mode.");
    return false;
  }
  if (this->FillRule == vtkSlicemapModes::NONZERO)
  {
    vtkWarningWithObjectMacro(this->GetMessenger(),
      "UseSideOfTriangleMesh classifies by parity; ignored with FillRule "
      "NonZero (signed crossings).");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSlicemapExactBackend::ComputeAdaptiveSlicemap(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, bool computeRanges,
  double* nearDepths, double* farDepths, uint32_t* planes)
{
  if (!points || !planes || !nearDepths || !farDepths || triangles.size() % 3 != 0)
  {
    vtkErrorWithObjectMacro(this->GetMessenger(), "ComputeAdaptiveSlicemap: bad arguments.");
    return false;
  }
  if (this->UseSideOfTriangleMesh)
  {
    vtkWarningWithObjectMacro(this->GetMessenger(),
      "UseSideOfTriangleMesh is ignored on the adaptive grid (crossing parity).");
  }
  this->NumberOfOddColumns = -1;
  int whole[6];
  double origin[3], spacing[3];
  grid.GetImageGeometry(whole, origin, spacing);
  if (!this->ComputeByParity(
        points, triangles, grid, whole, planes, true, computeRanges, nearDepths, farDepths))
  {
    return false;
  }
  this->WarnIfOpen(static_cast<vtkIdType>(grid.NU()) * grid.NV());
  return true;
}

//------------------------------------------------------------------------------
bool vtkSlicemapExactBackend::ComputeSlicemapTiles(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, vtkSlicemapTileSink* sink)
{
  if (this->TilesWhole())
  {
    return this->Superclass::ComputeSlicemapTiles(points, triangles, grid, sink);
  }
  // Bands of whole rows, each computed as a block with the triangles it needs.
  const int rows = TileRows(grid, sink->MaximumTileWords);
  const std::vector<std::vector<vtkIdType>> bands = TrianglesByBand(points, triangles, grid, rows);
  const int av = grid.AxisV();
  int extent[6];
  double origin[3], spacing[3];
  grid.GetImageGeometry(extent, origin, spacing);
  vtkIdType odd = 0; // of solid mode's bands; an empty band has none
  std::vector<uint32_t> words;
  for (size_t b = 0; b < bands.size(); ++b)
  {
    extent[2 * av] = static_cast<int>(b) * rows;
    extent[2 * av + 1] = std::min(grid.NV(), extent[2 * av] + rows) - 1;
    const vtkSlicemapGrid block = grid.SubGrid(extent);
    words.assign(block.NumberOfPlaneWords(), 0u);
    this->BandStart = static_cast<double>(b) / bands.size();
    this->BandSpan = 1.0 / bands.size();
    const bool done =
      bands[b].empty() || this->ComputeBlockWords(points, bands[b], grid, extent, words.data());
    this->BandStart = 0.0, this->BandSpan = 1.0;
    if (!done)
    {
      return false;
    }
    odd += bands[b].empty() ? 0 : std::max<vtkIdType>(this->NumberOfOddColumns, 0);
    block.ClearPadding(words.data());
    std::string error;
    if (!sink->AddTile(0, extent[2 * av], block.NU(), block.NV(), words.data(), error))
    {
      vtkErrorWithObjectMacro(this->GetMessenger(), "The tile sink failed: " << error);
      return false;
    }
  }
  this->NumberOfOddColumns = this->Mode == vtkSlicemapModes::SOLID ? odd : -1;
  this->WarnIfOpen(static_cast<vtkIdType>(grid.NU()) * grid.NV());
  return true;
}

//------------------------------------------------------------------------------
double vtkSlicemapExactBackend::TileBytesHeld(
  const vtkSlicemapGrid& grid, vtkIdType maximumTileWords)
{
  return this->TilesWhole()
    ? this->Superclass::TileBytesHeld(grid, maximumTileWords)
    : 4.0 * grid.WordsPerColumn() * grid.NU() * TileRows(grid, maximumTileWords);
}

//------------------------------------------------------------------------------
bool vtkSlicemapExactBackend::TilesWhole() const
{
  // a point-in-mesh test needs the whole mesh (FuseAxes is the filter's: one tile)
  return this->Mode == vtkSlicemapModes::SOLID && this->UseSideOfTriangleMesh;
}

//------------------------------------------------------------------------------
bool vtkSlicemapExactBackend::BandProgress(double done)
{
  return this->ReportProgress(this->BandStart + this->BandSpan * done);
}

//------------------------------------------------------------------------------
void vtkSlicemapExactBackend::WarnIfOpen(vtkIdType columns)
{
  if (this->NumberOfOddColumns > 0)
  {
    vtkWarningWithObjectMacro(
      this->GetMessenger(), << this->NumberOfOddColumns << " of " << columns
                            << (this->FillRule == vtkSlicemapModes::NONZERO
                                   ? " columns have a winding number other than 0 beyond the mesh"
                                   : " columns cross the surface an odd number of times")
                            << ": the mesh is not closed and the solid result is undefined.");
  }
}
