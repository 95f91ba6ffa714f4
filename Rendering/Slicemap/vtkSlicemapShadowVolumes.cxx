// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapShadowVolumes.h"

#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapRenderingInternals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

namespace vtkSlicemapShadowVolumes
{
namespace
{
// Net use of each undirected edge (key: lower index << 32 | higher): +1 for
// each triangle that runs it from the lower index to the higher, -1 the other way.
using EdgeBalance = std::unordered_map<uint64_t, int>;

void AddEdges(const vtkIdType* t, EdgeBalance& balance)
{
  for (int k = 0; k < 3; ++k)
  {
    const vtkIdType a = t[k], b = t[(k + 1) % 3];
    if (a != b)
    {
      const uint64_t lo = static_cast<uint64_t>(std::min(a, b));
      const uint64_t hi = static_cast<uint64_t>(std::max(a, b));
      balance[lo << 32 | hi] += a < b ? 1 : -1;
    }
  }
}

// Triangle t's normal (not normalized) dotted with the light's direction.
double Facing(const WorldMesh& mesh, const vtkIdType* t, const double w[3])
{
  const double* p0 = &mesh.Points[3 * t[0]];
  const double* p1 = &mesh.Points[3 * t[1]];
  const double* p2 = &mesh.Points[3 * t[2]];
  const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  double n[3];
  vtkMath::Cross(e1, e2, n);
  return vtkMath::Dot(n, w);
}

// Where the shadow volume puts a caster's points: on the caster, moved
// along the light onto a depth plane, or at infinity along the light.
struct Placement
{
  enum Kind
  {
    ON_CASTER,
    ON_PLANE,
    AT_INFINITY
  } Where;
  double Depth;
};

// Writes point i of the mesh, placed, relative to center, as x y z w.
struct VolumeWriter
{
  const WorldMesh& Mesh;
  const LightFrame& Frame;
  const double* Center;
  std::vector<float>& Out;

  void Vertex(vtkIdType i, const Placement& at)
  {
    const double* w = this->Frame.W;
    if (at.Where == Placement::AT_INFINITY)
    {
      this->Out.insert(this->Out.end(),
        { static_cast<float>(w[0]), static_cast<float>(w[1]), static_cast<float>(w[2]), 0.0f });
      return;
    }
    const double* p = &this->Mesh.Points[3 * i];
    const double shift = at.Where == Placement::ON_PLANE ? at.Depth - vtkMath::Dot(p, w) : 0.0;
    for (int c = 0; c < 3; ++c)
    {
      this->Out.push_back(static_cast<float>(p[c] + shift * w[c] - this->Center[c]));
    }
    this->Out.push_back(1.0f);
  }

  void Triangle(const vtkIdType* t, const Placement& at)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Vertex(t[k], at);
    }
  }

  // The piece of the side face of edge a-b between two levels: two
  // triangles, one where the lower level is at infinity (a and b meet there).
  void Quad(vtkIdType a, vtkIdType b, const Placement& top, const Placement& bottom)
  {
    this->Vertex(b, top);
    this->Vertex(a, top);
    this->Vertex(a, bottom);
    if (bottom.Where != Placement::AT_INFINITY)
    {
      this->Vertex(b, top);
      this->Vertex(a, bottom);
      this->Vertex(b, bottom);
    }
  }
};

// The levels of a volume's side faces, from the caster on: each pair of
// neighbours a piece, the same in both modes where the clamped volume keeps it.
std::vector<Placement> SideLevels(const VolumeCuts& cuts, bool clamped)
{
  std::vector<Placement> levels;
  if (!clamped || !cuts.CutNear)
  {
    levels.push_back({ Placement::ON_CASTER, 0.0 });
  }
  if (cuts.CutNear)
  {
    levels.push_back({ Placement::ON_PLANE, cuts.Near });
  }
  if (cuts.CutFar)
  {
    levels.push_back({ Placement::ON_PLANE, cuts.Far });
  }
  if (!clamped)
  {
    levels.push_back({ Placement::AT_INFINITY, 0.0 });
  }
  return levels;
}
}

void BuildWorldMesh(const std::vector<vtkPolyData*>& inputs, vtkMatrix4x4* matrix, WorldMesh& mesh)
{
  std::map<std::array<double, 3>, vtkIdType> welded;
  mesh.Points.clear();
  mesh.Triangles.clear();
  for (vtkPolyData* pd : inputs)
  {
    std::vector<unsigned int> indices;
    vtkSlicemapRendering::AppendTriangles(pd, 0, indices);
    vtkPoints* points = pd->GetPoints();
    std::vector<vtkIdType> remap(points->GetNumberOfPoints(), -1);
    for (unsigned int i : indices)
    {
      if (remap[i] < 0)
      {
        double p[4] = { 0, 0, 0, 1 };
        points->GetPoint(i, p);
        const auto inserted = welded.emplace(std::array<double, 3>{ p[0], p[1], p[2] },
          static_cast<vtkIdType>(mesh.Points.size() / 3));
        remap[i] = inserted.first->second;
        if (inserted.second)
        {
          double q[4];
          matrix->MultiplyPoint(p, q);
          mesh.Points.insert(mesh.Points.end(), { q[0] / q[3], q[1] / q[3], q[2] / q[3] });
        }
      }
      mesh.Triangles.push_back(remap[i]);
    }
  }
  EdgeBalance balance;
  for (size_t t = 0; t < mesh.Triangles.size(); t += 3)
  {
    AddEdges(&mesh.Triangles[t], balance);
  }
  mesh.Closed = !mesh.Triangles.empty();
  for (const auto& edge : balance)
  {
    if (edge.second != 0)
    {
      mesh.Closed = false;
      mesh.OpenEdge[0] = static_cast<vtkIdType>(edge.first >> 32);
      mesh.OpenEdge[1] = static_cast<vtkIdType>(edge.first & 0xffffffffu);
      break;
    }
  }
}

LightFrame MakeLightFrame(const double direction[3])
{
  LightFrame f;
  std::copy(direction, direction + 3, f.W);
  vtkMath::Normalize(f.W);
  // the axis least aligned with W gives a well-conditioned U
  double axis[3] = { 0, 0, 0 };
  const double a[3] = { std::abs(f.W[0]), std::abs(f.W[1]), std::abs(f.W[2]) };
  axis[a[0] <= a[1] && a[0] <= a[2] ? 0 : (a[1] <= a[2] ? 1 : 2)] = 1.0;
  vtkMath::Cross(f.W, axis, f.U);
  vtkMath::Normalize(f.U);
  vtkMath::Cross(f.W, f.U, f.V);
  return f;
}

void AddLightBounds(const LightFrame& frame, const std::vector<double>& points, double bounds[6])
{
  for (size_t i = 0; i < points.size(); i += 3)
  {
    const double* p = &points[i];
    const double q[3] = { vtkMath::Dot(p, frame.U), vtkMath::Dot(p, frame.V),
      vtkMath::Dot(p, frame.W) };
    for (int c = 0; c < 3; ++c)
    {
      bounds[2 * c] = std::min(bounds[2 * c], q[c]);
      bounds[2 * c + 1] = std::max(bounds[2 * c + 1], q[c]);
    }
  }
}

void ReceiverMap::Fit(const double bounds[6], int resolution, int slices)
{
  const int cells[3] = { resolution, resolution, slices };
  const double scale =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4], 1e-300 });
  for (int c = 0; c < 3; ++c)
  {
    // a flat extent (a ground seen straight down) still gets a positive size
    const double extent = std::max(bounds[2 * c + 1] - bounds[2 * c], 1e-6 * scale);
    this->Spacing[c] = extent / (cells[c] - 2);
    this->Origin[c] = bounds[2 * c] - this->Spacing[c];
  }
  this->Width = resolution;
  this->Height = resolution;
  this->Slices = slices;
  this->Planes.assign(static_cast<size_t>((slices + 31) / 32) * resolution * resolution, 0u);
}

std::vector<float> ReceiverMap::ColumnPoints(
  const LightFrame& frame, const std::vector<double>& points) const
{
  std::vector<float> column;
  column.reserve(points.size());
  const double* axes[3] = { frame.U, frame.V, frame.W };
  for (size_t i = 0; i < points.size(); i += 3)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = vtkMath::Dot(&points[i], axes[c]);
      column.push_back(static_cast<float>((d - this->Origin[c]) / this->Spacing[c]));
    }
  }
  return column;
}

bool ReceiverMap::ColumnRange(int x, int y, int first, int& lo, int& hi) const
{
  const int words = (this->Slices + 31) / 32;
  const size_t plane = static_cast<size_t>(this->Width) * this->Height;
  const size_t column = static_cast<size_t>(y) * this->Width + x;
  lo = -1;
  for (int w = first / 32; w < words && lo < 0; ++w)
  {
    uint32_t bits = this->Planes[w * plane + column];
    if (w == first / 32)
    {
      bits &= ~0u << (first % 32);
    }
    for (int b = 0; b < 32 && bits; ++b)
    {
      if (bits >> b & 1u)
      {
        lo = 32 * w + b;
        break;
      }
    }
  }
  if (lo < 0)
  {
    return false;
  }
  for (int w = words - 1; w >= lo / 32; --w)
  {
    const uint32_t bits = this->Planes[w * plane + column];
    for (int b = 31; b >= 0 && bits; --b)
    {
      if (bits >> b & 1u)
      {
        hi = 32 * w + b;
        return true;
      }
    }
  }
  hi = lo;
  return true;
}

bool ReceiverMap::DepthRange(const double uv[4], double from, double& near, double& far) const
{
  // one column of margin around the rectangle, a slice before `from`: what
  // the conservative voxels and rounding could put just outside (clamped in
  // double first: a caster far off the grid must not overflow an int)
  auto cell = [](double v, int n)
  { return static_cast<int>(std::max(-2.0, std::min(v, n + 1.0))); };
  const int x0 = std::max(0, cell(std::floor((uv[0] - Origin[0]) / Spacing[0]), Width) - 1);
  const int x1 = std::min(Width - 1, cell(std::floor((uv[1] - Origin[0]) / Spacing[0]), Width) + 1);
  const int y0 = std::max(0, cell(std::floor((uv[2] - Origin[1]) / Spacing[1]), Height) - 1);
  const int y1 =
    std::min(Height - 1, cell(std::floor((uv[3] - Origin[1]) / Spacing[1]), Height) + 1);
  const int first = std::max(0, cell(std::floor((from - Origin[2]) / Spacing[2]), Slices) - 1);
  int lo = Slices, hi = -1;
  for (int y = y0; y <= y1 && first < Slices; ++y)
  {
    for (int x = x0; x <= x1; ++x)
    {
      int l = 0, h = 0;
      if (this->ColumnRange(x, y, first, l, h))
      {
        lo = std::min(lo, l);
        hi = std::max(hi, h);
      }
    }
  }
  if (hi < 0)
  {
    return false;
  }
  near = Origin[2] + (lo - 1) * Spacing[2];
  far = Origin[2] + (hi + 2) * Spacing[2];
  return true;
}

vtkIdType AppendShadowVolume(const WorldMesh& mesh, const LightFrame& frame, const VolumeCuts& cuts,
  bool clamped, const double center[3], std::vector<float>& vertices)
{
  VolumeWriter out{ mesh, frame, center, vertices };
  const std::vector<Placement> levels = SideLevels(cuts, clamped);
  const size_t before = vertices.size();
  EdgeBalance silhouette;
  for (size_t t = 0; t < mesh.Triangles.size(); t += 3)
  {
    const vtkIdType* tri = &mesh.Triangles[t];
    if (Facing(mesh, tri, frame.W) < 0)
    {
      // Z-pass never needs a near cap on the caster: an opaque caster hides
      // whatever lies behind it, and a cap there would z-fight with it.
      if (clamped && cuts.CutNear)
      {
        out.Triangle(tri, levels.front());
      }
      AddEdges(tri, silhouette);
    }
    else if (clamped)
    {
      out.Triangle(tri, levels.back()); // far cap (it collapses at infinity)
    }
  }
  // Edges of the light-facing triangles that do not cancel out: the
  // silhouette, each side face running its edge the other way.
  for (const auto& edge : silhouette)
  {
    const vtkIdType lo = static_cast<vtkIdType>(edge.first >> 32);
    const vtkIdType hi = static_cast<vtkIdType>(edge.first & 0xffffffffu);
    const vtkIdType a = edge.second > 0 ? lo : hi, b = edge.second > 0 ? hi : lo;
    for (int k = 0; k < std::abs(edge.second); ++k)
    {
      for (size_t l = 0; l + 1 < levels.size(); ++l)
      {
        out.Quad(a, b, levels[l], levels[l + 1]);
      }
    }
  }
  return static_cast<vtkIdType>((vertices.size() - before) / 12);
}
}
