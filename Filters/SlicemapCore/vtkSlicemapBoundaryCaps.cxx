// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapBoundaryCaps' caps: the open edges, their loops and the caps
// that close them (Build); the sampling of their winding number is in
// vtkSlicemapBoundaryCapsSampling.cxx.
#include "vtkSlicemapBoundaryCaps.h"

#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace vtkSlicemapBoundaryCaps
{
double TriangleArea(const double a[3], const double b[3], const double c[3])
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

namespace
{
constexpr double FourPi = 4.0 * 3.14159265358979323846;

// OpenEdges() for ids of 31 bits or more: (lower, higher, direction) records.
template <typename Keep>
std::vector<std::pair<vtkIdType, vtkIdType>> OpenEdgesOfLargeIds(
  const std::vector<vtkIdType>& triangles, const std::vector<vtkIdType>* canonical, Keep keep)
{
  struct Edge
  {
    vtkIdType Lo, Hi;
    int Sign;
  };
  const vtkIdType n = static_cast<vtkIdType>(triangles.size() / 3);
  std::vector<Edge> edges;
  edges.reserve(3 * n);
  for (vtkIdType t = 0; t < n; ++t)
  {
    vtkIdType ids[3];
    for (int i = 0; i < 3; ++i)
    {
      ids[i] = canonical ? (*canonical)[triangles[3 * t + i]] : triangles[3 * t + i];
    }
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[2] == ids[0])
    {
      continue;
    }
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType x = ids[i], y = ids[(i + 1) % 3];
      if (keep(std::min(x, y)))
      {
        edges.push_back(x < y ? Edge{ x, y, 1 } : Edge{ y, x, -1 });
      }
    }
  }
  vtkSMPTools::Sort(edges.begin(), edges.end(),
    [](const Edge& e, const Edge& f) { return e.Lo < f.Lo || (e.Lo == f.Lo && e.Hi < f.Hi); });
  std::vector<std::pair<vtkIdType, vtkIdType>> open;
  for (size_t i = 0; i < edges.size();)
  {
    size_t j = i;
    int net = 0;
    for (; j < edges.size() && edges[j].Lo == edges[i].Lo && edges[j].Hi == edges[i].Hi; ++j)
    {
      net += edges[j].Sign;
    }
    for (; net > 0; --net)
    {
      open.emplace_back(edges[i].Lo, edges[i].Hi);
    }
    for (; net < 0; ++net)
    {
      open.emplace_back(edges[i].Hi, edges[i].Lo);
    }
    i = j;
  }
  return open;
}

// The directed edges of `triangles` (ids below 2^31, through `id`) whose
// lower id `keep` accepts, each a 64-bit key: lower id, higher id, and a
// direction bit set when the edge runs from the higher id.
template <typename Id, typename Keep>
std::vector<uint64_t> EdgeKeys(vtkIdType numberOfTriangles, Id id, Keep keep)
{
  vtkSMPThreadLocal<std::vector<uint64_t>> localKeys;
  vtkSMPTools::For(0, numberOfTriangles,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<uint64_t>& local = localKeys.Local();
      for (vtkIdType t = begin; t < end; ++t)
      {
        const uint64_t ids[3] = { static_cast<uint64_t>(id(3 * t)),
          static_cast<uint64_t>(id(3 * t + 1)), static_cast<uint64_t>(id(3 * t + 2)) };
        if (ids[0] == ids[1] || ids[1] == ids[2] || ids[2] == ids[0])
        {
          continue; // degenerate triangles: no keys
        }
        for (int i = 0; i < 3; ++i)
        {
          const uint64_t x = ids[i], y = ids[(i + 1) % 3];
          if (keep(static_cast<vtkIdType>(std::min(x, y))))
          {
            local.push_back(x < y ? (x << 32 | y << 1) : (y << 32 | x << 1 | 1u));
          }
        }
      }
    });
  std::vector<uint64_t> keys;
  for (const std::vector<uint64_t>& local : localKeys)
  {
    keys.insert(keys.end(), local.begin(), local.end());
  }
  return keys;
}

// Open edges: a -> b as often as triangles list a then b more than b then a;
// only the edges whose lower id is in `candidates` (all edges when null).
// The edges are 64-bit keys (EdgeKeys) when the ids fit in 31 bits, sorted
// in parallel.
std::vector<std::pair<vtkIdType, vtkIdType>> OpenEdges(const std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>* canonical, const std::vector<vtkIdType>* candidates)
{
  const vtkIdType n = static_cast<vtkIdType>(triangles.size() / 3);
  auto id = [&](vtkIdType i) { return canonical ? (*canonical)[triangles[i]] : triangles[i]; };
  vtkIdType largest = 0;
  for (vtkIdType i = 0; i < 3 * n; ++i)
  {
    largest = std::max(largest, id(i));
  }
  std::vector<char> mask(candidates ? largest + 1 : 0, 0);
  for (size_t i = 0; candidates && i < candidates->size(); ++i)
  {
    mask[(*candidates)[i]] = 1;
  }
  auto keep = [&](vtkIdType lo) { return mask.empty() || mask[lo]; };
  if (largest >= (vtkIdType(1) << 31))
  {
    return OpenEdgesOfLargeIds(triangles, canonical, keep);
  }
  std::vector<uint64_t> keys = EdgeKeys(n, id, keep);
  vtkSMPTools::Sort(keys.begin(), keys.end());
  std::vector<std::pair<vtkIdType, vtkIdType>> open;
  for (size_t i = 0; i < keys.size();)
  {
    const uint64_t edge = keys[i] >> 1;
    int net = 0;
    for (; i < keys.size() && keys[i] >> 1 == edge; ++i)
    {
      net += (keys[i] & 1u) ? -1 : 1;
    }
    const vtkIdType lo = static_cast<vtkIdType>(edge >> 31),
                    hi = static_cast<vtkIdType>(edge & 0x7FFFFFFFu);
    for (; net > 0; --net)
    {
      open.emplace_back(lo, hi);
    }
    for (; net < 0; ++net)
    {
      open.emplace_back(hi, lo);
    }
  }
  return open;
}

// The open edges (sorted) as closed loops, each a list of edge indices: every
// vertex has as many open edges in as out, so a walk returns to its start.
std::vector<std::vector<size_t>> Loops(std::vector<std::pair<vtkIdType, vtkIdType>>& open)
{
  std::sort(open.begin(), open.end());
  const size_t n = open.size();
  std::vector<char> used(n, 0);
  std::vector<size_t> cursor(n); // at each run of one start vertex: its next unused edge
  for (size_t i = 0; i < n; ++i)
  {
    cursor[i] = i;
  }
  std::vector<std::vector<size_t>> loops;
  for (size_t s = 0; s < n; ++s)
  {
    if (used[s])
    {
      continue;
    }
    std::vector<size_t> loop{ s };
    used[s] = 1;
    for (vtkIdType at = open[s].second; at != open[s].first;)
    {
      const auto run = std::lower_bound(open.begin(), open.end(), std::make_pair(at, vtkIdType(0)));
      size_t& c = cursor[run - open.begin()];
      while (c < n && open[c].first == at && used[c])
      {
        ++c;
      }
      if (c >= n || open[c].first != at)
      {
        break; // cannot happen for edges of triangles: the loop stays as walked
      }
      used[c] = 1;
      loop.push_back(c);
      at = open[c].second;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

double MeshArea(vtkPoints* points, const std::vector<vtkIdType>& triangles)
{
  const vtkIdType n = static_cast<vtkIdType>(triangles.size() / 3);
  vtkSMPThreadLocal<double> sums;
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      double& sum = sums.Local();
      double a[3], b[3], c[3];
      for (vtkIdType t = begin; t < end; ++t)
      {
        points->GetPoint(triangles[3 * t], a);
        points->GetPoint(triangles[3 * t + 1], b);
        points->GetPoint(triangles[3 * t + 2], c);
        sum += TriangleArea(a, b, c);
      }
    });
  double total = 0.0;
  for (double s : sums)
  {
    total += s;
  }
  return total;
}
}

namespace
{
/**
 * The loop `x` (its points, in order) as a planar cap (see Caps::Planar),
 * when it lies in a plane to within 1e-9 of its perimeter and winds once
 * around its centroid with every edge turning the same way (star-shaped, so
 * any fan of it covers its region once seen from outside its slab).
 */
bool PlanarLoop(const std::vector<std::array<double, 3>>& x, Caps::Planar& planar)
{
  const size_t n = x.size();
  double m[3] = { 0, 0, 0 }, sum[3] = { 0, 0, 0 };
  for (const auto& v : x)
  {
    for (int a = 0; a < 3; ++a)
    {
      m[a] += v[a] / static_cast<double>(n);
    }
  }
  std::vector<std::array<double, 3>> cross(n);
  std::vector<double> dot(n);
  for (size_t i = 0; i < n; ++i)
  {
    const std::array<double, 3>& p = x[i];
    const std::array<double, 3>& q = x[(i + 1) % n];
    const double u[3] = { p[0] - m[0], p[1] - m[1], p[2] - m[2] };
    const double v[3] = { q[0] - m[0], q[1] - m[1], q[2] - m[2] };
    cross[i] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    dot[i] = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    for (int a = 0; a < 3; ++a)
    {
      sum[a] += cross[i][a];
    }
  }
  const double length = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
  if (!(length > 0))
  {
    return false;
  }
  double* normal = planar.Normal;
  for (int a = 0; a < 3; ++a)
  {
    normal[a] = sum[a] / length;
  }
  planar.Offset = normal[0] * m[0] + normal[1] * m[1] + normal[2] * m[2];
  planar.Slab = planar.Perimeter = planar.Area = 0.0;
  double turn = 0.0;
  for (size_t i = 0; i < n; ++i)
  {
    const std::array<double, 3>& p = x[i];
    const std::array<double, 3>& q = x[(i + 1) % n];
    planar.Slab = std::max(planar.Slab,
      std::fabs(normal[0] * p[0] + normal[1] * p[1] + normal[2] * p[2] - planar.Offset));
    planar.Perimeter += std::sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) +
      (q[2] - p[2]) * (q[2] - p[2]));
    const double up = normal[0] * cross[i][0] + normal[1] * cross[i][1] + normal[2] * cross[i][2];
    if (!(up > 0))
    {
      return false;
    }
    planar.Area += 0.5 * up;
    turn += std::atan2(up, dot[i]);
  }
  return planar.Slab <= 1e-9 * planar.Perimeter && std::fabs(turn - 0.5 * FourPi) < 1e-6;
}

/**
 * Appends to `caps` a cap whose boundary is the reverse of the closed loop
 * `loop` (point ids; apex ids from numberOfPoints): the loop's own triangle
 * for a loop of three edges; a fan around the centroid of a short loop; a long one gets a fan
 * around the centroid of each run of RunLength edges, whose chords v_s -> apex -> v_e form a loop a
 * quarter as long, capped the same way. Its triangles stay about as wide as
 * long (a fan of a long loop is slivers from centre to rim, which no box
 * hierarchy separates).
 */
void AddCap(vtkPoints* points, std::vector<vtkIdType> loop, Caps& caps)
{
  constexpr size_t RunLength = 8;
  const vtkIdType numberOfPoints = points->GetNumberOfPoints();
  auto point = [&](vtkIdType id, double x[3])
  {
    if (id < numberOfPoints)
    {
      points->GetPoint(id, x);
      return;
    }
    std::copy_n(&caps.Apexes[3 * (id - numberOfPoints)], 3, x);
  };
  // a fan around the centroid of loop[s .. e] (indices mod n): edges s .. e - 1
  auto fan = [&](size_t s, size_t e)
  {
    const size_t n = loop.size();
    double apex[3] = { 0, 0, 0 }, x[3];
    const size_t count = e - s + (e - s == n ? 0 : 1);
    for (size_t i = s; i < s + count; ++i)
    {
      point(loop[i % n], x);
      for (int a = 0; a < 3; ++a)
      {
        apex[a] += x[a] / static_cast<double>(count);
      }
    }
    const vtkIdType apexId = numberOfPoints + static_cast<vtkIdType>(caps.Apexes.size() / 3);
    caps.Apexes.insert(caps.Apexes.end(), apex, apex + 3);
    for (size_t i = s; i < e; ++i)
    {
      double a[3], b[3];
      point(loop[i % n], a);
      point(loop[(i + 1) % n], b);
      caps.Area += TriangleArea(b, a, apex);
      caps.Triangles.insert(caps.Triangles.end(), { loop[(i + 1) % n], loop[i % n], apexId });
    }
    return apexId;
  };
  if (loop.size() == 3)
  {
    // the hole of one triangle: that triangle is its cap, planar, so that
    // |c| < 1/2 off its plane (a fan's would reach 1/2 in the slivers
    // between its rounded apex and that plane)
    double a[3], b[3], c[3];
    point(loop[0], a);
    point(loop[1], b);
    point(loop[2], c);
    caps.Area += TriangleArea(c, b, a);
    caps.Triangles.insert(caps.Triangles.end(), { loop[2], loop[1], loop[0] });
    return;
  }
  std::vector<std::array<double, 3>> rim(loop.size());
  for (size_t i = 0; i < loop.size(); ++i)
  {
    point(loop[i], rim[i].data());
  }
  Caps::Planar planar;
  const bool isPlanar = PlanarLoop(rim, planar);
  planar.First = static_cast<vtkIdType>(caps.Triangles.size() / 3);
  while (loop.size() > 2 * RunLength)
  {
    std::vector<vtkIdType> chords;
    for (size_t s = 0; s < loop.size(); s += RunLength)
    {
      const size_t e = std::min(s + RunLength, loop.size());
      chords.push_back(loop[s]);
      chords.push_back(fan(s, e));
    }
    loop.swap(chords);
  }
  fan(0, loop.size());
  if (isPlanar)
  {
    planar.Count = static_cast<vtkIdType>(caps.Triangles.size() / 3) - planar.First;
    caps.PlanarCaps.push_back(planar);
  }
}
}

Caps Build(vtkPoints* points, const std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>* canonical, const std::vector<vtkIdType>* boundaryPoints)
{
  Caps caps;
  caps.MeshArea = MeshArea(points, triangles);
  std::vector<std::pair<vtkIdType, vtkIdType>> open =
    OpenEdges(triangles, canonical, boundaryPoints);
  caps.OpenEdges = static_cast<vtkIdType>(open.size());
  const std::vector<std::vector<size_t>> loops = Loops(open);
  caps.Loops = static_cast<vtkIdType>(loops.size());
  for (const std::vector<size_t>& edges : loops)
  {
    std::vector<vtkIdType> loop;
    loop.reserve(edges.size());
    for (size_t e : edges)
    {
      loop.push_back(open[e].first);
    }
    AddCap(points, std::move(loop), caps);
  }
  return caps;
}
}
