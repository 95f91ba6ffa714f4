// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapVolumeFraction.h"

#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapModes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numeric>

namespace
{
struct P3
{
  double X[3];
};

// A convex polygon of at most N vertices, on the plane of its triangle.
template <int N>
struct Polygon
{
  std::array<P3, N> V;
  int Size = 0;
  void Push(const P3& p)
  {
    if (this->Size < N)
    {
      this->V[this->Size++] = p;
    }
  }
};
using Piece = Polygon<16>; // a triangle cut by 6 axis planes has at most 9 vertices
using Cell = Polygon<64>;  // a piece cut by the planes of the triangles crossing it

// `in` where d(p) <= 0 (`d` a signed distance, linear on the polygon) into
// `out`; `snap` corrects the rounding of each cut vertex.
template <class Poly, class Distance, class Snap>
void ClipBy(const Poly& in, const Distance& d, Poly& out, const Snap& snap)
{
  out.Size = 0;
  for (int i = 0; i < in.Size; ++i)
  {
    const P3& a = in.V[i];
    const P3& b = in.V[(i + 1) % in.Size];
    const double da = d(a), db = d(b);
    if (da <= 0.0)
    {
      out.Push(a);
    }
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))
    {
      const double t = da / (da - db);
      P3 cut = { { a.X[0] + t * (b.X[0] - a.X[0]), a.X[1] + t * (b.X[1] - a.X[1]),
        a.X[2] + t * (b.X[2] - a.X[2]) } };
      snap(cut);
      out.Push(cut);
    }
  }
}

// The slabs k (voxels [k, k + 1] along z) that a polygon's z range reaches:
// kl .. ku; ku = kl - 1 for a polygon flat on a face.
template <class Poly>
void SlabRange(const Poly& poly, int& kl, int& ku)
{
  double zmin = VTK_DOUBLE_MAX, zmax = -VTK_DOUBLE_MAX;
  for (int k = 0; k < poly.Size; ++k)
  {
    zmin = std::min(zmin, poly.V[k].X[2]);
    zmax = std::max(zmax, poly.V[k].X[2]);
  }
  kl = static_cast<int>(std::floor(zmin));
  ku = std::max(kl, static_cast<int>(std::ceil(zmax))) - 1;
}

// `in` where sign * (x[axis] - value) <= 0; the cut vertices exactly on the plane.
template <class Poly>
void ClipAxis(const Poly& in, int axis, double value, double sign, Poly& out)
{
  ClipBy(
    in, [=](const P3& p) { return sign * (p.X[axis] - value); }, out,
    [=](P3& p) { p.X[axis] = value; });
}

// The projected area of `poly` (times `orientation`, which makes it positive)
// and the integral of z - offset over it: a fan, z being linear.
template <class Poly>
void Integrate(const Poly& poly, double orientation, double offset, double& area, double& moment)
{
  area = moment = 0.0;
  const P3& o = poly.V[0];
  for (int i = 1; i + 1 < poly.Size; ++i)
  {
    const P3& b = poly.V[i];
    const P3& c = poly.V[i + 1];
    const double a = 0.5 * orientation *
      ((b.X[0] - o.X[0]) * (c.X[1] - o.X[1]) - (b.X[1] - o.X[1]) * (c.X[0] - o.X[0]));
    area += a;
    moment += a * ((o.X[2] + b.X[2] + c.X[2]) / 3.0 - offset);
  }
}

// The edge function of p against the directed edge u -> v, computed from the
// endpoints in lexicographic order so that the two triangles sharing an edge
// get exactly opposite values.
double EdgeFunction(const double* u, const double* v, const double* p)
{
  const bool ordered = u[0] < v[0] || (u[0] == v[0] && u[1] < v[1]);
  const double* lo = ordered ? u : v;
  const double* hi = ordered ? v : u;
  const double e = (hi[0] - lo[0]) * (p[1] - lo[1]) - (hi[1] - lo[1]) * (p[0] - lo[0]);
  return ordered ? e : -e;
}

// Whether a point on the edge u -> v of a counterclockwise triangle belongs
// to it: the point moved by (eps, eps^2) lies inside, a perturbation every
// triangle shares, so a point on an edge or vertex lies in exactly one of
// the triangles tiling its neighbourhood.
bool OwnsEdge(const double* u, const double* v)
{
  const double dx = v[0] - u[0], dy = v[1] - u[1];
  return dy < 0.0 || (dy == 0.0 && dx > 0.0);
}

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void Cross(const double* a, const double* b, const double* c, double* n)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
}

// The interval along `axis` of the segment where triangle t (distances d to
// the other's plane, of both signs beyond eps) meets that plane.
void PlaneInterval(
  const double* const t[3], const double d[3], double eps, int axis, double range[2])
{
  range[0] = VTK_DOUBLE_MAX;
  range[1] = -VTK_DOUBLE_MAX;
  for (int i = 0; i < 3; ++i)
  {
    const int j = (i + 1) % 3;
    double x;
    if (std::abs(d[i]) <= eps)
    {
      x = t[i][axis];
    }
    else if ((d[i] < -eps && d[j] > eps) || (d[i] > eps && d[j] < -eps))
    {
      x = t[i][axis] + d[i] / (d[i] - d[j]) * (t[j][axis] - t[i][axis]);
    }
    else
    {
      continue;
    }
    range[0] = std::min(range[0], x);
    range[1] = std::max(range[1], x);
  }
}

// Distances of b's corners to a's plane; false unless they lie strictly on
// both sides of it (beyond a margin of 1e-12 of the magnitudes involved).
bool Straddles(
  const double* const a[3], const double* const b[3], double* n, double d[3], double& eps)
{
  Cross(a[0], a[1], a[2], n);
  double scale = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      scale = std::max(scale, std::abs(b[i][k] - a[0][k]));
    }
  }
  eps = 1e-12 * std::sqrt(Dot(n, n)) * scale;
  bool below = false, above = false;
  for (int i = 0; i < 3; ++i)
  {
    const double r[3] = { b[i][0] - a[0][0], b[i][1] - a[0][1], b[i][2] - a[0][2] };
    d[i] = Dot(n, r);
    below = below || d[i] < -eps;
    above = above || d[i] > eps;
  }
  return below && above;
}

// Whether triangles a and b cross (their interiors meet along a segment of
// positive length; touching and coplanar triangles do not).
bool TrianglesCross(const double* const a[3], const double* const b[3])
{
  double na[3], nb[3], da[3], db[3], epsA, epsB;
  if (!Straddles(b, a, nb, da, epsA) || !Straddles(a, b, na, db, epsB))
  {
    return false;
  }
  double line[3];
  const double zero[3] = { 0, 0, 0 };
  Cross(zero, na, nb, line);
  int axis = 0;
  for (int k = 1; k < 3; ++k)
  {
    axis = std::abs(line[k]) > std::abs(line[axis]) ? k : axis;
  }
  double ra[2], rb[2];
  PlaneInterval(a, da, epsA, axis, ra);
  PlaneInterval(b, db, epsB, axis, rb);
  const double overlap = std::min(ra[1], rb[1]) - std::max(ra[0], rb[0]);
  return overlap > 1e-12 * (std::abs(ra[0]) + std::abs(ra[1]) + 1.0);
}
}

namespace
{
// The corners of triangle t (of `corners`, 9 coordinates a triangle).
void Corners(const std::vector<double>& corners, vtkIdType t, const double* corner[3])
{
  for (int c = 0; c < 3; ++c)
  {
    corner[c] = corners.data() + 9 * t + 3 * c;
  }
}

void Bounds(const double* const corner[3], double b[6])
{
  for (int k = 0; k < 3; ++k)
  {
    b[2 * k] = std::min({ corner[0][k], corner[1][k], corner[2][k] });
    b[2 * k + 1] = std::max({ corner[0][k], corner[1][k], corner[2][k] });
  }
}

// x rounded to a float towards -inf (sign -1) or +inf (sign +1).
float Outward(double x, double sign)
{
  const float f = static_cast<float>(x);
  return sign * (f - x) < 0.0 ? std::nextafter(f, static_cast<float>(sign * VTK_FLOAT_MAX)) : f;
}
}

int vtkSlicemapVolumeFraction::Fill(int w) const
{
  return this->FillRule == vtkSlicemapModes::PARITY ? (w % 2 != 0) : (w != 0);
}

void vtkSlicemapVolumeFraction::Prepare(vtkPoints* points, const vtkIdType* triangles,
  vtkIdType numberOfTriangles, const vtkSlicemapGrid& grid, int fillRule,
  const vtkIdType* canonical, bool rayPerTriangle)
{
  this->NumberOfTriangles = numberOfTriangles;
  this->FillRule = fillRule;
  this->RayPerTriangle = rayPerTriangle || fillRule == vtkSlicemapModes::PARITY;
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  std::vector<double> voxelPoints(static_cast<size_t>(3 * n));
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        double p[3];
        points->GetPoint(i, p);
        for (int a = 0; a < 3; ++a)
        {
          voxelPoints[3 * i + a] = (p[a] - grid.Bounds[2 * a]) / grid.Spacing(a);
        }
      }
    });
  this->LayBuckets(voxelPoints);
  this->Sort(voxelPoints, triangles);
  this->Sign.assign(static_cast<size_t>(numberOfTriangles), 0);
  this->Delta.assign(static_cast<size_t>(numberOfTriangles), 0);
  vtkSMPTools::For(0, numberOfTriangles,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const double* c[3];
        Corners(this->Corner, t, c);
        const double area2 =
          (c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) - (c[1][1] - c[0][1]) * (c[2][0] - c[0][0]);
        this->Sign[t] = area2 > 0.0 ? -1 : (area2 < 0.0 ? 1 : 0);
      }
    });
  this->BuildBuckets();
  this->FindCrossings();
  this->Component.clear();
  this->Origins.clear();
  this->Seeds.clear();
  if (!this->RayPerTriangle) // (parity's meshes may be oriented inconsistently)
  {
    this->FindComponents(canonical, n);
  }
  this->ComputeBelow();
}

void vtkSlicemapVolumeFraction::LayBuckets(const std::vector<double>& points)
{
  double lo[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX }, hi[2] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (size_t i = 0; i < points.size(); i += 3)
  {
    for (int a = 0; a < 2; ++a)
    {
      lo[a] = std::min(lo[a], points[i + a]);
      hi[a] = std::max(hi[a], points[i + a]);
    }
  }
  // square in voxel units, about ten triangles a bucket (fewer buckets a
  // triangle: fewer entries and pair visits) where rays are cast a component,
  // one where a triangle casts its own (parity: shorter candidate lists)
  const double wx = std::max(hi[0] - lo[0], 1e-9), wy = std::max(hi[1] - lo[1], 1e-9);
  const double perBucket = this->RayPerTriangle ? 1.0 : 0.1;
  const double side =
    std::sqrt(wx * wy / std::max<double>(1.0, perBucket * this->NumberOfTriangles));
  for (int a = 0; a < 2; ++a)
  {
    const double w = a == 0 ? wx : wy;
    this->BucketDims[a] = static_cast<int>(std::min(4096.0, std::max(1.0, std::ceil(w / side))));
    this->BucketOrigin[a] = lo[a];
    this->BucketSize[a] = w / this->BucketDims[a];
  }
}

void vtkSlicemapVolumeFraction::Sort(const std::vector<double>& points, const vtkIdType* triangles)
{
  // the triangles in the order of the buckets of their centroids (a stable
  // counting sort), their corners copied: the passes then read memory in order
  const vtkIdType cells = static_cast<vtkIdType>(this->BucketDims[0]) * this->BucketDims[1];
  std::vector<vtkIdType> key(static_cast<size_t>(this->NumberOfTriangles));
  vtkSMPTools::For(0, this->NumberOfTriangles,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        double centroid[2] = { 0, 0 };
        for (int c = 0; c < 3; ++c)
        {
          centroid[0] += points[3 * triangles[3 * t + c]] / 3.0;
          centroid[1] += points[3 * triangles[3 * t + c] + 1] / 3.0;
        }
        key[t] = static_cast<vtkIdType>(this->BucketOf(1, centroid[1])) * this->BucketDims[0] +
          this->BucketOf(0, centroid[0]);
      }
    });
  std::vector<vtkIdType> next(static_cast<size_t>(cells + 1), 0);
  for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
  {
    ++next[key[t] + 1];
  }
  std::partial_sum(next.begin(), next.end(), next.begin());
  std::vector<vtkIdType> order(static_cast<size_t>(this->NumberOfTriangles));
  for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
  {
    order[next[key[t]]++] = t;
  }
  this->Corner.resize(static_cast<size_t>(9 * this->NumberOfTriangles));
  this->PointIds.resize(static_cast<size_t>(3 * this->NumberOfTriangles));
  vtkSMPTools::For(0, this->NumberOfTriangles,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        for (int c = 0; c < 3; ++c)
        {
          const vtkIdType id = triangles[3 * order[t] + c];
          this->PointIds[3 * t + c] = id;
          std::copy_n(points.data() + 3 * id, 3, this->Corner.data() + 9 * t + 3 * c);
        }
      }
    });
}

void vtkSlicemapVolumeFraction::BuildBuckets()
{
  const vtkIdType cells = static_cast<vtkIdType>(this->BucketDims[0]) * this->BucketDims[1];
  std::vector<int>& span = this->BucketSpan;
  span.resize(static_cast<size_t>(4 * this->NumberOfTriangles));
  this->Box.resize(static_cast<size_t>(6 * this->NumberOfTriangles));
  vtkSMPTools::For(0, this->NumberOfTriangles,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const double* c[3];
        double b[6];
        Corners(this->Corner, t, c);
        Bounds(c, b);
        for (int a = 0; a < 3; ++a)
        {
          this->Box[6 * t + 2 * a] = Outward(b[2 * a], -1.0);
          this->Box[6 * t + 2 * a + 1] = Outward(b[2 * a + 1], 1.0);
        }
        for (int a = 0; a < 2; ++a)
        {
          span[4 * t + 2 * a] = this->BucketOf(a, b[2 * a]);
          span[4 * t + 2 * a + 1] = this->BucketOf(a, b[2 * a + 1]);
        }
      }
    });
  this->BucketStarts.assign(static_cast<size_t>(cells + 1), 0);
  for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
  {
    for (int y = span[4 * t + 2]; y <= span[4 * t + 3]; ++y)
    {
      for (int x = span[4 * t]; x <= span[4 * t + 1]; ++x)
      {
        ++this->BucketStarts[static_cast<vtkIdType>(y) * this->BucketDims[0] + x + 1];
      }
    }
  }
  std::partial_sum(
    this->BucketStarts.begin(), this->BucketStarts.end(), this->BucketStarts.begin());
  this->BucketTriangles.resize(static_cast<size_t>(this->BucketStarts.back()));
  std::vector<vtkIdType> next(this->BucketStarts.begin(), this->BucketStarts.end() - 1);
  for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
  {
    for (int y = span[4 * t + 2]; y <= span[4 * t + 3]; ++y)
    {
      for (int x = span[4 * t]; x <= span[4 * t + 1]; ++x)
      {
        this->BucketTriangles[next[static_cast<vtkIdType>(y) * this->BucketDims[0] + x]++] = t;
      }
    }
  }
}

int vtkSlicemapVolumeFraction::BucketOf(int a, double x) const
{
  const int b = static_cast<int>(std::floor((x - this->BucketOrigin[a]) / this->BucketSize[a]));
  return std::min(std::max(b, 0), this->BucketDims[a] - 1);
}

int vtkSlicemapVolumeFraction::WindingBelow(const double p[3], vtkIdType self) const
{
  const vtkIdType c =
    static_cast<vtkIdType>(this->BucketOf(1, p[1])) * this->BucketDims[0] + this->BucketOf(0, p[0]);
  int w = 0;
  for (vtkIdType i = this->BucketStarts[c]; i < this->BucketStarts[c + 1]; ++i)
  {
    const vtkIdType q = this->BucketTriangles[i];
    const float* box = this->Box.data() + 6 * q;
    if (q == self || this->Sign[q] == 0 || p[0] < box[0] || p[0] > box[1] || p[1] < box[2] ||
      p[1] > box[3] || p[2] < box[4])
    {
      continue; // (a triangle wholly above p is not below it)
    }
    const double* v[3];
    Corners(this->Corner, q, v);
    if (this->Sign[q] > 0) // clockwise seen from +z: make it counterclockwise
    {
      std::swap(v[1], v[2]);
    }
    double e[3];
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k)
    {
      const double* u = v[(k + 1) % 3];
      const double* t = v[(k + 2) % 3];
      e[k] = EdgeFunction(u, t, p); // the barycentric weight of corner k, times the area
      inside = e[k] > 0.0 || (e[k] == 0.0 && OwnsEdge(u, t));
    }
    if (inside)
    {
      const double z = (e[0] * v[0][2] + e[1] * v[1][2] + e[2] * v[2][2]) / (e[0] + e[1] + e[2]);
      w += z < p[2] ? this->Sign[q] : 0;
    }
  }
  return w;
}

int vtkSlicemapVolumeFraction::CentroidWinding(vtkIdType t) const
{
  const double* c[3];
  Corners(this->Corner, t, c);
  double centroid[3];
  for (int a = 0; a < 3; ++a)
  {
    centroid[a] = (c[0][a] + c[1][a] + c[2][a]) / 3.0;
  }
  return this->WindingBelow(centroid, t);
}

void vtkSlicemapVolumeFraction::ComputeBelow()
{
  // nonzero: each closed component that no triangle crosses lies where the
  // others' winding number is one constant, found by one ray from its first
  // triangle; below a triangle it is that constant, plus the component's own
  // +-1 where the triangle faces up (down for an inward component)
  std::vector<int> environment;
  if (!this->Component.empty())
  {
    environment.assign(this->Seeds.size(), 0);
    vtkSMPTools::For(0, static_cast<vtkIdType>(this->Seeds.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType c = begin; c < end; ++c)
        {
          const vtkIdType t = this->Seeds[c];
          environment[c] = t < 0 ? 0 : this->CentroidWinding(t) - this->OwnWinding(t);
        }
      });
  }
  vtkSMPTools::For(0, this->NumberOfTriangles,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const bool crossed = this->CrossingStarts[t + 1] > this->CrossingStarts[t];
        if (this->Sign[t] == 0 || crossed)
        {
          continue; // no projected area, or a w_below per cell
        }
        const vtkIdType c = this->Component.empty() ? -1 : this->Component[t];
        const int w = c >= 0 && this->Seeds[c] >= 0 ? environment[c] + this->OwnWinding(t)
                                                    : this->CentroidWinding(t);
        this->Delta[t] = static_cast<int8_t>(this->Fill(w + this->Sign[t]) - this->Fill(w));
      }
    });
}

int vtkSlicemapVolumeFraction::OwnWinding(vtkIdType t) const
{
  const int orientation = this->Orientation[this->Component[t]];
  return this->Sign[t] > 0 ? std::min(orientation, 0) : std::max(orientation, 0);
}

void vtkSlicemapVolumeFraction::FindComponents(const vtkIdType* canonical, vtkIdType numberOfPoints)
{
  // union-find over the (welded) points; then each component's orientation
  // (the sign of its volume) and its seed: its first triangle that is not
  // vertical, -1 when one of its triangles is crossed (each then casts its ray)
  std::vector<vtkIdType> parent(static_cast<size_t>(numberOfPoints));
  std::iota(parent.begin(), parent.end(), vtkIdType(0));
  auto find = [&parent](vtkIdType p)
  {
    while (parent[p] != p)
    {
      p = parent[p] = parent[parent[p]];
    }
    return p;
  };
  auto id = [canonical](vtkIdType p) { return canonical ? canonical[p] : p; };
  for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
  {
    const vtkIdType a = find(id(this->PointIds[3 * t]));
    for (int c = 1; c < 3; ++c)
    {
      const vtkIdType b = find(id(this->PointIds[3 * t + c]));
      parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<vtkIdType> number(static_cast<size_t>(numberOfPoints), -1);
  std::vector<double> volume;
  this->Component.resize(static_cast<size_t>(this->NumberOfTriangles));
  this->Seeds.clear();
  for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
  {
    vtkIdType& c = number[find(id(this->PointIds[3 * t]))];
    if (c < 0)
    {
      c = static_cast<vtkIdType>(this->Seeds.size());
      this->Seeds.push_back(-1);
      volume.push_back(0.0);
      this->Origins.insert(
        this->Origins.end(), this->Corner.begin() + 9 * t, this->Corner.begin() + 9 * t + 3);
    }
    this->Component[t] = c;
    volume[c] += this->SignedVolume(t, this->Origins.data() + 3 * c);
    if (this->Seeds[c] == -1 && this->Sign[t] != 0)
    {
      this->Seeds[c] = t;
    }
  }
  this->Orientation.resize(volume.size());
  for (size_t c = 0; c < volume.size(); ++c)
  {
    this->Orientation[c] = volume[c] < 0.0 ? -1 : 1;
  }
  for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
  {
    if (this->CrossingStarts[t + 1] > this->CrossingStarts[t])
    {
      this->Seeds[this->Component[t]] = -2; // crossed
    }
  }
  std::replace(this->Seeds.begin(), this->Seeds.end(), vtkIdType(-2), vtkIdType(-1));
}

double vtkSlicemapVolumeFraction::SignedVolume(vtkIdType t, const double* origin) const
{
  const double* c[3];
  Corners(this->Corner, t, c);
  double u[3][3];
  for (int k = 0; k < 3; ++k)
  {
    for (int a = 0; a < 3; ++a)
    {
      u[k][a] = c[k][a] - origin[a];
    }
  }
  double n[3];
  const double zero[3] = { 0, 0, 0 };
  Cross(zero, u[1], u[2], n);
  return Dot(u[0], n) / 6.0;
}

void vtkSlicemapVolumeFraction::FindCrossings()
{
  const vtkIdType cells = static_cast<vtkIdType>(this->BucketDims[0]) * this->BucketDims[1];
  vtkSMPThreadLocal<std::vector<std::pair<vtkIdType, vtkIdType>>> found;
  vtkSMPTools::For(0, cells,
    [&](vtkIdType begin, vtkIdType end)
    {
      auto& local = found.Local();
      std::vector<vtkIdType> order;
      for (vtkIdType cell = begin; cell < end; ++cell)
      {
        this->FindCrossingsIn(cell, order, local);
      }
    });
  std::vector<std::pair<vtkIdType, vtkIdType>> pairs;
  for (const auto& list : found)
  {
    for (const auto& pair : list)
    {
      pairs.push_back(pair);
      pairs.emplace_back(pair.second, pair.first);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  this->CrossingStarts.assign(static_cast<size_t>(this->NumberOfTriangles + 1), 0);
  this->CrossingTriangles.resize(pairs.size());
  for (size_t i = 0; i < pairs.size(); ++i)
  {
    ++this->CrossingStarts[pairs[i].first + 1];
    this->CrossingTriangles[i] = pairs[i].second;
  }
  std::partial_sum(
    this->CrossingStarts.begin(), this->CrossingStarts.end(), this->CrossingStarts.begin());
  this->NumberOfCrossing = 0;
  for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
  {
    this->NumberOfCrossing += this->CrossingStarts[t + 1] > this->CrossingStarts[t];
  }
}

void vtkSlicemapVolumeFraction::FindCrossingsIn(vtkIdType cell, std::vector<vtkIdType>& order,
  std::vector<std::pair<vtkIdType, vtkIdType>>& found) const
{
  // the bucket's triangles by their lowest z, so that a sweep meets only
  // those whose z ranges overlap
  order.assign(this->BucketTriangles.begin() + this->BucketStarts[cell],
    this->BucketTriangles.begin() + this->BucketStarts[cell + 1]);
  const float* box = this->Box.data();
  std::sort(order.begin(), order.end(),
    [box](vtkIdType a, vtkIdType b) { return box[6 * a + 4] < box[6 * b + 4]; });
  const int cx = static_cast<int>(cell % this->BucketDims[0]);
  const int cy = static_cast<int>(cell / this->BucketDims[0]);
  for (size_t i = 0; i < order.size(); ++i)
  {
    const vtkIdType a = order[i];
    const float* ba = box + 6 * a;
    for (size_t j = i + 1; j < order.size() && box[6 * order[j] + 4] <= ba[5]; ++j)
    {
      const vtkIdType b = order[j];
      const float* bb = box + 6 * b;
      if (std::max(this->BucketSpan[4 * a], this->BucketSpan[4 * b]) != cx ||
        std::max(this->BucketSpan[4 * a + 2], this->BucketSpan[4 * b + 2]) != cy || ba[0] > bb[1] ||
        bb[0] > ba[1] || ba[2] > bb[3] || bb[2] > ba[3] || this->SharePoint(a, b))
      {
        continue; // (a pair is tested in the first bucket that lists both only)
      }
      const double* ca[3];
      const double* cb[3];
      Corners(this->Corner, a, ca);
      Corners(this->Corner, b, cb);
      if (TrianglesCross(ca, cb))
      {
        found.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
  }
}

bool vtkSlicemapVolumeFraction::SharePoint(vtkIdType a, vtkIdType b) const
{
  const vtkIdType* ta = this->PointIds.data() + 3 * a;
  const vtkIdType* tb = this->PointIds.data() + 3 * b;
  for (int i = 0; i < 3; ++i)
  {
    if (ta[i] == tb[0] || ta[i] == tb[1] || ta[i] == tb[2])
    {
      return true;
    }
  }
  return false;
}

// One row of columns of the extent (voxels j of y): the pieces of the
// triangles meeting it accumulated as steps along each column (slices of the
// row, x fastest: a voxel's value is the sum of its column's steps up to it),
// then written. Only the slices that pieces reached are summed and cleared:
// below them the row is empty, above them each column keeps its last value.
class vtkSlicemapVolumeFraction::Row
{
public:
  Row(const vtkSlicemapVolumeFraction& fraction, const int extent[6])
    : F(fraction)
    , NX(extent[1] - extent[0] + 1)
    , NZ(extent[5] - extent[4] + 1)
  {
    std::copy(extent, extent + 6, this->Extent);
    const size_t voxels = static_cast<size_t>(this->NX) * this->NZ;
    this->Step.resize(voxels + this->NX);
    this->Touched.resize(voxels);
    this->Column.resize(static_cast<size_t>(this->NX));
    this->Last.resize(static_cast<size_t>(this->NX));
  }

  // Row j's fractions into `out` (the extent's array); their sum; the
  // voxels off [0, 1] beyond rounding into `outOfRange`.
  template <class T>
  double Run(int j, const vtkIdType* first, const vtkIdType* last, T* out, vtkIdType& outOfRange);

private:
  void AddTriangle(vtkIdType t, int j);
  void AddCrossed(const Piece& piece, vtkIdType t, int i, int j);
  void Mark(const Piece& piece, int column);
  template <class Poly>
  void AddPiece(const Poly& piece, int column, int delta, double orientation);
  template <class Poly>
  double BelowPlane(const Poly& piece, double orientation, double offset, int m);
  double Value(size_t v, double& column, vtkIdType& outOfRange) const;

  const vtkSlicemapVolumeFraction& F;
  int Extent[6];
  int NX, NZ;
  int Low = 0, High = -1;   // the slices reached (extent-relative)
  std::vector<double> Step; // value(k) - value(k - 1), slice NZ a spare
  std::vector<unsigned char> Touched;
  std::vector<double> Column; // each column's running sum of steps
  std::vector<double> Last;   // each column's last value
};

// Voxel v's fraction (`column` its column's running sum, updated).
double vtkSlicemapVolumeFraction::Row::Value(size_t v, double& column, vtkIdType& outOfRange) const
{
  column += this->Step[v];
  double value = column;
  if (!this->Touched[v]) // off the pieces: an integer but for rounding
  {
    const double rounded = std::floor(value + 0.5);
    outOfRange += std::abs(value - rounded) > 1e-6;
    value = rounded;
  }
  outOfRange += value < -1e-6 || value > 1.0 + 1e-6;
  return std::min(1.0, std::max(0.0, value));
}

template <class T>
double vtkSlicemapVolumeFraction::Row::Run(
  int j, const vtkIdType* first, const vtkIdType* last, T* out, vtkIdType& outOfRange)
{
  this->Low = this->NZ;
  this->High = -1;
  for (const vtkIdType* t = first; t != last; ++t)
  {
    this->AddTriangle(*t, j);
  }
  const vtkIdType sliceSize =
    static_cast<vtkIdType>(this->NX) * (this->Extent[3] - this->Extent[2] + 1);
  T* row = out + static_cast<vtkIdType>(j - this->Extent[2]) * this->NX;
  std::fill(this->Column.begin(), this->Column.end(), 0.0);
  std::fill(this->Last.begin(), this->Last.end(), 0.0);
  double sum = 0.0;
  for (int k = 0; k < this->NZ; ++k)
  {
    T* slice = row + k * sliceSize;
    for (int i = 0; i < this->NX; ++i)
    {
      if (k >= this->Low && k <= this->High)
      {
        this->Last[i] =
          this->Value(static_cast<size_t>(k) * this->NX + i, this->Column[i], outOfRange);
      }
      slice[i] = static_cast<T>(this->Last[i]);
      sum += this->Last[i];
    }
  }
  // cleared for the next row
  const size_t used = static_cast<size_t>(this->NX) * this->Low;
  const size_t end = static_cast<size_t>(this->NX) * (this->High + 1);
  if (end > used)
  {
    std::fill(this->Step.begin() + used, this->Step.begin() + end + this->NX, 0.0);
    std::fill(this->Touched.begin() + used, this->Touched.begin() + end, 0);
  }
  return sum;
}

void vtkSlicemapVolumeFraction::Row::AddTriangle(vtkIdType t, int j)
{
  const double* c[3];
  Corners(this->F.Corner, t, c);
  Piece triangle, strip, half;
  for (int k = 0; k < 3; ++k)
  {
    triangle.Push({ { c[k][0], c[k][1], c[k][2] } });
  }
  ClipAxis(triangle, 1, j, -1.0, half);
  ClipAxis(half, 1, j + 1, 1.0, strip);
  if (strip.Size < 3)
  {
    return;
  }
  double xmin = VTK_DOUBLE_MAX, xmax = -VTK_DOUBLE_MAX;
  for (int k = 0; k < strip.Size; ++k)
  {
    xmin = std::min(xmin, strip.V[k].X[0]);
    xmax = std::max(xmax, strip.V[k].X[0]);
  }
  const int i0 = std::max(this->Extent[0], static_cast<int>(std::floor(xmin)));
  const int i1 = std::min(this->Extent[1], static_cast<int>(std::ceil(xmax)) - 1);
  const bool crossed = this->F.CrossingStarts[t + 1] > this->F.CrossingStarts[t];
  const double orientation = -this->F.Sign[t];
  for (int i = i0; i <= i1; ++i)
  {
    Piece piece;
    ClipAxis(strip, 0, i, -1.0, half);
    ClipAxis(half, 0, i + 1, 1.0, piece);
    if (piece.Size < 3)
    {
      continue;
    }
    if (orientation == 0.0)
    {
      this->Mark(piece, i - this->Extent[0]);
    }
    else if (crossed)
    {
      this->AddCrossed(piece, t, i, j);
    }
    else
    {
      this->AddPiece(piece, i - this->Extent[0], this->F.Delta[t], orientation);
    }
  }
}

// A piece of a triangle that others cross: cut by their planes into cells,
// each with its own w_below.
void vtkSlicemapVolumeFraction::Row::AddCrossed(const Piece& piece, vtkIdType t, int i, int j)
{
  std::vector<Cell> cells(1), next;
  for (int k = 0; k < piece.Size; ++k)
  {
    cells[0].Push(piece.V[k]);
  }
  for (vtkIdType p = this->F.CrossingStarts[t]; p < this->F.CrossingStarts[t + 1]; ++p)
  {
    const double* c[3];
    double b[6], n[3];
    Corners(this->F.Corner, this->F.CrossingTriangles[p], c);
    Bounds(c, b);
    if (b[0] > i + 1 || b[1] < i || b[2] > j + 1 || b[3] < j)
    {
      continue; // it crosses the triangle elsewhere
    }
    Cross(c[0], c[1], c[2], n);
    next.clear();
    for (const Cell& cell : cells)
    {
      for (double side : { 1.0, -1.0 })
      {
        Cell part;
        ClipBy(
          cell,
          [&](const P3& q)
          {
            const double r[3] = { q.X[0] - c[0][0], q.X[1] - c[0][1], q.X[2] - c[0][2] };
            return side * Dot(n, r);
          },
          part, [](P3&) {});
        if (part.Size >= 3)
        {
          next.push_back(part);
        }
      }
    }
    cells.swap(next);
  }
  const int s = this->F.Sign[t];
  for (const Cell& cell : cells)
  {
    double centre[3] = { 0, 0, 0 };
    for (int k = 0; k < cell.Size; ++k)
    {
      for (int a = 0; a < 3; ++a)
      {
        centre[a] += cell.V[k].X[a] / cell.Size;
      }
    }
    const int w = this->F.WindingBelow(centre, t);
    this->AddPiece(cell, i - this->Extent[0], this->F.Fill(w + s) - this->F.Fill(w), -s);
  }
}

// The integral of max(0, m - z) over the piece's part below z = m.
template <class Poly>
double vtkSlicemapVolumeFraction::Row::BelowPlane(
  const Poly& piece, double orientation, double offset, int m)
{
  Poly below;
  ClipAxis(piece, 2, m, 1.0, below);
  double area, moment;
  Integrate(below, orientation, offset, area, moment);
  return area * (m - offset) - moment;
}

// A piece of a vertical triangle: no volume below it, but the voxels it
// crosses are on the shell (their values are not rounded).
void vtkSlicemapVolumeFraction::Row::Mark(const Piece& piece, int column)
{
  int kl, ku;
  SlabRange(piece, kl, ku);
  const int first = std::max(kl, this->Extent[4]) - this->Extent[4];
  const int last = std::min(ku, this->Extent[5]) - this->Extent[4];
  for (int k = first; k <= last; ++k)
  {
    this->Touched[static_cast<size_t>(k) * this->NX + column] = 1;
  }
  if (first <= last)
  {
    this->Low = std::min(this->Low, first);
    this->High = std::max(this->High, std::min(ku + 1, this->Extent[5]) - this->Extent[4]);
  }
}

template <class Poly>
void vtkSlicemapVolumeFraction::Row::AddPiece(
  const Poly& piece, int column, int delta, double orientation)
{
  if (delta == 0)
  {
    return;
  }
  int kl, ku;
  SlabRange(piece, kl, ku);
  const int k0 = this->Extent[4], k1 = this->Extent[5];
  if (kl > k1)
  {
    return;
  }
  double area, moment;
  Integrate(piece, orientation, kl, area, moment);
  if (!(area > 0.0))
  {
    return;
  }
  const int first = std::max(kl, k0), last = std::min(ku, k1);
  this->Low = std::min(this->Low, first - k0);
  this->High = std::max(this->High, std::min(k1, ku + 1) - k0);
  if (first <= last)
  {
    // F(m) = integral of max(0, m - z): 0 at kl, area * (m - mean z) from ku + 1 on
    double below = first == kl ? 0.0 : this->BelowPlane(piece, orientation, kl, first);
    for (int k = first; k <= last; ++k)
    {
      const double next =
        k == ku ? area * (ku + 1 - kl) - moment : this->BelowPlane(piece, orientation, kl, k + 1);
      const size_t v = static_cast<size_t>(k - k0) * this->NX + column;
      this->Step[v] += delta * (next - below);
      this->Step[v + this->NX] -= delta * (next - below);
      this->Touched[v] = 1;
      below = next;
    }
  }
  if (ku + 1 <= k1)
  {
    this->Step[static_cast<size_t>(std::max(ku + 1, k0) - k0) * this->NX + column] += delta * area;
  }
}

double vtkSlicemapVolumeFraction::Compute(const int extent[6], float* fractions)
{
  return this->ComputeInto(extent, fractions);
}

double vtkSlicemapVolumeFraction::Compute(const int extent[6], double* fractions)
{
  return this->ComputeInto(extent, fractions);
}

template <class T>
double vtkSlicemapVolumeFraction::ComputeInto(const int extent[6], T* fractions)
{
  // the triangles meeting each row of the extent, in order of their ids
  const int rows = extent[3] - extent[2] + 1;
  std::vector<vtkIdType> starts(static_cast<size_t>(rows + 1), 0);
  std::vector<int> span(static_cast<size_t>(2 * this->NumberOfTriangles), 0);
  vtkSMPTools::For(0, this->NumberOfTriangles,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const double* c[3];
        double b[6];
        Corners(this->Corner, t, c);
        Bounds(c, b);
        const bool skip = b[4] >= extent[5] + 1 || b[1] <= extent[0] || b[0] >= extent[1] + 1;
        span[2 * t] = std::max(extent[2], static_cast<int>(std::floor(b[2])));
        span[2 * t + 1] = skip ? -1 : std::min(extent[3], static_cast<int>(std::ceil(b[3])) - 1);
      }
    });
  for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
  {
    for (int j = span[2 * t]; j <= span[2 * t + 1]; ++j)
    {
      ++starts[j - extent[2] + 1];
    }
  }
  std::partial_sum(starts.begin(), starts.end(), starts.begin());
  std::vector<vtkIdType> list(static_cast<size_t>(starts.back()));
  std::vector<vtkIdType> next(starts.begin(), starts.end() - 1);
  for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
  {
    for (int j = span[2 * t]; j <= span[2 * t + 1]; ++j)
    {
      list[next[j - extent[2]]++] = t;
    }
  }
  std::vector<double> sums(static_cast<size_t>(rows), 0.0);
  std::vector<vtkIdType> outOfRange(static_cast<size_t>(rows), 0);
  // a row's buffers a thread, allocated once (not a chunk of rows)
  vtkSMPThreadLocal<std::shared_ptr<Row>> local;
  vtkSMPTools::For(0, rows,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::shared_ptr<Row>& row = local.Local();
      if (!row)
      {
        row = std::make_shared<Row>(*this, extent);
      }
      for (vtkIdType r = begin; r < end; ++r)
      {
        sums[r] = row->Run(static_cast<int>(r) + extent[2], list.data() + starts[r],
          list.data() + starts[r + 1], fractions, outOfRange[r]);
      }
    });
  this->OutOfRange = std::accumulate(outOfRange.begin(), outOfRange.end(), vtkIdType(0));
  return std::accumulate(sums.begin(), sums.end(), 0.0);
}
