// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapComponents.h"

#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>

namespace
{
using Vec = std::array<double, 3>;

// Union-find over point ids that threads may join concurrently: a root is
// linked only under a smaller root, by compare-and-swap, so parents decrease
// along every path (no cycles) and a set's root is its smallest member.
// Path halving only ever points a member at one of its ancestors.
struct DisjointSets
{
  std::unique_ptr<std::atomic<vtkIdType>[]> Parent;
  explicit DisjointSets(vtkIdType n)
    : Parent(new std::atomic<vtkIdType>[n])
  {
    vtkSMPTools::For(0, n,
      [this](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          this->Parent[i].store(i, std::memory_order_relaxed);
        }
      });
  }
  vtkIdType Find(vtkIdType x) const
  {
    for (;;)
    {
      const vtkIdType p = this->Parent[x].load(std::memory_order_relaxed);
      if (p == x)
      {
        return x;
      }
      const vtkIdType g = this->Parent[p].load(std::memory_order_relaxed);
      this->Parent[x].store(g, std::memory_order_relaxed);
      x = g;
    }
  }
  void Join(vtkIdType a, vtkIdType b)
  {
    for (;;)
    {
      a = this->Find(a);
      b = this->Find(b);
      if (a == b)
      {
        return;
      }
      if (a < b)
      {
        std::swap(a, b);
      }
      vtkIdType expected = a;
      if (this->Parent[a].compare_exchange_strong(expected, b, std::memory_order_relaxed))
      {
        return;
      }
    }
  }
};

// Union-find over the triangles being oriented that keeps, per member, the
// parity of its orientation relative to its parent (Link: 2 * parent + 1 when
// they differ), so that a set's members are oriented alike once each takes its
// parity to the root. Union by rank keeps the trees shallow whatever the
// triangles' order (it runs in one thread); joining two members of one set
// whose parities disagree with the join marks the set's Conflict (it is not
// orientable).
template <typename Index>
struct OrientationSets
{
  std::vector<Index> Link;
  std::vector<unsigned char> Rank;
  std::vector<char> Conflict; // per root
  explicit OrientationSets(size_t n)
    : Link(n)
    , Rank(n, 0)
    , Conflict(n, 0)
  {
    for (size_t i = 0; i < n; ++i)
    {
      this->Link[i] = static_cast<Index>(2 * i);
    }
  }
  // x's root and x's parity relative to it; x's path then points at the root.
  std::pair<Index, Index> Find(Index x)
  {
    Index root = x, parity = 0;
    while ((this->Link[root] >> 1) != root)
    {
      parity ^= this->Link[root] & 1;
      root = this->Link[root] >> 1;
    }
    for (Index y = x, p = parity; (this->Link[y] >> 1) != root && y != root;)
    {
      const Index up = this->Link[y];
      this->Link[y] = 2 * root + p;
      p ^= up & 1;
      y = up >> 1;
    }
    return { root, parity };
  }
  // a and b must differ in orientation iff `differ`.
  void Join(Index a, Index b, Index differ)
  {
    std::pair<Index, Index> ra = this->Find(a), rb = this->Find(b);
    const Index relative = ra.second ^ rb.second ^ differ;
    if (ra.first == rb.first)
    {
      this->Conflict[ra.first] |= relative != 0;
      return;
    }
    if (this->Rank[rb.first] > this->Rank[ra.first])
    {
      std::swap(ra, rb);
    }
    this->Rank[ra.first] += this->Rank[ra.first] == this->Rank[rb.first];
    this->Link[rb.first] = 2 * ra.first + relative;
    this->Conflict[ra.first] |= this->Conflict[rb.first];
  }
};

// The edges of the non-degenerate triangles (point ids through `canonical`
// when given), bucketed by their lower point id: bucket p is records[offsets[p]
// .. offsets[p + 1]), each record made by make(triangle, higher id, +1 when the
// edge runs from the lower id), each bucket sorted. Counted and filled in one
// thread (scattered writes; threads with atomic cursors were slower on a busy
// machine), the buckets sorted in parallel.
template <typename Record, typename Make>
void BucketEdges(const std::vector<vtkIdType>& triangles, const std::vector<vtkIdType>* canonical,
  vtkIdType numPoints, Make make, std::vector<vtkIdType>& offsets, std::vector<Record>& records)
{
  const vtkIdType numTriangles = static_cast<vtkIdType>(triangles.size() / 3);
  auto visit = [&](auto&& use)
  {
    for (vtkIdType t = 0; t < numTriangles; ++t)
    {
      vtkIdType ids[3] = { triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2] };
      if (canonical)
      {
        for (vtkIdType& id : ids)
        {
          id = (*canonical)[id];
        }
      }
      if (ids[0] == ids[1] || ids[1] == ids[2] || ids[2] == ids[0])
      {
        continue; // a collapsed triangle bounds nothing
      }
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = ids[k], b = ids[(k + 1) % 3];
        use(std::min(a, b), t, std::max(a, b), a < b ? 1 : -1);
      }
    }
  };
  offsets.assign(numPoints + 1, 0);
  visit([&](vtkIdType lo, vtkIdType, vtkIdType, int) { ++offsets[lo + 1]; });
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  records.resize(offsets[numPoints]);
  std::vector<vtkIdType> cursor(offsets.begin(), offsets.end() - 1);
  visit([&](vtkIdType lo, vtkIdType t, vtkIdType hi, int direction)
    { records[cursor[lo]++] = make(t, hi, direction); });
  vtkSMPTools::For(0, numPoints,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        std::sort(records.begin() + offsets[p], records.begin() + offsets[p + 1]);
      }
    });
}

struct Component
{
  bool Open = false;
  bool Inconsistent = false;  // as given
  bool Unresolved = false;    // still inconsistent after the repair
  bool NonOrientable = false; // some patch of it cannot be oriented
  double Volume = 0.0;
  Vec Reference{ { 0, 0, 0 } };
  double Bounds[6] = { 1, -1, 1, -1, 1, -1 };
};

struct Analysis
{
  vtkPoints* Points;
  const std::vector<vtkIdType>& Triangles;
  const std::vector<vtkIdType>* Canonical;
  vtkIdType NumberOfTriangles;
  std::vector<vtkIdType> Label; // per non-degenerate triangle: its component; -1 degenerate
  std::vector<Component> Parts;
  std::vector<double> XYZ; // the points, 3 doubles each (read once, in parallel)
  vtkSlicemapComponents::Report Result;

  void GatherPoints()
  {
    const vtkIdType n = this->Points->GetNumberOfPoints();
    this->XYZ.resize(3 * static_cast<size_t>(n));
    vtkSMPTools::For(0, n,
      [this](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          this->Points->GetPoint(i, this->XYZ.data() + 3 * i);
        }
      });
  }

  vtkIdType Id(vtkIdType t, int k) const
  {
    const vtkIdType id = this->Triangles[3 * t + k];
    return this->Canonical ? (*this->Canonical)[id] : id;
  }
  bool Degenerate(vtkIdType t) const
  {
    const vtkIdType a = this->Id(t, 0), b = this->Id(t, 1), c = this->Id(t, 2);
    return a == b || b == c || c == a;
  }
  Vec Point(vtkIdType t, int k) const
  {
    const double* x = this->XYZ.data() + 3 * this->Triangles[3 * t + k];
    return Vec{ { x[0], x[1], x[2] } };
  }

  // Per triangle, 1 where the repair reverses it (Orient); empty when no
  // component is inconsistent.
  std::vector<char> Flip;
  int Sign(vtkIdType t) const { return this->Flip.empty() || !this->Flip[t] ? 1 : -1; }

  // Per edge (records: the higher id times 2, plus 1 when the edge runs
  // from the lower id): flag (lower point, 1 open / 2 inconsistent / 3
  // non-manifold and even) where it is used an odd number of times, unevenly
  // or by more than two triangles; count the open and non-manifold edges.
  std::vector<std::pair<vtkIdType, int>> CheckEdges(
    const std::vector<vtkIdType>& offsets, const std::vector<vtkIdType>& uses)
  {
    vtkSMPThreadLocal<std::vector<std::pair<vtkIdType, int>>> localFlags;
    std::atomic<vtkIdType> open(0), nonManifold(0);
    vtkSMPTools::For(0, static_cast<vtkIdType>(offsets.size()) - 1,
      [&](vtkIdType b, vtkIdType e)
      {
        auto& flags = localFlags.Local();
        vtkIdType localOpen = 0, localNonManifold = 0;
        for (vtkIdType p = b; p < e; ++p)
        {
          const size_t end = static_cast<size_t>(offsets[p + 1]);
          for (size_t first = static_cast<size_t>(offsets[p]); first < end;)
          {
            size_t last = first;
            int balance = 0;
            for (; last < end && (uses[last] >> 1) == (uses[first] >> 1); ++last)
            {
              balance += (uses[last] & 1) ? 1 : -1;
            }
            localNonManifold += last - first > 2;
            if ((last - first) % 2 == 1)
            {
              ++localOpen;
              flags.emplace_back(p, 1);
            }
            else if (balance != 0)
            {
              flags.emplace_back(p, 2);
            }
            else if (last - first > 2)
            {
              flags.emplace_back(p, 3);
            }
            first = last;
          }
        }
        open += localOpen;
        nonManifold += localNonManifold;
      });
    this->Result.Edges = vtkSlicemapComponents::EdgeCounts{ open, nonManifold };
    std::vector<std::pair<vtkIdType, int>> flags;
    for (const auto& local : localFlags)
    {
      flags.insert(flags.end(), local.begin(), local.end());
    }
    return flags;
  }

  // Components: triangles connected through shared points (as
  // vtkPolyDataConnectivityFilter connects cells), numbered in the order of
  // their first triangle; open and inconsistent flags per component.
  void Connect()
  {
    const vtkIdType numPoints = this->Points->GetNumberOfPoints();
    DisjointSets sets(numPoints);
    vtkSMPTools::For(0, this->NumberOfTriangles,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType t = b; t < e; ++t)
        {
          if (!this->Degenerate(t))
          {
            sets.Join(this->Id(t, 0), this->Id(t, 1));
            sets.Join(this->Id(t, 0), this->Id(t, 2));
          }
        }
      });
    std::vector<vtkIdType> offsets, uses;
    BucketEdges(
      this->Triangles, this->Canonical, numPoints,
      [](vtkIdType, vtkIdType hi, int direction) { return 2 * hi + (direction > 0); }, offsets,
      uses);
    const std::vector<std::pair<vtkIdType, int>> flags = this->CheckEdges(offsets, uses);
    std::vector<vtkIdType> index(numPoints, -1);
    this->Label.assign(this->NumberOfTriangles, -1);
    for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
    {
      if (this->Degenerate(t))
      {
        continue;
      }
      vtkIdType& part = index[sets.Find(this->Id(t, 0))];
      if (part < 0)
      {
        part = static_cast<vtkIdType>(this->Parts.size());
        this->Parts.emplace_back();
        this->Parts.back().Reference = this->Point(t, 0);
      }
      this->Label[t] = part;
    }
    for (const auto& flag : flags)
    {
      Component& part = this->Parts[index[sets.Find(flag.first)]];
      if (flag.second < 3)
      {
        (flag.second == 1 ? part.Open : part.Inconsistent) = true;
      }
      this->Result.BoundaryPoints.push_back(flag.first);
    }
    std::vector<vtkIdType>& boundary = this->Result.BoundaryPoints;
    vtkSMPTools::Sort(boundary.begin(), boundary.end());
    boundary.erase(std::unique(boundary.begin(), boundary.end()), boundary.end());
  }

  // Orient the triangles of the inconsistent components (see the header):
  // Flip and the report's ToFlip where a triangle is reversed; the components
  // NonOrientable and Unresolved as found. Only those components' triangles
  // are bucketed again, with their indices: a consistent mesh pays nothing.
  void Orient()
  {
    if (std::none_of(this->Parts.begin(), this->Parts.end(),
          [](const Component& c) { return c.Inconsistent; }))
    {
      return;
    }
    std::vector<vtkIdType> members;
    for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
    {
      if (this->Label[t] >= 0 && this->Parts[this->Label[t]].Inconsistent)
      {
        members.push_back(t);
      }
    }
    // 32-bit indices where they fit: half the memory traffic
    const vtkIdType count = static_cast<vtkIdType>(members.size());
    if (count < (vtkIdType(1) << 30) && this->Points->GetNumberOfPoints() < (vtkIdType(1) << 31))
    {
      this->OrientWith<int32_t>(members);
    }
    else
    {
      this->OrientWith<vtkIdType>(members);
    }
  }

  // Orient() with indices of type Index. The edge uses, by their lower point
  // id (see BucketEdges): the higher id, and 2 * the triangle's index in
  // `members` plus 1 when the edge runs from the lower id.
  template <typename Index>
  void OrientWith(const std::vector<vtkIdType>& members)
  {
    using Use = std::pair<Index, Index>;
    const vtkIdType count = static_cast<vtkIdType>(members.size());
    std::vector<vtkIdType> ids(3 * members.size());
    vtkSMPTools::For(0, count,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType s = b; s < e; ++s)
        {
          for (int k = 0; k < 3; ++k)
          {
            ids[3 * s + k] = this->Id(members[s], k);
          }
        }
      });
    std::vector<vtkIdType> offsets;
    std::vector<Use> uses;
    BucketEdges(
      ids, nullptr, this->Points->GetNumberOfPoints(),
      [](vtkIdType s, vtkIdType hi, int direction)
      { return Use(static_cast<Index>(hi), static_cast<Index>(2 * s + (direction > 0))); },
      offsets, uses);
    OrientationSets<Index> sets(members.size());
    std::vector<std::pair<size_t, size_t>> heavy;
    JoinNeighbours(offsets, uses, sets, heavy);
    const std::vector<signed char> state = this->Settle(members, sets);
    this->Flip.assign(this->NumberOfTriangles, 0);
    for (size_t s = 0; s < members.size(); ++s)
    {
      if (state[s])
      {
        this->Flip[members[s]] = 1;
        this->Result.ToFlip.push_back(members[s]);
      }
    }
    this->CheckRepaired(members, uses, heavy);
  }

  // Join the two triangles of each manifold edge (two uses; they must differ
  // in orientation when both traverse it the same way). `heavy`: the runs of
  // uses[] of the edges used an even number of times, four or more.
  template <typename Index>
  static void JoinNeighbours(const std::vector<vtkIdType>& offsets,
    const std::vector<std::pair<Index, Index>>& uses, OrientationSets<Index>& sets,
    std::vector<std::pair<size_t, size_t>>& heavy)
  {
    for (size_t p = 0; p + 1 < offsets.size(); ++p)
    {
      const size_t end = static_cast<size_t>(offsets[p + 1]);
      for (size_t first = static_cast<size_t>(offsets[p]); first < end;)
      {
        size_t last = first + 1;
        while (last < end && uses[last].first == uses[first].first)
        {
          ++last;
        }
        if (last - first == 2)
        {
          const Index a = uses[first].second, b = uses[first + 1].second;
          sets.Join(a >> 1, b >> 1, ((a ^ b) & 1) ^ 1);
        }
        else if ((last - first) % 2 == 0)
        {
          heavy.emplace_back(first, last);
        }
        first = last;
      }
    }
  }

  // Per member, 1 where it is reversed: each patch (a set of `sets`) takes
  // the orientation under which the larger area of it is as given (ties: the
  // larger count, then its first triangle's), so a consistent patch keeps
  // all; one that met itself flipped (a conflict) stays as given, and its
  // component is non-orientable.
  template <typename Index>
  std::vector<signed char> Settle(
    const std::vector<vtkIdType>& members, OrientationSets<Index>& sets)
  {
    struct Patch
    {
      double Area[2] = { 0, 0 };
      vtkIdType Count[2] = { 0, 0 };
      Index First = 0; // the parity of its first member
      bool Conflict = false;
    };
    std::vector<Patch> patches;
    std::vector<Index> patchOf(members.size(), -1); // by root
    std::vector<signed char> state(members.size());
    for (size_t s = 0; s < members.size(); ++s)
    {
      const std::pair<Index, Index> found = sets.Find(static_cast<Index>(s));
      Index& patch = patchOf[found.first];
      if (patch < 0)
      {
        patch = static_cast<Index>(patches.size());
        patches.emplace_back();
        patches.back().First = found.second;
        patches.back().Conflict = sets.Conflict[found.first] != 0;
        if (patches.back().Conflict)
        {
          Component& part = this->Parts[this->Label[members[s]]];
          part.NonOrientable = part.Unresolved = true;
        }
      }
      state[s] = static_cast<signed char>(found.second);
      patches[patch].Area[found.second] += this->Areas[members[s]];
      ++patches[patch].Count[found.second];
    }
    for (size_t s = 0; s < members.size(); ++s)
    {
      const Patch& patch = patches[patchOf[sets.Find(static_cast<Index>(s)).first]];
      const Index keep = patch.First; // the parity kept as given ...
      const Index other = keep ^ 1;   // ... unless more of it is reversed
      const bool invert = patch.Area[other] > patch.Area[keep] ||
        (patch.Area[other] == patch.Area[keep] && patch.Count[other] > patch.Count[keep]);
      state[s] = patch.Conflict ? 0 : static_cast<signed char>(state[s] ^ keep ^ invert);
    }
    return state;
  }

  // The edges used an even number of times, four or more, under the repair
  // (the others are balanced by it, or in a patch found non-orientable): a
  // component stays Unresolved where one is still not traversed equally often
  // each way.
  template <typename Use>
  void CheckRepaired(const std::vector<vtkIdType>& members, const std::vector<Use>& uses,
    const std::vector<std::pair<size_t, size_t>>& heavy)
  {
    for (const auto& run : heavy)
    {
      int balance = 0;
      for (size_t u = run.first; u < run.second; ++u)
      {
        const vtkIdType t = members[uses[u].second >> 1];
        balance += ((uses[u].second & 1) ? 1 : -1) * this->Sign(t);
      }
      if (balance != 0)
      {
        this->Parts[this->Label[members[uses[run.first].second >> 1]]].Unresolved = true;
      }
    }
  }

  // Per triangle as given, in one parallel pass over the points: its signed
  // volume term det(a - r, b - r, c - r) / 6 (r: its component's Reference)
  // and, where its component is inconsistent (for Orient), its area.
  std::vector<double> Terms, Areas;
  void MeasureTriangles()
  {
    const bool orient = std::any_of(
      this->Parts.begin(), this->Parts.end(), [](const Component& c) { return c.Inconsistent; });
    this->Terms.assign(this->NumberOfTriangles, 0.0);
    this->Areas.assign(orient ? this->NumberOfTriangles : 0, 0.0);
    vtkSMPTools::For(0, this->NumberOfTriangles,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType t = b; t < e; ++t)
        {
          if (this->Label[t] < 0)
          {
            continue;
          }
          const Component& part = this->Parts[this->Label[t]];
          Vec x[3];
          for (int k = 0; k < 3; ++k)
          {
            x[k] = this->Point(t, k);
            for (int i = 0; i < 3; ++i)
            {
              x[k][i] -= part.Reference[i];
            }
          }
          this->Terms[t] = (x[0][0] * (x[1][1] * x[2][2] - x[1][2] * x[2][1]) -
                             x[0][1] * (x[1][0] * x[2][2] - x[1][2] * x[2][0]) +
                             x[0][2] * (x[1][0] * x[2][1] - x[1][1] * x[2][0])) /
            6.0;
          if (orient && part.Inconsistent)
          {
            this->Areas[t] = Area(x);
          }
        }
      });
  }

  static double Area(const Vec x[3])
  {
    const double u[3] = { x[1][0] - x[0][0], x[1][1] - x[0][1], x[1][2] - x[0][2] };
    const double v[3] = { x[2][0] - x[0][0], x[2][1] - x[0][1], x[2][2] - x[0][2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }

  // Signed volumes of the components as repaired (a reversed triangle's term
  // negated exactly), summed per component in order (deterministic).
  void Measure()
  {
    for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
    {
      if (this->Label[t] < 0)
      {
        continue;
      }
      this->Parts[this->Label[t]].Volume += this->Sign(t) * this->Terms[t];
    }
  }

  // The triangles of each component, component c's Members[Offsets[c] ..
  // Offsets[c + 1]) (counting sort by label), and the components' bounds:
  // needed only when some component faces inward.
  std::vector<vtkIdType> Offsets, Members;
  void GroupByComponent()
  {
    this->Offsets.assign(this->Parts.size() + 1, 0);
    for (vtkIdType label : this->Label)
    {
      this->Offsets[label + 1] += label >= 0;
    }
    std::partial_sum(this->Offsets.begin(), this->Offsets.end(), this->Offsets.begin());
    this->Members.resize(this->Offsets.back());
    std::vector<vtkIdType> cursor(this->Offsets.begin(), this->Offsets.end() - 1);
    for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
    {
      if (this->Label[t] < 0)
      {
        continue;
      }
      Component& part = this->Parts[this->Label[t]];
      this->Members[cursor[this->Label[t]]++] = t;
      for (int k = 0; k < 3; ++k)
      {
        const double* x = this->XYZ.data() + 3 * this->Triangles[3 * t + k];
        for (int i = 0; i < 3; ++i)
        {
          part.Bounds[2 * i] = std::min(part.Bounds[2 * i], x[i]);
          part.Bounds[2 * i + 1] = std::max(part.Bounds[2 * i + 1], x[i]);
        }
      }
    }
  }

  // The winding number at p of the components other than `self` whose box
  // holds p: signed crossings of the ray from p along +z (in double; p is a
  // vertex of `self`, so ties are rare and only move the decision).
  int WindingOfOthers(const Vec& p, vtkIdType self)
  {
    if (this->Offsets.empty())
    {
      this->GroupByComponent();
    }
    int winding = 0;
    for (size_t c = 0; c < this->Parts.size(); ++c)
    {
      const double* b = this->Parts[c].Bounds;
      if (static_cast<vtkIdType>(c) == self ||
        !(b[0] <= p[0] && p[0] <= b[1] && b[2] <= p[1] && p[1] <= b[3] && b[4] <= p[2] &&
          p[2] <= b[5]))
      {
        continue;
      }
      for (vtkIdType k = this->Offsets[c]; k < this->Offsets[c + 1]; ++k)
      {
        winding += this->Sign(this->Members[k]) * this->Crossing(this->Members[k], p);
      }
    }
    return winding;
  }

  // The side (+-1) of p of the projected edge ab; a point on the edge goes by
  // the edge's direction, so that it lies in one of the two triangles sharing it.
  static int EdgeSide(const double* a, const double* b, const Vec& p)
  {
    const double d = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    if (d != 0)
    {
      return d > 0 ? 1 : -1;
    }
    return (b[1] < a[1] || (b[1] == a[1] && b[0] < a[0])) ? 1 : -1;
  }

  // Sign of the normal's z of triangle t where the ray from p along +z
  // crosses it above p (point-in-triangle half-open by the sign rule below), else 0.
  int Crossing(vtkIdType t, const Vec& p) const
  {
    const double* x[3];
    for (int k = 0; k < 3; ++k)
    {
      x[k] = this->XYZ.data() + 3 * this->Triangles[3 * t + k];
    }
    for (int i = 0; i < 3; ++i)
    {
      // the box of the triangle misses the ray
      if (std::max({ x[0][i], x[1][i], x[2][i] }) < p[i] ||
        (i < 2 && std::min({ x[0][i], x[1][i], x[2][i] }) > p[i]))
      {
        return 0;
      }
    }
    const int side = EdgeSide(x[0], x[1], p);
    if (side != EdgeSide(x[1], x[2], p) || side != EdgeSide(x[2], x[0], p))
    {
      return 0;
    }
    const double e1[3] = { x[1][0] - x[0][0], x[1][1] - x[0][1], x[1][2] - x[0][2] };
    const double e2[3] = { x[2][0] - x[0][0], x[2][1] - x[0][1], x[2][2] - x[0][2] };
    const double nx = e1[1] * e2[2] - e1[2] * e2[1];
    const double ny = e1[2] * e2[0] - e1[0] * e2[2];
    const double nz = e1[0] * e2[1] - e1[1] * e2[0];
    if (nz == 0)
    {
      return 0;
    }
    const double z = x[0][2] - (nx * (p[0] - x[0][0]) + ny * (p[1] - x[0][1])) / nz;
    return z > p[2] ? (nz > 0 ? 1 : -1) : 0;
  }

  // Whether component c lies wholly inside the others: the winding number of
  // the others is not 0 at any of its extreme vertices (lowest and highest
  // along x, y and z).
  bool InsideOthers(vtkIdType c)
  {
    if (this->Offsets.empty())
    {
      this->GroupByComponent();
    }
    Vec extremes[6];
    const double* b = this->Parts[c].Bounds;
    for (vtkIdType k = this->Offsets[c]; k < this->Offsets[c + 1]; ++k)
    {
      for (int corner = 0; corner < 3; ++corner)
      {
        const Vec v = this->Point(this->Members[k], corner);
        for (int i = 0; i < 6; ++i)
        {
          if (v[i / 2] == b[i])
          {
            extremes[i] = v;
          }
        }
      }
    }
    for (const Vec& v : extremes)
    {
      if (this->WindingOfOthers(v, c) == 0)
      {
        return false;
      }
    }
    return true;
  }
};
}

namespace vtkSlicemapComponents
{
Report Analyze(vtkPoints* points, const std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>* canonical)
{
  Analysis analysis{ points, triangles, canonical, static_cast<vtkIdType>(triangles.size() / 3), {},
    {}, {}, {} };
  analysis.GatherPoints();
  analysis.Connect();
  analysis.MeasureTriangles();
  analysis.Orient();
  analysis.Measure();
  Report& report = analysis.Result;
  report.Components = static_cast<vtkIdType>(analysis.Parts.size());
  std::vector<char> reverse(analysis.Parts.size(), 0);
  for (size_t c = 0; c < analysis.Parts.size(); ++c)
  {
    const Component& part = analysis.Parts[c];
    report.Inconsistent += part.Inconsistent;
    report.Repaired += part.Inconsistent && !part.Unresolved;
    report.NonOrientable += part.NonOrientable;
    if (part.Open || part.Unresolved || !(part.Volume < 0.0))
    {
      continue;
    }
    ++report.Inward;
    if (!analysis.InsideOthers(static_cast<vtkIdType>(c)))
    {
      reverse[c] = 1;
      ++report.Reversed;
    }
  }
  for (vtkIdType t = 0; report.Reversed > 0 && t < analysis.NumberOfTriangles; ++t)
  {
    if (analysis.Label[t] >= 0 && reverse[analysis.Label[t]])
    {
      report.ToReverse.push_back(t);
    }
  }
  return report;
}

void Reverse(std::vector<vtkIdType>& triangles, const Report& report)
{
  for (const std::vector<vtkIdType>* list : { &report.ToFlip, &report.ToReverse })
  {
    for (vtkIdType t : *list)
    {
      std::swap(triangles[3 * t + 1], triangles[3 * t + 2]);
    }
  }
}

EdgeCounts CountEdges(const std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>* canonical, vtkIdType numPoints)
{
  std::vector<vtkIdType> offsets, others;
  BucketEdges(
    triangles, canonical, numPoints, [](vtkIdType, vtkIdType hi, int) { return hi; }, offsets,
    others);
  std::atomic<vtkIdType> open(0), nonManifold(0);
  vtkSMPTools::For(0, numPoints,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdType localOpen = 0, localNonManifold = 0;
      for (vtkIdType p = begin; p < end; ++p)
      {
        auto first = others.begin() + offsets[p], last = others.begin() + offsets[p + 1];
        while (first != last)
        {
          auto run = std::upper_bound(first, last, *first);
          localOpen += (run - first) % 2;
          localNonManifold += run - first > 2;
          first = run;
        }
      }
      open += localOpen;
      nonManifold += localNonManifold;
    });
  return EdgeCounts{ open, nonManifold };
}

EdgeSurvey SurveyEdges(vtkPoints* points, const std::vector<vtkIdType>& triangles)
{
  // Most meshes share their points: closed by point ids is closed, no welding.
  const vtkIdType numPoints = points->GetNumberOfPoints();
  EdgeSurvey survey;
  survey.Edges = CountEdges(triangles, nullptr, numPoints);
  if (survey.Edges.Open > 0 || survey.Edges.NonManifold > 0)
  {
    // Weld by exact coordinates: readers and sources often duplicate points
    // along seams and face borders (vtkCubeSource), which closes nothing.
    survey.Welded = WeldedIds(points);
    survey.Edges = CountEdges(triangles, &survey.Welded, numPoints);
  }
  return survey;
}

std::vector<vtkIdType> TriangleComponents(const std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>* canonical, vtkIdType numPoints)
{
  const auto numTriangles = static_cast<vtkIdType>(triangles.size() / 3);
  auto id = [&](vtkIdType i) { return canonical ? (*canonical)[triangles[i]] : triangles[i]; };
  DisjointSets sets(numPoints);
  vtkSMPTools::For(0, numTriangles,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType t = b; t < e; ++t)
      {
        sets.Join(id(3 * t), id(3 * t + 1));
        sets.Join(id(3 * t), id(3 * t + 2));
      }
    });
  std::vector<vtkIdType> index(numPoints, -1), component(numTriangles);
  vtkIdType count = 0;
  for (vtkIdType t = 0; t < numTriangles; ++t)
  {
    vtkIdType& part = index[sets.Find(id(3 * t))];
    if (part < 0)
    {
      part = count++;
    }
    component[t] = part;
  }
  return component;
}

std::vector<vtkIdType> WeldedIds(vtkPoints* points)
{
  const vtkIdType numPoints = points->GetNumberOfPoints();
  std::vector<std::array<double, 3>> xyz(numPoints);
  vtkSMPTools::For(0, numPoints,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        points->GetPoint(i, xyz[i].data());
      }
    });
  std::vector<vtkIdType> order(numPoints);
  std::iota(order.begin(), order.end(), vtkIdType(0));
  vtkSMPTools::Sort(order.begin(), order.end(),
    [&](vtkIdType a, vtkIdType b) { return xyz[a] < xyz[b] || (xyz[a] == xyz[b] && a < b); });
  std::vector<vtkIdType> canonical(numPoints);
  for (vtkIdType k = 0; k < numPoints; ++k)
  {
    const vtkIdType i = order[k];
    canonical[i] = (k > 0 && xyz[order[k - 1]] == xyz[i]) ? canonical[order[k - 1]] : i;
  }
  return canonical;
}
}
