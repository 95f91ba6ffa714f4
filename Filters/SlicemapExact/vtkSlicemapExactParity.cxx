// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapExactBackend.h"

#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapBoundaryWinding.h"
#include "vtkSlicemapExactSupport.h"
#include "vtkSlicemapGrid.h"
#include "vtkTimerLog.h"

// The crossing scans: orientation predicates of CGAL's kernel only (the
// Side_of_triangle_mesh path, with its heavy headers, is in
// vtkSlicemapExactSideOfMesh.cxx).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

using vtkSlicemapExactSupport::ChunkedFor;
using vtkSlicemapExactSupport::GatherPoints;

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Point3 = Kernel::Point_3;

/**
 * Sign (-1, +1) of orientation_2(x, y, p) after moving p to p + (e, e^2) for
 * an infinitely small e > 0. Never 0 for x != y. This is the tie rule: exact
 * point-in-triangle for a point in general position.
 */
inline int PerturbedSide(const Point2& x, const Point2& y, const Point2& p)
{
  const int s = static_cast<int>(CGAL::orientation(x, y, p));
  if (s != 0)
  {
    return s;
  }
  // p on line xy: cross((y - x), (e, e^2)) = dx e^2 - dy e.
  const double dy = y.y() - x.y();
  if (dy != 0)
  {
    return dy > 0 ? -1 : 1;
  }
  return y.x() - x.x() > 0 ? 1 : -1;
}

/**
 * Columns i in [0, n) with lo <= center[i] <= hi, as [first, last]
 * (first > last when none). Exact for the stored centers.
 */
inline void ColumnRange(const std::vector<double>& center, double origin, double spacing, double lo,
  double hi, int& first, int& last)
{
  const int n = static_cast<int>(center.size());
  double f = std::floor((lo - origin) / spacing - 0.5);
  double l = std::floor((hi - origin) / spacing - 0.5) + 1;
  f = std::max(0.0, std::min(static_cast<double>(n - 1), f));
  l = std::max(0.0, std::min(static_cast<double>(n - 1), l));
  first = static_cast<int>(f);
  last = static_cast<int>(l);
  while (first > 0 && center[first - 1] >= lo)
  {
    --first;
  }
  while (first < n && center[first] < lo)
  {
    ++first;
  }
  while (last < n - 1 && center[last + 1] <= hi)
  {
    ++last;
  }
  while (last >= 0 && center[last] > hi)
  {
    --last;
  }
}

/**
 * A signed crossing (nonzero fill rule): the first slice whose center lies
 * beyond it (NS when none) and the change of the winding number there.
 */
struct Crossing
{
  vtkIdType Column;
  int Slice;
  int Delta;
};

/**
 * One column's crossings, sorted by slice: the slices whose winding number
 * (the sum of the deltas of the crossings at or below them) is not 0 are to be
 * set. Toggles the column's bit (in word planes of `planeSize` words) at each
 * slice where that changes, so that parity's prefix XOR (ParityVoxelizer::Scan)
 * sets them: one write a change, where setting the slices, even a word at a
 * time, missed the cache on every word (a column's words are a plane apart).
 * Returns the column's total winding: not 0 for an open column, whose rest
 * then stays set, like parity's.
 */
int SweepColumn(
  const Crossing* begin, const Crossing* end, int ns, uint32_t* planes, vtkIdType planeSize)
{
  int winding = 0;
  for (const Crossing* c = begin; c != end; ++c)
  {
    const bool inside = winding != 0;
    winding += c->Delta;
    if (inside != (winding != 0) && c->Slice < ns)
    {
      planes[(c->Slice >> 5) * planeSize + c->Column] ^= 1u << (c->Slice & 31);
    }
  }
  return winding;
}

/**
 * Nonzero, per thread: a band's crossings as its triangles give them, then
 * by column (a counting sort; Start: its offsets).
 */
struct BandScratch
{
  std::vector<Crossing> Crossings, ByColumn;
  std::vector<vtkIdType> Start;
};

struct TriangleInfo
{
  int U0, U1, V0, V1; // columns whose centers lie in the projected bounding box
  int Orientation;    // orientation_2 of the projected triangle; 0 = skipped
};

/**
 * The parity/surface algorithm. Points are stored permuted to (u, v, axis).
 */
struct ParityVoxelizer
{
  const std::vector<double>* P = nullptr; // permuted points, 3 a point
  const std::vector<vtkIdType>* Tris = nullptr;
  std::vector<TriangleInfo> Info;
  std::vector<double> CU, CV; // column centers
  std::vector<double> Pos;    // faces (surface, NS + 1) or centers (solid, NS)
  // Adaptive grid: column c's positions are Near[c] + (j + offset) * (Far[c] - Near[c]) / NS
  // (offset 0.5 for centers, 0 for faces). RangesOnly: only find Near and Far.
  bool Adaptive = false;
  bool RangesOnly = false;
  double* Near = nullptr;
  double* Far = nullptr;
  double PosOrigin = 0, PosSpacing = 1;
  double OriginU = 0, OriginV = 0, SpacingU = 1, SpacingV = 1;
  int NU = 0, NV = 0, NS = 0;
  bool Solid = false;
  bool NonZero = false; // solid: winding number from signed crossings instead of parity
  // nonzero: the winding rule's samples (whole-grid columns: the block's
  // start at (U0, V0) along Axis), or nullptr
  const vtkSlicemapBoundaryWinding* Boundary = nullptr;
  int U0 = 0, V0 = 0, Axis = 2;
  // +1 when (u, v, axis) is a right-handed frame (axes z and x), -1 for y
  // ((x, z, y)): orientation_2 in (u, v) times this is the sign of the normal
  // along the axis.
  int Handedness = 1;
  int RowsPerBand = 4;
  std::vector<vtkIdType> BandOffsets; // NumberOfBands + 1
  std::vector<vtkIdType> BandTriangles;
  uint32_t* Planes = nullptr;
  mutable std::vector<unsigned char> Beyond;      // solid: parity of crossings past the last center
  mutable std::vector<vtkIdType> OddColumns;      // solid: per row, columns of odd total parity
  mutable vtkSMPThreadLocal<BandScratch> Scratch; // nonzero
  mutable std::vector<vtkIdType> UnbalancedColumns; // nonzero: per band, total winding != 0
  std::atomic<bool> BadId{ false };

  // The columns of `extent` and the positions along them (faces for
  // surface, centers for solid: the whole column, crossings beneath the
  // block count), in the permuted (u, v, axis) frame.
  void SetGrid(const vtkSlicemapGrid& grid, const int extent[6], bool solid, uint32_t* planes)
  {
    const int au = grid.AxisU(), av = grid.AxisV(), aa = grid.Axis;
    const int u0 = extent[2 * au], v0 = extent[2 * av];
    this->NU = extent[2 * au + 1] - u0 + 1;
    this->NV = extent[2 * av + 1] - v0 + 1;
    this->NS = grid.NS();
    this->U0 = u0;
    this->V0 = v0;
    this->Axis = aa;
    this->Solid = solid;
    this->Handedness = aa == 1 ? -1 : 1;
    this->Planes = planes;
    if (this->Solid)
    {
      this->Beyond.assign(static_cast<size_t>(this->NU) * this->NV, 0);
      this->OddColumns.assign(this->NV, 0);
    }
    this->SpacingU = grid.Spacing(au);
    this->SpacingV = grid.Spacing(av);
    this->OriginU = grid.Bounds[2 * au] + u0 * this->SpacingU; // for guesses only
    this->OriginV = grid.Bounds[2 * av] + v0 * this->SpacingV;
    this->CU.resize(this->NU);
    for (int u = 0; u < this->NU; ++u)
    {
      this->CU[u] = grid.Center(au, u0 + u);
    }
    this->CV.resize(this->NV);
    for (int v = 0; v < this->NV; ++v)
    {
      this->CV[v] = grid.Center(av, v0 + v);
    }
    const double s = grid.Spacing(aa);
    this->PosSpacing = s;
    if (this->Solid)
    {
      this->Pos.resize(this->NS);
      for (int k = 0; k < this->NS; ++k)
      {
        this->Pos[k] = grid.Center(aa, k);
      }
      this->PosOrigin = grid.Bounds[2 * aa] + 0.5 * s;
    }
    else
    {
      this->Pos.resize(this->NS + 1);
      for (int k = 0; k <= this->NS; ++k)
      {
        this->Pos[k] = grid.Bounds[2 * aa] + k * s;
      }
      this->PosOrigin = grid.Bounds[2 * aa];
    }
  }

  Point3 Vertex(vtkIdType id) const
  {
    const double* x = this->P->data() + 3 * id;
    return Point3(x[0], x[1], x[2]);
  }

  // Pass 1: projected orientation and column ranges of triangles [begin, end).
  void Classify(vtkIdType begin, vtkIdType end)
  {
    const vtkIdType npts = static_cast<vtkIdType>(this->P->size() / 3);
    const vtkIdType* ids = this->Tris->data();
    const double* p = this->P->data();
    for (vtkIdType t = begin; t < end; ++t)
    {
      TriangleInfo& info = this->Info[t];
      info.Orientation = 0;
      info.U0 = info.V0 = 0;
      info.U1 = info.V1 = -1;
      const vtkIdType i0 = ids[3 * t], i1 = ids[3 * t + 1], i2 = ids[3 * t + 2];
      if (i0 < 0 || i1 < 0 || i2 < 0 || i0 >= npts || i1 >= npts || i2 >= npts)
      {
        this->BadId = true;
        continue;
      }
      const double* a = p + 3 * i0;
      const double* b = p + 3 * i1;
      const double* c = p + 3 * i2;
      const double umin = std::min(a[0], std::min(b[0], c[0]));
      const double umax = std::max(a[0], std::max(b[0], c[0]));
      const double vmin = std::min(a[1], std::min(b[1], c[1]));
      const double vmax = std::max(a[1], std::max(b[1], c[1]));
      ColumnRange(this->CU, this->OriginU, this->SpacingU, umin, umax, info.U0, info.U1);
      if (info.U0 > info.U1)
      {
        continue;
      }
      ColumnRange(this->CV, this->OriginV, this->SpacingV, vmin, vmax, info.V0, info.V1);
      if (info.V0 > info.V1)
      {
        continue;
      }
      info.Orientation = static_cast<int>(
        CGAL::orientation(Point2(a[0], a[1]), Point2(b[0], b[1]), Point2(c[0], c[1])));
    }
  }

  // Counting sort of the triangles into bands of rows.
  void Bin()
  {
    const vtkIdType ntri = static_cast<vtkIdType>(this->Info.size());
    const int nbands = (this->NV + this->RowsPerBand - 1) / this->RowsPerBand;
    // visit(t, b) for every band b that the rows of a non-flat triangle t reach
    auto forEachBand = [this, ntri](auto&& visit)
    {
      for (vtkIdType t = 0; t < ntri; ++t)
      {
        const TriangleInfo& info = this->Info[t];
        if (info.Orientation == 0)
        {
          continue;
        }
        const int b0 = info.V0 / this->RowsPerBand, b1 = info.V1 / this->RowsPerBand;
        for (int b = b0; b <= b1; ++b)
        {
          visit(t, b);
        }
      }
    };
    this->BandOffsets.assign(nbands + 1, 0);
    forEachBand([this](vtkIdType, int b) { ++this->BandOffsets[b + 1]; });
    for (int b = 0; b < nbands; ++b)
    {
      this->BandOffsets[b + 1] += this->BandOffsets[b];
    }
    this->BandTriangles.resize(this->BandOffsets[nbands]);
    std::vector<vtkIdType> fill(this->BandOffsets.begin(), this->BandOffsets.end() - 1);
    forEachBand([this, &fill](vtkIdType t, int b) { this->BandTriangles[fill[b]++] = t; });
  }

  /**
   * Number of positions Pos[j] with Pos[j] <= d, where d is the depth at
   * which the plane of (a, b, c) crosses the column (uc, vc). `above` is the
   * orientation_3 sign of points beyond the crossing. `guess` seeds the search.
   */
  template <typename Position>
  int CountAtOrBelow(const Point3& a, const Point3& b, const Point3& c, int above, double uc,
    double vc, int guess, int n, const Position& pos) const
  {
    auto atOrBelow = [&](int j)
    { return static_cast<int>(CGAL::orientation(a, b, c, Point3(uc, vc, pos(j)))) != above; };
    int lo, hi; // the count lies in [lo, hi]
    if (guess > 0 && !atOrBelow(guess - 1))
    {
      // count <= guess - 1: gallop down.
      hi = guess - 1;
      lo = 0;
      int step = 1;
      for (;;)
      {
        const int j = hi - step;
        if (j < 0)
        {
          break;
        }
        if (atOrBelow(j))
        {
          lo = j + 1;
          break;
        }
        hi = j;
        step *= 2;
      }
    }
    else
    {
      // count >= guess: gallop up.
      lo = guess;
      hi = n;
      int step = 1;
      int j = lo;
      while (j < n)
      {
        if (!atOrBelow(j))
        {
          hi = j;
          break;
        }
        lo = j + 1;
        j = lo + step - 1;
        step *= 2;
      }
    }
    while (lo < hi)
    {
      const int mid = lo + (hi - lo) / 2;
      if (atOrBelow(mid))
      {
        lo = mid + 1;
      }
      else
      {
        hi = mid;
      }
    }
    return lo;
  }

  // Pass 2: crossings of the triangles of bands [begin, end).
  // Nonzero: the signed crossings of each band are swept into toggles of its
  // rows as soon as the band's triangles have given them (the band owns its
  // rows).
  void Crossings(vtkIdType begin, vtkIdType end) const
  {
    BandScratch& scratch = this->Scratch.Local();
    for (vtkIdType band = begin; band < end; ++band)
    {
      const int rowBegin = static_cast<int>(band) * this->RowsPerBand;
      const int rowEnd = std::min(this->NV, rowBegin + this->RowsPerBand) - 1;
      scratch.Crossings.clear();
      for (vtkIdType k = this->BandOffsets[band]; k < this->BandOffsets[band + 1]; ++k)
      {
        this->TriangleCrossings(this->BandTriangles[k], rowBegin, rowEnd, scratch.Crossings);
      }
      if (this->NonZero && !this->RangesOnly)
      {
        this->UnbalancedColumns[band] = this->WindingScan(rowBegin, rowEnd, scratch);
      }
    }
  }

  /**
   * Nonzero, rows [rowBegin, rowEnd]: sort the crossings by column and slice
   * and sweep each column into toggles. Returns the number of columns whose total
   * (crossings beyond the grid included) is not 0: they prove the mesh open.
   */
  vtkIdType WindingScan(int rowBegin, int rowEnd, BandScratch& scratch) const
  {
    const vtkIdType first = static_cast<vtkIdType>(rowBegin) * this->NU;
    const vtkIdType columns = static_cast<vtkIdType>(rowEnd - rowBegin + 1) * this->NU;
    std::vector<vtkIdType>& start = scratch.Start;
    start.assign(columns + 1, 0);
    for (const Crossing& c : scratch.Crossings)
    {
      ++start[c.Column - first + 1];
    }
    for (vtkIdType c = 0; c < columns; ++c)
    {
      start[c + 1] += start[c];
    }
    scratch.ByColumn.resize(scratch.Crossings.size());
    for (const Crossing& c : scratch.Crossings)
    {
      scratch.ByColumn[start[c.Column - first]++] = c;
    }
    const vtkIdType planeSize = static_cast<vtkIdType>(this->NU) * this->NV;
    vtkIdType unbalanced = 0;
    Crossing* end = scratch.ByColumn.data();
    for (vtkIdType c = 0; c < columns; ++c)
    {
      Crossing* begin = end;
      end = scratch.ByColumn.data() + start[c];
      if (begin == end)
      {
        continue;
      }
      std::sort(begin, end, [](const Crossing& x, const Crossing& y) { return x.Slice < y.Slice; });
      unbalanced += SweepColumn(begin, end, this->NS, this->Planes, planeSize) != 0 ? 1 : 0;
    }
    if (this->Boundary)
    {
      this->ToggleSamples(rowBegin, rowEnd, scratch);
    }
    return unbalanced;
  }

  /**
   * The winding rule, rows [rowBegin, rowEnd] (their crossings by column in
   * scratch, sorted by slice): a sampled slice k is inside by
   * vtkSlicemapBoundaryWinding::Inside() of its winding number W (the deltas
   * at or below it), not by W != 0; where the two differ, toggles at k and
   * k + 1 flip slice k alone in the prefix XOR.
   */
  void ToggleSamples(int rowBegin, int rowEnd, const BandScratch& scratch) const
  {
    const vtkIdType first = static_cast<vtkIdType>(rowBegin) * this->NU;
    const vtkIdType planeSize = static_cast<vtkIdType>(this->NU) * this->NV;
    const auto rows = this->Boundary->Rows(this->Axis, this->V0 + rowBegin, this->V0 + rowEnd + 1);
    for (const auto* sample = rows.first; sample != rows.second; ++sample)
    {
      int u, v;
      this->Boundary->ColumnUV(this->Axis, sample->Column, u, v);
      u -= this->U0;
      v -= this->V0;
      if (u < 0 || u >= this->NU || sample->Slice >= this->NS)
      {
        continue;
      }
      const vtkIdType column = static_cast<vtkIdType>(v) * this->NU + u;
      const vtkIdType c = column - first; // its crossings: ByColumn[Start[c - 1], Start[c])
      const Crossing* crossing = scratch.ByColumn.data() + (c > 0 ? scratch.Start[c - 1] : 0);
      const Crossing* end = scratch.ByColumn.data() + scratch.Start[c];
      int winding = 0;
      for (; crossing != end && crossing->Slice <= sample->Slice; ++crossing)
      {
        winding += crossing->Delta;
      }
      if (vtkSlicemapBoundaryWinding::Inside(winding, sample->Value) != (winding != 0))
      {
        for (int k = sample->Slice; k <= std::min(sample->Slice + 1, this->NS - 1); ++k)
        {
          this->Planes[(k >> 5) * planeSize + column] ^= 1u << (k & 31);
        }
      }
    }
  }

  // The crossings of triangle t with the columns of rows [rowBegin, rowEnd]
  // that it covers (point-in-triangle by the perturbed tie rule).
  void TriangleCrossings(
    vtkIdType t, int rowBegin, int rowEnd, std::vector<Crossing>& crossings) const
  {
    const vtkIdType* ids = this->Tris->data();
    const TriangleInfo& info = this->Info[t];
    const int o = info.Orientation;
    const Point3 a = this->Vertex(ids[3 * t]);
    const Point3 b = this->Vertex(ids[3 * t + 1]);
    const Point3 c = this->Vertex(ids[3 * t + 2]);
    const Point2 a2(a.x(), a.y()), b2(b.x(), b.y()), c2(c.x(), c.y());
    // Plane normal, for the floating-point guess of the crossing depth only.
    const double e1[3] = { b.x() - a.x(), b.y() - a.y(), b.z() - a.z() };
    const double e2[3] = { c.x() - a.x(), c.y() - a.y(), c.z() - a.z() };
    const double nx = e1[1] * e2[2] - e1[2] * e2[1];
    const double ny = e1[2] * e2[0] - e1[0] * e2[2];
    const double nz = e1[0] * e2[1] - e1[1] * e2[0];
    const int v0 = std::max(info.V0, rowBegin), v1 = std::min(info.V1, rowEnd);
    for (int v = v0; v <= v1; ++v)
    {
      const double vc = this->CV[v];
      for (int u = info.U0; u <= info.U1; ++u)
      {
        const double uc = this->CU[u];
        const Point2 p(uc, vc);
        if (PerturbedSide(a2, b2, p) != o || PerturbedSide(b2, c2, p) != o ||
          PerturbedSide(c2, a2, p) != o)
        {
          continue;
        }
        // Seed: the count of positions <= the (rounded) depth.
        const double d = a.z() - (nx * (uc - a.x()) + ny * (vc - a.y())) / nz;
        const vtkIdType column = static_cast<vtkIdType>(v) * this->NU + u;
        if (this->RangesOnly)
        {
          this->Near[column] = std::min(this->Near[column], d);
          this->Far[column] = std::max(this->Far[column], d);
          continue;
        }
        const int count = this->CountPositions(a, b, c, o, u, v, d);
        if (this->NonZero)
        {
          // Going up the column, a triangle facing down is entered (+1).
          crossings.push_back({ column, std::min(count, this->NS), -o * this->Handedness });
          continue;
        }
        this->MarkCrossing(u, v, count);
      }
    }
  }

  // The number of positions of column (u, v) at or below the crossing of the
  // plane of (a, b, c) with orientation `o`; `d` is its rounded depth.
  int CountPositions(
    const Point3& a, const Point3& b, const Point3& c, int o, int u, int v, double d) const
  {
    const int n = static_cast<int>(this->Pos.size());
    const double uc = this->CU[u], vc = this->CV[v];
    const vtkIdType column = static_cast<vtkIdType>(v) * this->NU + u;
    double origin = this->PosOrigin, spacing = this->PosSpacing;
    if (this->Adaptive)
    {
      spacing = (this->Far[column] - this->Near[column]) / this->NS;
      origin = this->Near[column] + (this->Solid ? 0.5 * spacing : 0.0);
    }
    double g = std::floor((d - origin) / spacing) + 1;
    int guess = n / 2;
    if (std::isfinite(g))
    {
      guess = static_cast<int>(std::max(0.0, std::min(static_cast<double>(n), g)));
    }
    // Beyond the crossing, orientation_3 has the sign of the projection.
    if (!this->Adaptive)
    {
      const double* pos = this->Pos.data();
      return this->CountAtOrBelow(a, b, c, o, uc, vc, guess, n, [pos](int j) { return pos[j]; });
    }
    const double base = this->Near[column];
    const double step = (this->Far[column] - base) / this->NS;
    const double offset = this->Solid ? 0.5 : 0.0;
    const int count = this->CountAtOrBelow(
      a, b, c, o, uc, vc, guess, n, [&](int j) { return base + (j + offset) * step; });
    // every crossing of the column lies in [near, far]: the first and last
    // slices are closed
    return this->Solid ? count : std::max(1, std::min(this->NS, count));
  }

  // Toggle (solid) or set (surface) the slice of column (u, v) that `count`
  // positions at or below its crossing give.
  void MarkCrossing(int u, int v, int count) const
  {
    int slice;
    if (this->Solid)
    {
      slice = count; // first center strictly beyond the crossing
      if (slice >= this->NS)
      {
        this->Beyond[static_cast<vtkIdType>(v) * this->NU + u] ^= 1;
        return;
      }
      uint32_t& word =
        this->Planes[(static_cast<vtkIdType>(slice >> 5) * this->NV + v) * this->NU + u];
      word ^= 1u << (slice & 31);
    }
    else
    {
      slice = count - 1; // faces[slice] <= d < faces[slice + 1]
      if (slice < 0 || slice >= this->NS)
      {
        return;
      }
      uint32_t& word =
        this->Planes[(static_cast<vtkIdType>(slice >> 5) * this->NV + v) * this->NU + u];
      word |= 1u << (slice & 31);
    }
  }

  // Pass 3 (solid): turn toggle bits into parity, rows [begin, end). Also
  // count the columns crossed an odd number of times in all (open meshes).
  void Scan(vtkIdType begin, vtkIdType end) const
  {
    const int words = (this->NS + 31) / 32;
    const int rest = this->NS - 32 * (words - 1);
    const uint32_t lastMask = rest >= 32 ? 0xffffffffu : ((1u << rest) - 1u);
    std::vector<uint32_t> carry(this->NU);
    for (vtkIdType v = begin; v < end; ++v)
    {
      std::fill(carry.begin(), carry.end(), 0u);
      for (int w = 0; w < words; ++w)
      {
        uint32_t* row = this->Planes + (static_cast<vtkIdType>(w) * this->NV + v) * this->NU;
        for (int u = 0; u < this->NU; ++u)
        {
          uint32_t x = row[u];
          x ^= x << 1;
          x ^= x << 2;
          x ^= x << 4;
          x ^= x << 8;
          x ^= x << 16;
          x ^= 0u - carry[u];
          carry[u] = x >> 31;
          row[u] = w == words - 1 ? (x & lastMask) : x;
        }
      }
      vtkIdType odd = 0;
      const unsigned char* beyond = this->Beyond.data() + v * this->NU;
      for (int u = 0; u < this->NU; ++u)
      {
        odd += (carry[u] ^ beyond[u]) & 1u;
      }
      this->OddColumns[v] = odd;
    }
  }
};

/**
 * Solid: turn the toggles into the filled centers by prefix XOR (parity: a
 * toggle a crossing; nonzero: where the sweep found the winding number turn
 * 0 or not 0). Returns the columns that prove the mesh open (odd, or
 * unbalanced).
 */
vtkIdType FillSolid(const ParityVoxelizer& vox)
{
  vtkSMPTools::For(0, vox.NV, [&](vtkIdType b, vtkIdType e) { vox.Scan(b, e); });
  // nonzero: counted band by band by the sweep (crossings beyond the grid included)
  const std::vector<vtkIdType>* counts = vox.NonZero ? &vox.UnbalancedColumns : &vox.OddColumns;
  vtkIdType total = 0;
  for (vtkIdType n : *counts)
  {
    total += n;
  }
  return total;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkSlicemapExactBackend::ComputeByParity(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  uint32_t* planes, bool adaptive, bool computeRanges, double* nearDepths, double* farDepths)
{
  double t0 = vtkTimerLog::GetUniversalTime();
  std::vector<double> pts;
  if (!GatherPoints(points, grid.AxisU(), grid.AxisV(), grid.Axis, pts))
  {
    vtkErrorWithObjectMacro(this->GetMessenger(), "Points must have 3 components.");
    return false;
  }
  ParityVoxelizer vox;
  vox.P = &pts;
  vox.Tris = &triangles;
  vox.SetGrid(grid, extent, this->Mode == vtkSlicemapModes::SOLID, planes);
  const vtkIdType ntri = static_cast<vtkIdType>(triangles.size() / 3);
  vox.Info.resize(ntri);
  vtkSMPTools::For(0, ntri, 4096, [&](vtkIdType b, vtkIdType e) { vox.Classify(b, e); });
  if (vox.BadId)
  {
    vtkErrorWithObjectMacro(this->GetMessenger(),
      "Triangle point ids out of range (" << points->GetNumberOfPoints() << " points).");
    return false;
  }
  vox.Bin();
  const vtkIdType nbands = static_cast<vtkIdType>(vox.BandOffsets.size()) - 1;
  vox.NonZero = vox.Solid && this->FillRule == vtkSlicemapModes::NONZERO;
  vox.Boundary = vox.NonZero && !adaptive ? this->GetBoundaryWinding() : nullptr;
  if (vox.NonZero)
  {
    vox.UnbalancedColumns.assign(nbands, 0);
  }
  double t1 = vtkTimerLog::GetUniversalTime();
  this->AddStage("build", t1 - t0);

  if (adaptive)
  {
    // first the columns' depth ranges (bands own their rows: no races), then
    // the crossings against each column's own slices
    vox.Near = nearDepths;
    vox.Far = farDepths;
    if (computeRanges)
    {
      vox.RangesOnly = true;
      vtkSMPTools::For(0, nbands, 1, [&](vtkIdType b, vtkIdType e) { vox.Crossings(b, e); });
      vox.RangesOnly = false;
      const double t2 = vtkTimerLog::GetUniversalTime();
      this->AddStage("ranges", t2 - t1);
      t1 = t2;
    }
    vox.Adaptive = true;
  }
  if (!ChunkedFor(
        nbands, [this](double f) { return this->BandProgress(0.9 * f); },
        [&](vtkIdType b, vtkIdType e)
        { vtkSMPTools::For(b, e, 1, [&](vtkIdType bb, vtkIdType ee) { vox.Crossings(bb, ee); }); }))
  {
    return false;
  }
  if (vox.Solid)
  {
    this->NumberOfOddColumns = FillSolid(vox);
  }
  this->AddStage("query", vtkTimerLog::GetUniversalTime() - t1);
  this->BandProgress(1.0);
  return true;
}
