// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapSurfaceAttributes.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapTriangleGeometry.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace
{
using namespace vtkSlicemapTriangleGeometry;

// Relative margin of the separation tests: far above their rounding errors
// (a few units of 1e-16 of the magnitudes involved), so that a box the triangle
// touches is never rejected; a box it misses by less is kept (a near-tie).
constexpr double RelativeMargin = 1e-12;

// A triangle's separating axes but the box normals (its normal, edge x box
// axis; the null ones left out) and its projection [Min, Max] onto each,
// widened by Margin: the closed boxes it touches pass every axis, those it
// misses by more than the margin fail one, or a box normal: the boxes visited
// are those that meet the triangle's bounding box, which the box normals
// alone cannot separate. `maxFace[c]`: the largest |coordinate| of a face.
struct SeparatingAxes
{
  void Set(const double v[3][3], const double maxFace[3])
  {
    this->Count = 0;
    for (int c = 0; c < 3; ++c)
    {
      this->Scale[c] =
        maxFace[c] + std::max({ std::fabs(v[0][c]), std::fabs(v[1][c]), std::fabs(v[2][c]) });
    }
    double e[3][3], normal[3], magnitude[3];
    for (int j = 0; j < 3; ++j)
    {
      Subtract(v[(j + 1) % 3], v[j], e[j]);
    }
    Cross(e[0], e[1], normal);
    for (int c = 0; c < 3; ++c)
    {
      // the normal's products before they cancel: its error's scale
      const int i = (c + 1) % 3, j = (c + 2) % 3;
      magnitude[c] = std::fabs(e[0][i] * e[1][j]) + std::fabs(e[0][j] * e[1][i]);
    }
    this->Add(normal, magnitude, v);
    for (int j = 0; j < 3; ++j)
    {
      const double axes[3][3] = { { 0.0, e[j][2], -e[j][1] }, { -e[j][2], 0.0, e[j][0] },
        { e[j][1], -e[j][0], 0.0 } };
      for (const auto& axis : axes)
      {
        const double absolute[3] = { std::fabs(axis[0]), std::fabs(axis[1]), std::fabs(axis[2]) };
        this->Add(axis, absolute, v);
      }
    }
  }

  void Add(const double a[3], const double magnitude[3], const double v[3][3])
  {
    if (a[0] == 0.0 && a[1] == 0.0 && a[2] == 0.0)
    {
      return; // projects everything to 0: separates nothing
    }
    Copy(a, this->Axis[this->Count]);
    const double p0 = Dot(a, v[0]), p1 = Dot(a, v[1]), p2 = Dot(a, v[2]);
    const double margin = RelativeMargin * Dot(magnitude, this->Scale);
    this->Min[this->Count] = std::min({ p0, p1, p2 }) - margin;
    this->Max[this->Count] = std::max({ p0, p1, p2 }) + margin;
    ++this->Count;
  }

  // Closed sets: a box that only touches the triangle overlaps it.
  bool Touches(const double lo[3], const double hi[3]) const
  {
    for (int k = 0; k < this->Count; ++k)
    {
      const double* a = this->Axis[k];
      double boxMin = 0.0, boxMax = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        boxMin += a[c] * (a[c] > 0.0 ? lo[c] : hi[c]);
        boxMax += a[c] * (a[c] > 0.0 ? hi[c] : lo[c]);
      }
      if (this->Max[k] < boxMin || this->Min[k] > boxMax)
      {
        return false;
      }
    }
    return true;
  }

  double Scale[3];
  double Axis[10][3];
  double Min[10], Max[10];
  int Count = 0;
};

// The area of the part of triangle v inside the closed box [lo, hi]: the
// triangle clipped by the box's six planes (Sutherland-Hodgman; each plane
// adds at most one corner).
double ClippedArea(const double v[3][3], const double lo[3], const double hi[3])
{
  bool inside = true; // most triangles of a fine mesh: no clipping
  for (int c = 0; c < 3; ++c)
  {
    inside = inside && std::min({ v[0][c], v[1][c], v[2][c] }) >= lo[c] &&
      std::max({ v[0][c], v[1][c], v[2][c] }) <= hi[c];
  }
  if (inside)
  {
    double e1[3], e2[3], n[3];
    Subtract(v[1], v[0], e1);
    Subtract(v[2], v[0], e2);
    Cross(e1, e2, n);
    return 0.5 * std::sqrt(Dot(n, n));
  }
  double polygon[2][9][3];
  int n = 3;
  for (int j = 0; j < 3; ++j)
  {
    Copy(v[j], polygon[0][j]);
  }
  int from = 0;
  for (int plane = 0; plane < 6 && n > 0; ++plane)
  {
    const int a = plane / 2;
    const double c = plane % 2 ? hi[a] : lo[a];
    const double sign = plane % 2 ? -1.0 : 1.0; // inside: sign * (x - c) >= 0
    const double(*in)[3] = polygon[from];
    double(*out)[3] = polygon[1 - from];
    int m = 0;
    for (int i = 0; i < n; ++i)
    {
      const double* p = in[i];
      const double* q = in[(i + 1) % n];
      const double dp = sign * (p[a] - c), dq = sign * (q[a] - c);
      if (dp >= 0.0)
      {
        Copy(p, out[m++]);
      }
      if ((dp >= 0.0) != (dq >= 0.0))
      {
        const double t = dp / (dp - dq);
        for (int k = 0; k < 3; ++k)
        {
          out[m][k] = p[k] + t * (q[k] - p[k]);
        }
        ++m;
      }
    }
    n = m;
    from = 1 - from;
  }
  double sum[3] = { 0.0, 0.0, 0.0 };
  const double(*p)[3] = polygon[from];
  for (int i = 1; i + 1 < n; ++i)
  {
    double e1[3], e2[3], c[3];
    Subtract(p[i], p[0], e1);
    Subtract(p[i + 1], p[0], e2);
    Cross(e1, e2, c);
    sum[0] += c[0];
    sum[1] += c[1];
    sum[2] += c[2];
  }
  return 0.5 * std::sqrt(Dot(sum, sum));
}

// Triangles ahead whose points are fetched into the cache: a subdivided or
// merged mesh's points lie far apart in memory, and their loads dominated.
constexpr vtkIdType PrefetchDistance = 16;

// A colour component: rounded, clamped to [0, 255] (NaN: 0).
unsigned char ToColour(double x)
{
  return x > 0.0 ? static_cast<unsigned char>(std::min(x + 0.5, 255.0)) : 0;
}

// The names of the arrays of `data`, for an error message; not the filter's
// own (named vtkSlicemap..., such as the block labels of a composite input).
std::string ArrayNames(vtkFieldData* data)
{
  std::string names;
  for (int i = 0; i < data->GetNumberOfArrays(); ++i)
  {
    const char* name = data->GetAbstractArray(i)->GetName();
    if (name && std::string(name).rfind("vtkSlicemap", 0) == 0)
    {
      continue;
    }
    names += (names.empty() ? "" : ", ") + std::string(name ? name : "(unnamed)");
  }
  return names.empty() ? "none" : names;
}
}

bool vtkSlicemapSurfaceAttributes::SetArrays(
  vtkPolyData* input, const std::vector<std::string>& names, std::string& error)
{
  this->Sources.clear();
  for (const std::string& name : names)
  {
    vtkAbstractArray* array = input->GetPointData()->GetAbstractArray(name.c_str());
    const bool onCells = array == nullptr;
    array = onCells ? input->GetCellData()->GetAbstractArray(name.c_str()) : array;
    std::ostringstream why;
    auto* data = vtkDataArray::SafeDownCast(array);
    const vtkIdType needed = onCells ? input->GetNumberOfCells() : input->GetNumberOfPoints();
    if (!array)
    {
      why << "the input has no point or cell array \"" << name
          << "\"; point arrays: " << ArrayNames(input->GetPointData())
          << "; cell arrays: " << ArrayNames(input->GetCellData());
    }
    else if (!data)
    {
      why << (onCells ? "cell" : "point") << " array \"" << name << "\" is a "
          << array->GetClassName() << ": only numeric arrays can be carried into voxels";
    }
    else if (data->GetNumberOfTuples() < needed)
    {
      why << (onCells ? "cell" : "point") << " array \"" << name << "\" has "
          << data->GetNumberOfTuples() << " tuples for " << needed
          << (onCells ? " cells" : " points");
    }
    else if (name == "Occupancy")
    {
      why << "\"Occupancy\" is the output's own array: rename the input's";
    }
    if (!why.str().empty())
    {
      error = "Attributes: " + why.str() + ".";
      this->Sources.clear();
      return false;
    }
    this->Sources.push_back(Source{ name, onCells,
      data->GetDataType() == VTK_UNSIGNED_CHAR &&
        (data->GetNumberOfComponents() == 3 || data->GetNumberOfComponents() == 4),
      data->GetNumberOfComponents(), data, {} });
  }
  return true;
}

double vtkSlicemapSurfaceAttributes::BytesPerVoxel() const
{
  double bytes = 0.0;
  for (const Source& source : this->Sources)
  {
    bytes += source.Components * (source.Colour ? 1.0 : 4.0);
  }
  return bytes;
}

void vtkSlicemapSurfaceAttributes::SetTriangles(vtkPoints* points, const vtkIdType* triangles,
  vtkIdType numberOfTriangles, const vtkIdType* cells, vtkIdType firstCell)
{
  vtkSlicemapTriangleGeometry::CopyPoints(points, this->Points);
  // the arrays' tuples as float (the outputs' precision), read once
  for (Source& source : this->Sources)
  {
    vtkDataArray* data = source.Data;
    const int m = source.Components;
    source.Values.resize(static_cast<size_t>(data->GetNumberOfTuples()) * m);
    vtkSMPTools::For(0, data->GetNumberOfTuples(),
      [&](vtkIdType b, vtkIdType e)
      {
        std::vector<double> tuple(m);
        for (vtkIdType i = b; i < e; ++i)
        {
          data->GetTuple(i, tuple.data());
          std::copy(tuple.begin(), tuple.end(), source.Values.begin() + i * m);
        }
      });
  }
  this->Triangles = triangles;
  this->NumberOfTriangles = numberOfTriangles;
  this->Cells = cells;
  this->FirstCell = firstCell;
}

// One Compute: the grid's faces, the extent, the slabs of its z slices and the
// triangles reaching each, the reduction and the output arrays.
class vtkSlicemapSurfaceAttributes::Walk
{
public:
  Walk(const vtkSlicemapSurfaceAttributes& owner, const vtkSlicemapGrid& grid, const int extent[6],
    int reduction, double fill)
    : Owner(owner)
    , Grid(grid)
    , Reduction(reduction)
    , Fill(fill)
  {
    std::copy(extent, extent + 6, this->Extent);
    for (int a = 0; a < 3; ++a)
    {
      this->Faces[a].resize(grid.Dims[a] + 1);
      this->Centres[a].resize(grid.Dims[a]);
      for (int k = 0; k <= grid.Dims[a]; ++k)
      {
        this->Faces[a][k] = grid.Bounds[2 * a] + k * grid.Spacing(a); // as the exact backend's
        if (k < grid.Dims[a])
        {
          this->Centres[a][k] = grid.Center(a, k);
        }
      }
      this->PerUnit[a] = 1.0 / grid.Spacing(a);
      this->MaxFace[a] =
        std::max(std::fabs(this->Faces[a].front()), std::fabs(this->Faces[a].back()));
    }
    this->PerFaceArea = std::min({ this->PerUnit[0] * this->PerUnit[1],
      this->PerUnit[1] * this->PerUnit[2], this->PerUnit[0] * this->PerUnit[2] });
    for (const Source& source : owner.Sources)
    {
      this->Components += source.Components;
      this->PointArrays = this->PointArrays || !source.OnCells;
    }
    this->Stride = 1 + this->Components * (reduction == AREA ? 2 : 1) + (reduction == AREA);
    this->NX = extent[1] - extent[0] + 1;
    this->NY = extent[3] - extent[2] + 1;
  }

  std::vector<vtkSmartPointer<vtkDataArray>> Run();

private:
  // A thread's accumulators of one slab's voxels, zero but where Touched says.
  struct Accumulators
  {
    std::vector<float> Values; // float: half the memory the walk visits at random
    std::vector<vtkIdType> Touched;
  };
  bool Range(vtkIdType t, double v[3][3], int first[3], int last[3], bool& all) const;
  void Bucket(int depth);
  void Slab(int s, Accumulators& accumulators) const;
  void Accumulate(vtkIdType t, const double v[3][3], const double centre[3], const double lo[3],
    const double hi[3], float* acc) const;
  void Finish(const float* acc, vtkIdType voxel) const;
  vtkIdType CellOf(vtkIdType t) const
  {
    return this->Owner.Cells ? this->Owner.Cells[t] : this->Owner.FirstCell + t;
  }
  void Prefetch(vtkIdType t) const
  {
    for (int k = 0; k < 3; ++k)
    {
      __builtin_prefetch(this->Owner.Points.data() + 3 * this->Owner.Triangles[3 * t + k]);
    }
  }

  const vtkSlicemapSurfaceAttributes& Owner;
  const vtkSlicemapGrid& Grid;
  int Extent[6];
  int Reduction;
  double Fill;
  std::vector<double> Faces[3];
  std::vector<double> Centres[3];
  double PerUnit[3]; // voxels a unit of length
  double PerFaceArea;
  double MaxFace[3];
  int Components = 0;
  bool PointArrays = false;
  int Stride = 1; // accumulator values a voxel: count, values[, weight, plain values]
  vtkIdType NX, NY;
  int Depth = 1;                     // z slices a slab
  std::vector<vtkIdType> SlabStarts; // triangles of slab s: SlabTriangles[starts[s], starts[s+1])
  std::vector<vtkIdType> SlabTriangles;
  std::vector<float*> FloatOutputs; // per source: one of the two
  std::vector<unsigned char*> ColourOutputs;
};

// Triangle t's corners and the voxels of the extent its bounding box meets;
// `all`: that box lies in the grid's and meets at most two voxels, which then
// each hold a corner (the lowest and the highest along their axis): all touch.
bool vtkSlicemapSurfaceAttributes::Walk::Range(
  vtkIdType t, double v[3][3], int first[3], int last[3], bool& all) const
{
  int boxes = 1;
  bool inGrid = true;
  const vtkIdType* ids = this->Owner.Triangles + 3 * t;
  for (int j = 0; j < 3; ++j)
  {
    Copy(&this->Owner.Points[3 * ids[j]], v[j]);
  }
  for (int a = 0; a < 3; ++a)
  {
    const double lo = std::min({ v[0][a], v[1][a], v[2][a] });
    const double hi = std::max({ v[0][a], v[1][a], v[2][a] });
    // voxels k with face k <= hi and face k + 1 >= lo, from a guess made exact
    const std::vector<double>& f = this->Faces[a];
    const int n = this->Grid.Dims[a];
    const double perUnit = this->PerUnit[a];
    auto guess = [&](double x)
    {
      const double k = (x - f[0]) * perUnit;
      return k > 0.0 ? (k < n - 1 ? static_cast<int>(k) : n - 1) : 0;
    };
    int i = guess(lo), l = guess(hi);
    while (i > 0 && f[i] >= lo)
    {
      --i;
    }
    while (i < n && !(f[i + 1] >= lo))
    {
      ++i;
    }
    while (l < n - 1 && f[l + 1] <= hi)
    {
      ++l;
    }
    while (l >= 0 && !(f[l] <= hi))
    {
      --l;
    }
    boxes *= l - i + 1;
    inGrid = inGrid && f[0] <= lo && hi <= f[n];
    first[a] = std::max(i, this->Extent[2 * a]);
    last[a] = std::min(l, this->Extent[2 * a + 1]);
    if (first[a] > last[a])
    {
      return false;
    }
  }
  all = inGrid && boxes <= 2;
  return true;
}

void vtkSlicemapSurfaceAttributes::Walk::Bucket(int depth)
{
  this->Depth = depth;
  const int slabs = (this->Extent[5] - this->Extent[4]) / depth + 1;
  const vtkIdType n = this->Owner.NumberOfTriangles;
  // first and last slab (-1: none) and first row of each triangle
  std::vector<int> span(3 * static_cast<size_t>(n), -1);
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      double v[3][3];
      int first[3], last[3];
      bool all;
      for (vtkIdType t = b; t < e; ++t)
      {
        if (t + PrefetchDistance < e)
        {
          this->Prefetch(t + PrefetchDistance);
        }
        if (this->Range(t, v, first, last, all))
        {
          span[3 * t] = (first[2] - this->Extent[4]) / depth;
          span[3 * t + 1] = (last[2] - this->Extent[4]) / depth;
          span[3 * t + 2] = first[1] - this->Extent[2];
        }
      }
    });
  // A counting sort by (slab, first row, triangle): a slab's triangles sweep
  // its rows, so that the accumulators they visit stay in the cache, in an
  // order that does not depend on the threads.
  const vtkIdType rows = this->NY;
  std::vector<vtkIdType> starts(slabs * rows + 1, 0);
  for (vtkIdType t = 0; t < n; ++t)
  {
    for (int s = span[3 * t]; s >= 0 && s <= span[3 * t + 1]; ++s)
    {
      ++starts[s * rows + span[3 * t + 2] + 1];
    }
  }
  std::partial_sum(starts.begin(), starts.end(), starts.begin());
  this->SlabTriangles.resize(starts.back());
  std::vector<vtkIdType> next(starts.begin(), starts.end() - 1);
  for (vtkIdType t = 0; t < n; ++t)
  {
    for (int s = span[3 * t]; s >= 0 && s <= span[3 * t + 1]; ++s)
    {
      this->SlabTriangles[next[s * rows + span[3 * t + 2]]++] = t;
    }
  }
  this->SlabStarts.resize(slabs + 1);
  for (int s = 0; s <= slabs; ++s)
  {
    this->SlabStarts[s] = starts[s * rows];
  }
}

void vtkSlicemapSurfaceAttributes::Walk::Accumulate(vtkIdType t, const double v[3][3],
  const double centre[3], const double lo[3], const double hi[3], float* acc) const
{
  double w[3] = { 0.0, 0.0, 0.0 };
  if (this->PointArrays)
  {
    ClosestBarycentric(v, centre, w);
  }
  // in units of a voxel face's area, which float holds at any scale
  const auto weight =
    static_cast<float>(this->Reduction == AREA ? ClippedArea(v, lo, hi) * this->PerFaceArea : 1.0);
  const bool first = acc[0] == 0.0F;
  acc[0] += 1.0F;
  const int n = this->Components;
  if (this->Reduction == AREA)
  {
    acc[1 + 2 * n] += weight;
  }
  const vtkIdType* ids = this->Owner.Triangles + 3 * t;
  const vtkIdType cell = this->CellOf(t);
  int c = 0;
  for (const Source& source : this->Owner.Sources)
  {
    const int m = source.Components;
    const float* values = source.Values.data();
    for (int k = 0; k < m; ++k, ++c)
    {
      const auto x = static_cast<float>(source.OnCells ? values[cell * m + k]
                                                       : w[0] * values[ids[0] * m + k] +
            w[1] * values[ids[1] * m + k] + w[2] * values[ids[2] * m + k]);
      float& value = acc[1 + c];
      switch (this->Reduction)
      {
        case MAX:
          value = first ? x : std::max(value, x);
          break;
        case MIN:
          value = first ? x : std::min(value, x);
          break;
        case AREA:
          value += weight * x;
          acc[1 + n + c] += x;
          break;
        default:
          value += x;
      }
    }
  }
}

void vtkSlicemapSurfaceAttributes::Walk::Finish(const float* acc, vtkIdType voxel) const
{
  const int n = this->Components;
  // the area-weighted mean, or the plain one where the triangles meet the box in no area
  const bool weighted = this->Reduction == AREA && acc[1 + 2 * n] > 0.0F;
  const float* sums = this->Reduction == AREA && !weighted ? acc + 1 + n : acc + 1;
  const double divisor = weighted ? acc[1 + 2 * n] : acc[0];
  const bool averaged = this->Reduction == MEAN || this->Reduction == AREA;
  int c = 0;
  for (size_t s = 0; s < this->Owner.Sources.size(); ++s)
  {
    const int m = this->Owner.Sources[s].Components;
    for (int k = 0; k < m; ++k, ++c)
    {
      const double x = averaged ? sums[c] / divisor : sums[c];
      if (unsigned char* colour = this->ColourOutputs[s])
      {
        colour[voxel * m + k] = ToColour(x);
      }
      else
      {
        this->FloatOutputs[s][voxel * m + k] = static_cast<float>(x);
      }
    }
  }
}

void vtkSlicemapSurfaceAttributes::Walk::Slab(int s, Accumulators& accumulators) const
{
  const int k0 = this->Extent[4] + s * this->Depth;
  const int k1 = std::min(k0 + this->Depth - 1, this->Extent[5]);
  const size_t size = static_cast<size_t>(this->NX * this->NY) * this->Depth * this->Stride;
  if (accumulators.Values.size() < size)
  {
    accumulators.Values.assign(size, 0.0F);
  }
  float* values = accumulators.Values.data();
  double v[3][3];
  int first[3], last[3];
  bool all;
  for (vtkIdType i = this->SlabStarts[s]; i < this->SlabStarts[s + 1]; ++i)
  {
    if (i + PrefetchDistance < this->SlabStarts[s + 1])
    {
      this->Prefetch(this->SlabTriangles[i + PrefetchDistance]);
    }
    if (i + 2 * PrefetchDistance < this->SlabStarts[s + 1])
    {
      // the ids the prefetch above reads later: in row order, triangles jump about
      __builtin_prefetch(this->Owner.Triangles + 3 * this->SlabTriangles[i + 2 * PrefetchDistance]);
    }
    const vtkIdType t = this->SlabTriangles[i];
    this->Range(t, v, first, last, all);
    SeparatingAxes axes; // separates nothing: only where not all touch
    if (!all)
    {
      axes.Set(v, this->MaxFace);
    }
    double lo[3], hi[3], centre[3];
    for (int z = std::max(first[2], k0); z <= std::min(last[2], k1); ++z)
    {
      lo[2] = this->Faces[2][z];
      hi[2] = this->Faces[2][z + 1];
      centre[2] = this->Centres[2][z];
      for (int y = first[1]; y <= last[1]; ++y)
      {
        lo[1] = this->Faces[1][y];
        hi[1] = this->Faces[1][y + 1];
        centre[1] = this->Centres[1][y];
        for (int x = first[0]; x <= last[0]; ++x)
        {
          lo[0] = this->Faces[0][x];
          hi[0] = this->Faces[0][x + 1];
          if (all || axes.Touches(lo, hi))
          {
            centre[0] = this->Centres[0][x];
            const vtkIdType voxel =
              ((z - k0) * this->NY + (y - this->Extent[2])) * this->NX + (x - this->Extent[0]);
            float* acc = values + voxel * this->Stride;
            if (acc[0] == 0.0)
            {
              accumulators.Touched.push_back(voxel);
            }
            this->Accumulate(t, v, centre, lo, hi, acc);
          }
        }
      }
    }
  }
  // the touched voxels' values (the others keep the fill value), their accumulators zeroed
  const vtkIdType offset = (k0 - this->Extent[4]) * this->NX * this->NY;
  for (vtkIdType voxel : accumulators.Touched)
  {
    float* acc = values + voxel * this->Stride;
    this->Finish(acc, offset + voxel);
    std::fill_n(acc, this->Stride, 0.0);
  }
  accumulators.Touched.clear();
}

std::vector<vtkSmartPointer<vtkDataArray>> vtkSlicemapSurfaceAttributes::Walk::Run()
{
  const vtkIdType voxels = this->NX * this->NY * (this->Extent[5] - this->Extent[4] + 1);
  std::vector<vtkSmartPointer<vtkDataArray>> arrays;
  for (const Source& source : this->Owner.Sources)
  {
    auto colour = vtkSmartPointer<vtkUnsignedCharArray>::New();
    auto floats = vtkSmartPointer<vtkFloatArray>::New();
    vtkSmartPointer<vtkDataArray> array;
    if (source.Colour)
    {
      array = colour;
    }
    else
    {
      array = floats;
    }
    array->SetName(source.Name.c_str());
    array->SetNumberOfComponents(source.Components);
    array->SetNumberOfTuples(voxels);
    this->ColourOutputs.push_back(source.Colour ? colour->GetPointer(0) : nullptr);
    this->FloatOutputs.push_back(source.Colour ? nullptr : floats->GetPointer(0));
    // the fill value everywhere first: the slabs write the shell's voxels
    const vtkIdType values = voxels * source.Components;
    unsigned char* u = this->ColourOutputs.back();
    float* f = this->FloatOutputs.back();
    const unsigned char fillColour = ToColour(this->Fill);
    const float fill = static_cast<float>(this->Fill);
    vtkSMPTools::For(0, values,
      [&](vtkIdType b, vtkIdType e)
      {
        if (u)
        {
          std::fill(u + b, u + e, fillColour);
        }
        else
        {
          std::fill(f + b, f + e, fill);
        }
      });
    arrays.push_back(array);
  }
  // Slabs of a few slices: several a thread, for balance, each with few
  // triangles reaching the next one (those are set up again there).
  const int slices = this->Extent[5] - this->Extent[4] + 1;
  const int threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  this->Bucket(std::min(8, std::max(1, slices / (8 * threads))));
  const int slabs = static_cast<int>(this->SlabStarts.size()) - 1;
  vtkSMPThreadLocal<Accumulators> accumulators;
  vtkSMPTools::For(0, slabs, 1,
    [&](vtkIdType b, vtkIdType e)
    {
      Accumulators& local = accumulators.Local();
      for (vtkIdType s = b; s < e; ++s)
      {
        this->Slab(static_cast<int>(s), local);
      }
    });
  return arrays;
}

std::vector<vtkSmartPointer<vtkDataArray>> vtkSlicemapSurfaceAttributes::Compute(
  const vtkSlicemapGrid& grid, const int extent[6], int reduction, double fill) const
{
  return Walk(*this, grid, extent, reduction, fill).Run();
}
