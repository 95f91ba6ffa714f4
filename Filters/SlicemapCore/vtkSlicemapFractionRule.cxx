// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapVoxelizerBase's volume fractions: the exact fraction of each
// voxel's box inside the solid (vtkSlicemapVolumeFraction), beside Occupancy
// on output 0.
#include "vtkSlicemapVoxelizerBase.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapComponents.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapLabelOverlap.h"
#include "vtkSlicemapVolumeFraction.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <memory>
#include <numeric>
#include <string>
#include <utility>

bool vtkSlicemapVoxelizerBase::ValidateFraction()
{
  if (!this->GenerateVolumeFraction)
  {
    return true;
  }
  const char* why = nullptr;
  if (this->Mode == SURFACE || this->Mode == CONSERVATIVE)
  {
    why = "needs solid mode (Mode Solid or Auto): a surface has no volume";
  }
  else if (this->GridType == ADAPTIVE_GRID)
  {
    why = "needs the uniform grid: the adaptive grid's voxels are not boxes of one grid";
  }
  else if (this->LabelSource != LABELS_NONE && this->TileSink)
  {
    why = "with labels needs a dense output: a tile sink takes the labels or the fractions, "
          "not both";
  }
  if (why)
  {
    vtkErrorMacro("GenerateVolumeFraction " << why << ".");
    return false;
  }
  return true;
}

bool vtkSlicemapVoxelizerBase::CheckFractionMesh(
  vtkPoints* points, const std::vector<vtkIdType>& triangles, vtkIdType label)
{
  if (!this->GenerateVolumeFraction || this->NumberOfTriangles == 0)
  {
    return true;
  }
  // labels: each label's part on its own
  const std::string what = label > 0 ? "label " + std::to_string(label) + "'s part" : "the mesh";
  if (this->ResolvedMode != SOLID)
  {
    vtkErrorMacro("GenerateVolumeFraction needs a closed mesh: Mode Auto found, in "
      << what << ", " << this->NumberOfOpenEdges << " open edges and chose "
      << this->GetResolvedModeAsString() << ", which has no volume.");
    return false;
  }
  vtkIdType open = this->NumberOfOpenEdges;
  if (open < 0) // not counted (CheckClosed off)
  {
    open = vtkSlicemapComponents::SurveyEdges(points, triangles).Edges.Open;
  }
  if (open > 0)
  {
    vtkErrorMacro("GenerateVolumeFraction needs a closed mesh; "
      << what << " has " << open
      << " open edges. Parity and nonzero have no solid there, and the winding rule's "
         "boundary near a hole is the curved surface w = 1/2, not a polygon that a "
         "voxel's box can be clipped by exactly: close the holes first.");
    return false;
  }
  return true;
}

void vtkSlicemapVoxelizerBase::PrepareFraction(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid,
  vtkSlicemapVolumeFraction& fraction)
{
  // on a closed mesh the winding rule is nonzero
  fraction.Prepare(points, triangles.data(), this->NumberOfTriangles, grid,
    this->ResolvedFillRule == PARITY ? PARITY : NONZERO,
    this->WeldedIds.empty() ? nullptr : this->WeldedIds.data());
  this->NumberOfCrossingTriangles = fraction.GetNumberOfCrossingTriangles();
}

namespace
{
// The fractions' array of `voxels` values (float or double), zeroed.
vtkSmartPointer<vtkDataArray> NewFractions(int precision, vtkIdType voxels)
{
  vtkSmartPointer<vtkDataArray> fractions;
  if (precision == vtkAlgorithm::DOUBLE_PRECISION)
  {
    fractions = vtkSmartPointer<vtkDoubleArray>::New();
  }
  else
  {
    fractions = vtkSmartPointer<vtkFloatArray>::New();
  }
  fractions->SetName("VolumeFraction");
  fractions->SetNumberOfTuples(voxels);
  return fractions;
}

vtkIdType NumberOfVoxels(const int e[6])
{
  return static_cast<vtkIdType>(e[1] - e[0] + 1) * (e[3] - e[2] + 1) * (e[5] - e[4] + 1);
}

// Voxel (i, j, k)'s index among the voxels of `e` (x fastest).
vtkIdType VoxelIndex(const int e[6], int i, int j, int k)
{
  return (static_cast<vtkIdType>(k - e[4]) * (e[3] - e[2] + 1) + (j - e[2])) * (e[1] - e[0] + 1) +
    (i - e[0]);
}

// The background voxels (label 0) a part's fractions reach: index, fraction.
using Background = std::vector<std::pair<vtkIdType, double>>;

// A part's fractions (`values`, over `sub` within `extent`) into `out` where
// `labels` names the part (`id`), those of the background voxels it reaches
// appended to `background`; returns the sum of the first (in row order).
template <class L, class T>
double Scatter(const L* labels, vtkIdType id, const int extent[6], const int sub[6],
  const double* values, T* out, Background& background)
{
  const int nx = sub[1] - sub[0] + 1, ny = sub[3] - sub[2] + 1;
  const vtkIdType rows = static_cast<vtkIdType>(ny) * (sub[5] - sub[4] + 1);
  std::vector<double> sums(static_cast<size_t>(rows), 0.0);
  vtkSMPThreadLocal<Background> found;
  vtkSMPTools::For(0, rows,
    [&](vtkIdType begin, vtkIdType end)
    {
      Background& local = found.Local();
      for (vtkIdType r = begin; r < end; ++r)
      {
        const vtkIdType first = VoxelIndex(
          extent, sub[0], sub[2] + static_cast<int>(r % ny), sub[4] + static_cast<int>(r / ny));
        const double* row = values + r * nx;
        for (int i = 0; i < nx; ++i)
        {
          const auto label = static_cast<vtkIdType>(labels[first + i]);
          if (label == id)
          {
            out[first + i] = static_cast<T>(row[i]);
            sums[r] += row[i];
          }
          else if (label == 0 && row[i] > 0.0)
          {
            local.emplace_back(first + i, row[i]);
          }
        }
      }
    });
  for (const Background& local : found)
  {
    background.insert(background.end(), local.begin(), local.end());
  }
  return std::accumulate(sums.begin(), sums.end(), 0.0);
}

// Scatter for the types of `labels` (unsigned char, short or int) and `fractions`.
double ScatterArrays(vtkDataArray* labels, vtkIdType id, const int extent[6], const int sub[6],
  const double* values, vtkDataArray* fractions, Background& background)
{
  const auto into = [&](auto* out)
  {
    void* pointer = labels->GetVoidPointer(0);
    switch (labels->GetDataType())
    {
      case VTK_UNSIGNED_CHAR:
        return Scatter(
          static_cast<const unsigned char*>(pointer), id, extent, sub, values, out, background);
      case VTK_UNSIGNED_SHORT:
        return Scatter(
          static_cast<const unsigned short*>(pointer), id, extent, sub, values, out, background);
      default:
        return Scatter(
          static_cast<const unsigned int*>(pointer), id, extent, sub, values, out, background);
    }
  };
  auto* doubles = vtkDoubleArray::SafeDownCast(fractions);
  return doubles ? into(doubles->GetPointer(0))
                 : into(vtkFloatArray::SafeDownCast(fractions)->GetPointer(0));
}

// The parts as one mesh (each oriented as its solid was voxelized), and the
// ids welded by coordinates where a part has them (else empty).
void WholeMesh(const std::vector<vtkSlicemapFractionPart>& parts, vtkPoints* points,
  std::vector<vtkIdType>& triangles, std::vector<vtkIdType>& welded)
{
  const bool anyWelded = std::any_of(parts.begin(), parts.end(),
    [](const vtkSlicemapFractionPart& part) { return !part.Welded.empty(); });
  for (const vtkSlicemapFractionPart& part : parts)
  {
    if (!part.Points)
    {
      continue;
    }
    const vtkIdType offset = points->GetNumberOfPoints();
    const vtkIdType n = part.Points->GetNumberOfPoints();
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->InsertNextPoint(part.Points->GetPoint(i));
      if (anyWelded)
      {
        welded.push_back(offset + (part.Welded.empty() ? i : part.Welded[i]));
      }
    }
    for (vtkIdType id : part.Triangles)
    {
      triangles.push_back(offset + id);
    }
  }
}

constexpr int TileColumns = 32; // the side of the tiles of columns swept for shared voxels

// The tiles (x0, x1, y0, y1) that each triangle's bounds (x, y) reach:
// TileColumns columns a tile from the extent's first voxel, the tiles before
// and after the extent's (-1 and one past its last) standing for all beyond.
std::vector<int> TileSpans(vtkPoints* points, const std::vector<vtkIdType>& triangles,
  const vtkSlicemapGrid& grid, const int extent[6])
{
  const auto n = static_cast<vtkIdType>(triangles.size() / 3);
  const double last[2] = { std::floor((extent[1] - extent[0]) / double(TileColumns)) + 1,
    std::floor((extent[3] - extent[2]) / double(TileColumns)) + 1 };
  std::vector<int> span(static_cast<size_t>(4 * n));
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        double lo[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX },
               hi[2] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
        for (int c = 0; c < 3; ++c)
        {
          double p[3];
          points->GetPoint(triangles[3 * t + c], p);
          for (int a = 0; a < 2; ++a)
          {
            const double x = (p[a] - grid.Bounds[2 * a]) / grid.Spacing(a) - extent[2 * a];
            lo[a] = std::min(lo[a], x);
            hi[a] = std::max(hi[a], x);
          }
        }
        for (int a = 0; a < 2; ++a)
        {
          const auto clamp = [&](double x)
          { return static_cast<int>(std::min(last[a], std::max(-1.0, std::floor(x)))); };
          span[4 * t + 2 * a] = clamp(lo[a] / TileColumns);
          span[4 * t + 2 * a + 1] = clamp(hi[a] / TileColumns);
        }
      }
    });
  return span;
}

// The triangles (3 ids each) that the whole input's fractions of the
// `shared` voxels (indices into `extent`) need: those meeting a tile that has
// some, and every triangle meeting the bounds (x, y) of those (their rays
// cross no other), so that rays cast a triangle are exact there.
std::vector<vtkIdType> NearTriangles(vtkPoints* points, const std::vector<vtkIdType>& triangles,
  const vtkSlicemapGrid& grid, const int extent[6], const std::vector<vtkIdType>& shared)
{
  const std::vector<int> span = TileSpans(points, triangles, grid, extent);
  const size_t n = triangles.size() / 3;
  const int lo[2] = { -1, -1 },
            hi[2] = { (extent[1] - extent[0]) / TileColumns + 1,
              (extent[3] - extent[2]) / TileColumns + 1 };
  const vtkIdType width = hi[0] - lo[0] + 1;
  std::vector<unsigned char> mask(static_cast<size_t>(width * (hi[1] - lo[1] + 1)), 0);
  const vtkIdType nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  for (vtkIdType v : shared)
  {
    mask[(v / nx % ny / TileColumns - lo[1]) * width + v % nx / TileColumns - lo[0]] = 1;
  }
  // over the tiles of triangle t: whether one is `marked`, or mark them 2
  const auto visit = [&](size_t t, unsigned char marked, bool mark)
  {
    bool found = false;
    for (int y = span[4 * t + 2]; y <= span[4 * t + 3]; ++y)
    {
      for (int x = span[4 * t]; x <= span[4 * t + 1]; ++x)
      {
        unsigned char& m = mask[(y - lo[1]) * width + x - lo[0]];
        found = found || (m != 0 && m <= marked);
        m = mark && m == 0 ? 2 : m;
      }
    }
    return found;
  };
  std::vector<size_t> first;
  for (size_t t = 0; t < n; ++t)
  {
    if (visit(t, 1, false))
    {
      first.push_back(t);
    }
  }
  for (size_t t : first)
  {
    visit(t, 0, true);
  }
  std::vector<vtkIdType> near;
  for (size_t t = 0; t < n; ++t)
  {
    if (visit(t, 2, false))
    {
      near.insert(near.end(), triangles.begin() + 3 * t, triangles.begin() + 3 * t + 3);
    }
  }
  return near;
}

// The whole input's fractions of the `shared` voxels (indices into `extent`)
// into `fractions`, swept over their bounds. Returns their sum.
double BoxFractions(vtkSlicemapVolumeFraction& whole, const int extent[6],
  const std::vector<vtkIdType>& shared, vtkDataArray* fractions)
{
  const vtkIdType nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const auto voxel = [&](vtkIdType v, int ijk[3])
  {
    ijk[0] = extent[0] + static_cast<int>(v % nx);
    ijk[1] = extent[2] + static_cast<int>(v / nx % ny);
    ijk[2] = extent[4] + static_cast<int>(v / nx / ny);
  };
  int box[6] = { extent[1], extent[0], extent[3], extent[2], extent[5], extent[4] };
  for (vtkIdType v : shared)
  {
    int ijk[3];
    voxel(v, ijk);
    for (int a = 0; a < 3; ++a)
    {
      box[2 * a] = std::min(box[2 * a], ijk[a]);
      box[2 * a + 1] = std::max(box[2 * a + 1], ijk[a]);
    }
  }
  std::vector<double> values(static_cast<size_t>(NumberOfVoxels(box)));
  whole.Compute(box, values.data());
  double sum = 0.0;
  for (vtkIdType v : shared)
  {
    int ijk[3];
    voxel(v, ijk);
    const double value = values[VoxelIndex(box, ijk[0], ijk[1], ijk[2])];
    fractions->SetTuple1(v, value);
    sum += value;
  }
  return sum;
}

// The whole input's fractions of the `shared` voxels (indices into `extent`)
// into `fractions`, swept tile by tile: the columns of each tile of 32 x 32
// that has some, over their z range (the cost follows the voxels, not the
// grid). Returns their sum.
double TileFractions(vtkSlicemapVolumeFraction& whole, const int extent[6],
  const std::vector<vtkIdType>& shared, vtkDataArray* fractions)
{
  constexpr int tile = TileColumns;
  const vtkIdType nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const vtkIdType tilesX = (nx + tile - 1) / tile;
  struct Voxel
  {
    vtkIdType Tile, Index;
    int IJK[3];
  };
  std::vector<Voxel> voxels;
  for (vtkIdType v : shared)
  {
    const int i = static_cast<int>(v % nx), j = static_cast<int>(v / nx % ny);
    voxels.push_back({ j / tile * tilesX + i / tile, v,
      { extent[0] + i, extent[2] + j, extent[4] + static_cast<int>(v / nx / ny) } });
  }
  std::sort(voxels.begin(), voxels.end(),
    [](const Voxel& a, const Voxel& b)
    { return a.Tile < b.Tile || (a.Tile == b.Tile && a.Index < b.Index); });
  std::vector<double> values;
  double sum = 0.0;
  for (size_t a = 0, b = 0; a < voxels.size(); a = b)
  {
    const int tx = static_cast<int>(voxels[a].Tile % tilesX) * tile + extent[0];
    const int ty = static_cast<int>(voxels[a].Tile / tilesX) * tile + extent[2];
    int box[6] = { tx, std::min(tx + tile - 1, extent[1]), ty, std::min(ty + tile - 1, extent[3]),
      extent[5], extent[4] };
    for (b = a; b < voxels.size() && voxels[b].Tile == voxels[a].Tile; ++b)
    {
      box[4] = std::min(box[4], voxels[b].IJK[2]);
      box[5] = std::max(box[5], voxels[b].IJK[2]);
    }
    values.resize(static_cast<size_t>(NumberOfVoxels(box)));
    whole.Compute(box, values.data());
    for (size_t c = a; c < b; ++c)
    {
      const int* ijk = voxels[c].IJK;
      const double value = values[VoxelIndex(box, ijk[0], ijk[1], ijk[2])];
      fractions->SetTuple1(voxels[c].Index, value);
      sum += value;
    }
  }
  return sum;
}
}

void vtkSlicemapVoxelizerBase::AddVolumeFraction(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  vtkImageData* output)
{
  if (!this->GenerateVolumeFraction)
  {
    return;
  }
  const double start = vtkTimerLog::GetUniversalTime();
  vtkSmartPointer<vtkDataArray> fractions =
    NewFractions(this->VolumeFractionPrecision, NumberOfVoxels(extent));
  vtkSlicemapVolumeFraction fraction;
  this->PrepareFraction(points, triangles, grid, fraction);
  auto* doubles = vtkDoubleArray::SafeDownCast(fractions);
  const double sum = doubles
    ? fraction.Compute(extent, doubles->GetPointer(0))
    : fraction.Compute(extent, vtkFloatArray::SafeDownCast(fractions)->GetPointer(0));
  this->FractionVolume = sum * grid.Spacing(0) * grid.Spacing(1) * grid.Spacing(2);
  this->WarnFractionRange(fraction.GetNumberOfOutOfRange());
  output->GetPointData()->AddArray(fractions);
  this->AddStage("fraction", vtkTimerLog::GetUniversalTime() - start);
}

void vtkSlicemapVoxelizerBase::WarnFractionRange(vtkIdType outOfRange)
{
  if (outOfRange > 0)
  {
    vtkWarningMacro(<< outOfRange
                    << " volume fractions were off [0, 1] by more than rounding (clamped): "
                       "the mesh has coplanar overlapping faces or is not closed.");
  }
}

bool vtkSlicemapVoxelizerBase::KeepFractionPart(
  vtkPoints* points, const std::vector<vtkIdType>& triangles, vtkSlicemapFractionPart& part)
{
  if (!this->CheckFractionMesh(points, triangles, part.Label))
  {
    return false;
  }
  part.Points = points;
  part.Triangles.assign(triangles.begin(), triangles.begin() + 3 * this->NumberOfTriangles);
  part.Welded = this->WeldedIds;
  return true;
}

void vtkSlicemapVoxelizerBase::AddLabelFractions(const std::vector<vtkSlicemapFractionPart>& parts,
  const std::vector<vtkSlicemapLabelOverlap::Solid>& solids, const vtkSlicemapGrid& grid,
  const int extent[6], vtkImageData* output)
{
  if (!this->GenerateVolumeFraction)
  {
    return;
  }
  const double start = vtkTimerLog::GetUniversalTime();
  const double voxelVolume = grid.Spacing(0) * grid.Spacing(1) * grid.Spacing(2);
  vtkSmartPointer<vtkDataArray> fractions =
    NewFractions(this->VolumeFractionPrecision, NumberOfVoxels(extent));
  fractions->Fill(0.0);
  vtkDataArray* labels = output->GetPointData()->GetArray("Labels");
  vtkNew<vtkDoubleArray> volumes;
  volumes->SetName("LabelFractionVolumes");
  // a part's block of fractions (Compute writes each value: not zeroed first)
  std::unique_ptr<double[]> values;
  vtkIdType allocated = 0;
  Background background;
  double sum = 0.0;
  vtkIdType outOfRange = 0;
  this->NumberOfCrossingTriangles = 0;
  for (size_t l = 0; l < parts.size(); ++l)
  {
    // the part's fractions over its block within the extent (0 beyond it)
    int sub[6];
    for (int a = 0; a < 3; ++a)
    {
      sub[2 * a] = std::max(solids[l].Extent[2 * a], extent[2 * a]);
      sub[2 * a + 1] = std::min(solids[l].Extent[2 * a + 1], extent[2 * a + 1]);
    }
    double volume = 0.0;
    if (parts[l].Points && !parts[l].Triangles.empty() && sub[0] <= sub[1] && sub[2] <= sub[3] &&
      sub[4] <= sub[5])
    {
      vtkSlicemapVolumeFraction fraction;
      fraction.Prepare(parts[l].Points, parts[l].Triangles.data(),
        static_cast<vtkIdType>(parts[l].Triangles.size() / 3), grid, this->FractionFillRule(),
        parts[l].Welded.empty() ? nullptr : parts[l].Welded.data());
      if (NumberOfVoxels(sub) > allocated)
      {
        allocated = NumberOfVoxels(sub);
        values.reset(new double[static_cast<size_t>(allocated)]);
      }
      volume = fraction.Compute(sub, values.get());
      outOfRange += fraction.GetNumberOfOutOfRange();
      this->NumberOfCrossingTriangles += fraction.GetNumberOfCrossingTriangles();
      sum +=
        ScatterArrays(labels, parts[l].Label, extent, sub, values.get(), fractions, background);
    }
    volumes->InsertNextValue(volume * voxelVolume);
  }
  sum += this->SettleBackground(parts, grid, extent, background, fractions);
  this->FractionVolume = sum * voxelVolume;
  this->WarnFractionRange(outOfRange);
  output->GetPointData()->AddArray(fractions);
  output->GetFieldData()->AddArray(volumes);
  this->AddStage("fraction", vtkTimerLog::GetUniversalTime() - start);
}

double vtkSlicemapVoxelizerBase::SettleBackground(const std::vector<vtkSlicemapFractionPart>& parts,
  const vtkSlicemapGrid& grid, const int extent[6],
  std::vector<std::pair<vtkIdType, double>>& background, vtkDataArray* fractions)
{
  // A voxel with label 0 that one part reaches has that part's fraction (no
  // other part's surface meets its box, which is then outside them all);
  // those that several reach take the whole input's.
  vtkSMPTools::Sort(background.begin(), background.end());
  double sum = 0.0;
  std::vector<vtkIdType> shared;
  for (size_t i = 0, j; i < background.size(); i = j)
  {
    for (j = i + 1; j < background.size() && background[j].first == background[i].first; ++j)
    {
    }
    const vtkIdType v = background[i].first;
    if (j == i + 1)
    {
      fractions->SetTuple1(v, background[i].second);
      sum += background[i].second;
      continue;
    }
    shared.push_back(v);
  }
  if (shared.empty())
  {
    return sum;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::vector<vtkIdType> triangles, welded;
  WholeMesh(parts, points, triangles, welded);
  const std::vector<vtkIdType> near = NearTriangles(points, triangles, grid, extent, shared);
  vtkSlicemapVolumeFraction whole;
  if (2 * near.size() <= triangles.size())
  {
    // the triangles near them (a ray each), tile by tile
    whole.Prepare(points, near.data(), static_cast<vtkIdType>(near.size() / 3), grid,
      this->FractionFillRule(), nullptr, true);
    return sum + TileFractions(whole, extent, shared, fractions);
  }
  // most are near (a ray a component is cheaper): the whole input over their bounds
  whole.Prepare(points, triangles.data(), static_cast<vtkIdType>(triangles.size() / 3), grid,
    this->FractionFillRule(), welded.empty() ? nullptr : welded.data());
  return sum + BoxFractions(whole, extent, shared, fractions);
}

int vtkSlicemapVoxelizerBase::FractionFillRule() const
{
  // on a closed mesh the winding rule is nonzero
  return this->FillRule == PARITY ? PARITY : NONZERO;
}
