// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapBoundaryCaps' sampling: the caps' winding number c near the
// caps, where |c| >= 1/2 may hold (Sample), over a bounding-volume hierarchy
// of the cap triangles and an octree of the grid's blocks.
#include "vtkSlicemapBoundaryCaps.h"

#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapGrid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <tuple>

namespace vtkSlicemapBoundaryCaps
{
namespace
{
constexpr double FourPi = 4.0 * 3.14159265358979323846;
// Below 1/2 by more than this, a bound rules a sample out: the bounds are
// computed in double, far from their own rounding.
constexpr double Margin = 1e-9;

template <typename Real>
Real SolidAngle(const double a[3], const double b[3], const double c[3], const double p[3])
{
  Real x[3], y[3], z[3];
  for (int i = 0; i < 3; ++i)
  {
    x[i] = static_cast<Real>(a[i]) - p[i];
    y[i] = static_cast<Real>(b[i]) - p[i];
    z[i] = static_cast<Real>(c[i]) - p[i];
  }
  const Real det = x[0] * (y[1] * z[2] - y[2] * z[1]) - x[1] * (y[0] * z[2] - y[2] * z[0]) +
    x[2] * (y[0] * z[1] - y[1] * z[0]);
  auto dot = [](const Real* u, const Real* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  const Real lx = std::sqrt(dot(x, x)), ly = std::sqrt(dot(y, y)), lz = std::sqrt(dot(z, z));
  const Real den = lx * ly * lz + dot(x, y) * lz + dot(y, z) * lx + dot(z, x) * ly;
  return 2 * std::atan2(det, den);
}
}

double TriangleWinding(const double a[3], const double b[3], const double c[3], const double p[3])
{
  return SolidAngle<double>(a, b, c, p) / FourPi;
}

namespace
{
/**
 * A bounding-volume hierarchy of the cap triangles: each node's box and the
 * area of its triangles, which bound the winding number of its triangles at
 * distance d from the box by area / (4 pi d^2) (and by 1/2 a triangle).
 */
class CapTree
{
public:
  CapTree(vtkPoints* points, const Caps& caps)
  {
    const vtkIdType numberOfPoints = points->GetNumberOfPoints();
    const size_t n = caps.Triangles.size() / 3;
    this->Coordinates.resize(9 * n);
    for (size_t t = 0; t < n; ++t)
    {
      for (int v = 0; v < 3; ++v)
      {
        const vtkIdType id = caps.Triangles[3 * t + v];
        double* x = &this->Coordinates[9 * t + 3 * v];
        if (id < numberOfPoints)
        {
          points->GetPoint(id, x);
        }
        else
        {
          std::copy_n(&caps.Apexes[3 * (id - numberOfPoints)], 3, x);
        }
      }
    }
    std::vector<size_t> order(n);
    for (size_t t = 0; t < n; ++t)
    {
      order[t] = t;
    }
    this->PlanarCaps = caps.PlanarCaps;
    this->GroupOf.assign(n, -1);
    for (size_t g = 0; g < caps.PlanarCaps.size(); ++g)
    {
      const Caps::Planar& planar = caps.PlanarCaps[g];
      std::fill_n(this->GroupOf.begin() + planar.First, planar.Count, static_cast<int>(g));
    }
    this->Nodes.reserve(2 * n / LeafSize + 2);
    this->Nodes.emplace_back();
    this->Split(order, 0, n, 0);
    std::vector<double> sorted(9 * n);
    for (size_t t = 0; t < n; ++t)
    {
      std::copy_n(&this->Coordinates[9 * order[t]], 9, &sorted[9 * t]);
    }
    this->Coordinates.swap(sorted);
    this->Planes.resize(5 * n);
    for (size_t t = 0; t < n; ++t)
    {
      TrianglePlane(&this->Coordinates[9 * t], &this->Planes[5 * t]);
    }
  }

  /**
   * What a box's bound leaves to its sub-boxes: the nodes to look at again
   * (Open) and the sum of the bounds of those that need not be (Fixed). A
   * bound at a box holds at every box inside it, so a sub-box starts from
   * its parent's frontier instead of from the root.
   */
  struct Frontier
  {
    std::vector<int> Open{ 0 };
    double Fixed = 0.0;
  };

  /**
   * An upper bound of |c| at the points of box [lo, hi], from the frontier
   * `in` of a box that holds it (the root's: Frontier{}); as soon as it
   * reaches `limit`, some value >= limit. A node at distance d > 0 counts
   * area / (4 pi d^2) (or its children, while that is large); a leaf's
   * triangles each count the least of that, 1/2, and the bound of a planar
   * region of its area at the box's distance from its plane (DiscBound).
   * The points are the centres lo + k step of the box (a lattice), not all
   * of it: a cap between centres is as far as the centres nearest to it.
   * `out` (when given) receives the frontier for the boxes inside this one.
   */
  double BoxBound(const double lo[3], const double hi[3], const double step[3], double limit,
    const Frontier& in, Frontier* out) const
  {
    double sum = in.Fixed;
    std::vector<int> stack(in.Open);
    if (out)
    {
      out->Open.clear();
      out->Fixed = in.Fixed;
    }
    while (!stack.empty())
    {
      const int index = stack.back();
      const Node& node = this->Nodes[index];
      stack.pop_back();
      const double d2 = LatticeDistance2(node.Box, lo, hi, step);
      const double bound = NodeBound(node, d2, lo, hi);
      if (node.Planar >= 0 && !(d2 > 0 && bound <= BoxAccept))
      {
        // a planar cap: the least of its own bound and its parts' (looked
        // at again in sub-boxes)
        const double planar = this->PlanarBound(this->PlanarCaps[node.Planar], lo, hi);
        const double budget = std::min(planar, limit - sum);
        sum += std::min(planar,
          node.Child < 0 ? this->LeafBound(node, lo, hi, step)
                         : this->BoxBound(lo, hi, step, budget,
                             Frontier{ { node.Child, node.Child + 1 }, 0.0 }, nullptr));
        if (out)
        {
          out->Open.push_back(index);
        }
      }
      else if (node.Child >= 0 && (d2 > 0 && bound <= BoxAccept))
      {
        sum += bound;
        if (out)
        {
          out->Fixed += bound;
        }
      }
      else if (node.Child < 0)
      {
        sum += this->LeafBound(node, lo, hi, step);
        if (out)
        {
          out->Open.push_back(index); // a smaller box may bound it by less
        }
      }
      else
      {
        stack.push_back(node.Child);
        stack.push_back(node.Child + 1);
      }
      if (sum >= limit)
      {
        if (out)
        {
          out->Open.insert(out->Open.end(), stack.begin(), stack.end());
        }
        return sum;
      }
    }
    return sum;
  }

  /**
   * c at p from the leaves near it, in Real; nodes whose bound is at most
   * `accept` add their bound to `far` instead (accept 0: every triangle).
   */
  template <typename Real>
  Real Winding(const double p[3], double accept, double& far) const
  {
    Real sum = 0;
    far = 0.0;
    std::vector<int> stack{ 0 };
    while (!stack.empty())
    {
      const Node& node = this->Nodes[stack.back()];
      stack.pop_back();
      const double d2 = LatticeDistance2(node.Box, p, p, nullptr);
      const double bound = NodeBound(node, d2, p, p);
      if (d2 > 0 && bound <= accept)
      {
        far += bound;
      }
      else if (node.Child < 0)
      {
        for (vtkIdType t = node.First; t < node.First + node.Count; ++t)
        {
          const double* x = &this->Coordinates[9 * t];
          sum += SolidAngle<Real>(x, x + 3, x + 6, p);
        }
      }
      else
      {
        stack.push_back(node.Child);
        stack.push_back(node.Child + 1);
      }
    }
    return sum / static_cast<Real>(FourPi);
  }

private:
  static constexpr size_t LeafSize = 4;
  // A box's nodes whose bound is at most this count by it; others split.
  static constexpr double BoxAccept = 1.0 / 64;

  struct Node
  {
    double Box[6];
    double Area;
    vtkIdType First, Count;
    int Child;  // first of two children; -1 for a leaf
    int Planar; // the planar cap whose triangles these are, all of them; or -1
    // The plane the triangles lie near (caps of planar loops: on it): unit
    // normal and offset, the farthest vertex from it (Slab) and the sum of
    // area_t |n_t - n| over the triangles (TiltArea; negative when no plane
    // fits).
    double Normal[3], Offset, Slab, TiltArea;
  };

  /**
   * A node's bound at the points of box [lo, hi] (d2 from its box): the least
   * of 1/2 a triangle, area / (4 pi d^2) and, near a plane, the sum of
   * area_t h_t / (4 pi d^3): a triangle's solid angle is at most its area
   * times its plane's distance h_t over d^3, and h_t <= h + Slab + |n_t - n| D
   * (h, D: the box's farthest from the plane and from the node's box). Points
   * in a cap's plane get ~0 from its far parts.
   */
  static double NodeBound(const Node& node, double d2, const double lo[3], const double hi[3])
  {
    if (!(d2 > 0))
    {
      return 0.5 * node.Count;
    }
    double bound = std::min(0.5 * node.Count, node.Area / (FourPi * d2));
    if (node.TiltArea >= 0.0)
    {
      double centre, reach, far2 = 0.0;
      PlaneSpan(node.Normal, node.Offset, lo, hi, centre, reach);
      for (int a = 0; a < 3; ++a)
      {
        const double gap = std::max(hi[a] - node.Box[2 * a], node.Box[2 * a + 1] - lo[a]);
        far2 += gap * gap;
      }
      const double h = std::fabs(centre) + reach + node.Slab;
      bound = std::min(
        bound, (node.Area * h + node.TiltArea * std::sqrt(far2)) / (FourPi * d2 * std::sqrt(d2)));
    }
    return bound;
  }

  // The node's plane (see Node) from the area vectors of its triangles
  // (order[node.First, node.First + node.Count)).
  void FitPlane(Node& node, const std::vector<size_t>& order) const
  {
    double sum[3] = { 0, 0, 0 };
    for (vtkIdType t = node.First; t < node.First + node.Count; ++t)
    {
      const double* x = &this->Coordinates[9 * order[t]];
      const double u[3] = { x[3] - x[0], x[4] - x[1], x[5] - x[2] };
      const double v[3] = { x[6] - x[0], x[7] - x[1], x[8] - x[2] };
      sum[0] += u[1] * v[2] - u[2] * v[1];
      sum[1] += u[2] * v[0] - u[0] * v[2];
      sum[2] += u[0] * v[1] - u[1] * v[0];
    }
    const double length = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
    node.TiltArea = -1.0;
    if (!(length > 0))
    {
      return;
    }
    for (int a = 0; a < 3; ++a)
    {
      node.Normal[a] = sum[a] / length;
    }
    const double* first = &this->Coordinates[9 * order[node.First]];
    node.Offset = node.Normal[0] * first[0] + node.Normal[1] * first[1] + node.Normal[2] * first[2];
    node.Slab = 0.0;
    double tilt = 0.0; // sum of area_t |n_t - n|
    for (vtkIdType t = node.First; t < node.First + node.Count; ++t)
    {
      const double* x = &this->Coordinates[9 * order[t]];
      for (int v = 0; v < 3; ++v)
      {
        const double* y = x + 3 * v;
        node.Slab = std::max(node.Slab,
          std::fabs(
            node.Normal[0] * y[0] + node.Normal[1] * y[1] + node.Normal[2] * y[2] - node.Offset));
      }
      double plane[5];
      TrianglePlane(x, plane);
      if (plane[4] > 0)
      {
        const double dn[3] = { plane[0] - node.Normal[0], plane[1] - node.Normal[1],
          plane[2] - node.Normal[2] };
        tilt += plane[4] * std::sqrt(dn[0] * dn[0] + dn[1] * dn[1] + dn[2] * dn[2]);
      }
    }
    node.TiltArea = tilt;
  }

  /**
   * The most |c| of a planar region of area `area` can be at distance h from
   * its plane: that of a disc of that area centred below the point (the
   * integrand h / r^3 of the solid angle decreases away from the foot), over
   * 4 pi: (1 - h / sqrt(h^2 + area / pi)) / 2.
   */
  static double DiscBound(double area, double h)
  {
    return 0.5 * (1.0 - h / std::sqrt(h * h + area / 3.14159265358979323846));
  }

  // A triangle's unit normal, plane offset and area (5 values), or a zero
  // normal and zero area for a degenerate one.
  static void TrianglePlane(const double* x, double* plane)
  {
    const double u[3] = { x[3] - x[0], x[4] - x[1], x[5] - x[2] };
    const double v[3] = { x[6] - x[0], x[7] - x[1], x[8] - x[2] };
    double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& c : n)
    {
      c = length > 0 ? c / length : 0.0;
    }
    std::copy(n, n + 3, plane);
    plane[3] = n[0] * x[0] + n[1] * x[1] + n[2] * x[2];
    plane[4] = 0.5 * length;
  }

  // The bound of a planar cap at box [lo, hi] (see Caps::Planar): that of a
  // planar region of its area (DiscBound) plus the ribbon's, beyond its slab;
  // none within it.
  static double PlanarBound(const Caps::Planar& planar, const double lo[3], const double hi[3])
  {
    double centre, reach;
    PlaneSpan(planar.Normal, planar.Offset, lo, hi, centre, reach);
    const double h = std::fabs(centre) - reach - planar.Slab;
    if (!(h > 0))
    {
      return std::numeric_limits<double>::infinity();
    }
    return DiscBound(planar.Area, h) + planar.Perimeter * planar.Slab / (FourPi * h * h);
  }

  // The bound of the leaf's triangles at the centres of box [lo, hi] (see
  // BoxBound), each triangle at its own distance.
  double LeafBound(
    const Node& node, const double lo[3], const double hi[3], const double step[3]) const
  {
    double sum = 0.0;
    for (vtkIdType t = node.First; t < node.First + node.Count; ++t)
    {
      const double* plane = &this->Planes[5 * t];
      // the box's distance from the plane: 0 when the plane cuts it
      double centre, reach;
      PlaneSpan(plane, plane[3], lo, hi, centre, reach);
      // (the plane's rounding is far below the margin of 1/2)
      const double h = std::max(0.0, std::fabs(centre) - reach);
      double bound = std::min(0.5, DiscBound(plane[4], h));
      const double* x = &this->Coordinates[9 * t];
      double box[6];
      for (int a = 0; a < 3; ++a)
      {
        box[2 * a] = std::min({ x[a], x[3 + a], x[6 + a] });
        box[2 * a + 1] = std::max({ x[a], x[3 + a], x[6 + a] });
      }
      const double d2 = LatticeDistance2(box, lo, hi, step);
      if (d2 > 0)
      {
        // the solid angle is at most area * (height / d) / d^2: near its
        // plane a triangle is seen edge-on
        const double far = std::fabs(centre) + reach;
        bound = std::min(bound, plane[4] * std::min(1.0, far / std::sqrt(d2)) / (FourPi * d2));
      }
      sum += bound;
    }
    return sum;
  }

  // The signed distance of box [lo, hi]'s centre from the plane (unit normal,
  // offset) and the box's half extent along the normal.
  static void PlaneSpan(const double normal[3], double offset, const double lo[3],
    const double hi[3], double& centre, double& reach)
  {
    centre = -offset;
    reach = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      centre += normal[a] * 0.5 * (lo[a] + hi[a]);
      reach += std::fabs(normal[a]) * 0.5 * (hi[a] - lo[a]);
    }
  }

  // The least squared distance from a box (6 values) to the centres lo + k step
  // in [lo, hi]: per axis (the centres are a product of the axes' centres),
  // the gap from the node's side to the nearest centre outside it, 0 when a
  // centre lies in it. (A point, lo = hi, needs no step.)
  static double LatticeDistance2(
    const double box[6], const double lo[3], const double hi[3], const double step[3])
  {
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double b0 = box[2 * a], b1 = box[2 * a + 1];
      double gap = std::max({ 0.0, b0 - hi[a], lo[a] - b1 });
      if (gap == 0.0 && b0 > lo[a] && hi[a] > lo[a])
      {
        // the first centre at or above b0 (b0 <= hi: one exists)
        const double above = lo[a] + std::ceil((b0 - lo[a]) / step[a]) * step[a];
        if (above > b1)
        {
          gap = std::min(above - b1, b0 - (above - step[a]));
        }
      }
      d2 += gap * gap;
    }
    return d2;
  }

  // Orders order[first, first + count) along `axis` and returns where to
  // split it: at the median of the triangles' centroids; or, unless `within`
  // (all of one planar cap), of the planar caps' and other triangles' centroids,
  // keeping each planar cap on one side (so that some node holds it whole).
  size_t Halve(std::vector<size_t>& order, size_t first, size_t count, int axis, bool within) const
  {
    auto centroid = [&](size_t t)
    {
      const double* x = &this->Coordinates[9 * t];
      return x[axis] + x[3 + axis] + x[6 + axis];
    };
    const auto begin = order.begin() + first, end = begin + count;
    size_t half = count / 2;
    if (within || std::all_of(begin, end, [this](size_t t) { return this->GroupOf[t] < 0; }))
    {
      std::nth_element(
        begin, begin + half, end, [&](size_t s, size_t t) { return centroid(s) < centroid(t); });
      return half;
    }
    // a planar cap sorts as one item, at the centroid of its first triangle
    // (Coordinates are in the caps' order until the tree is built), its
    // triangles in order of index
    auto item = [&](size_t t)
    {
      const int g = this->GroupOf[t];
      return std::make_tuple(
        centroid(g >= 0 ? static_cast<size_t>(this->PlanarCaps[g].First) : t), g, t);
    };
    std::sort(begin, end, [&](size_t s, size_t t) { return item(s) < item(t); });
    auto boundary = [&](size_t i) // a split before order[first + i] cuts no planar cap
    {
      const int g = this->GroupOf[*(begin + i)];
      return g < 0 || g != this->GroupOf[*(begin + i - 1)];
    };
    size_t below = half, above = half;
    while (below > 0 && !boundary(below))
    {
      --below;
    }
    while (above < count && !boundary(above))
    {
      ++above;
    }
    half = below == 0 ? above : (above == count || half - below <= above - half ? below : above);
    return half;
  }

  // Node `index` for order[first, first + count): median split of the
  // centroids along the longest side of its box (see Halve).
  void Split(std::vector<size_t>& order, size_t first, size_t count, int index)
  {
    Node node;
    node.First = static_cast<vtkIdType>(first);
    node.Count = static_cast<vtkIdType>(count);
    node.Area = 0.0;
    node.Child = -1;
    for (int a = 0; a < 3; ++a)
    {
      node.Box[2 * a] = std::numeric_limits<double>::infinity();
      node.Box[2 * a + 1] = -std::numeric_limits<double>::infinity();
    }
    for (size_t i = first; i < first + count; ++i)
    {
      const double* x = &this->Coordinates[9 * order[i]];
      node.Area += TriangleArea(x, x + 3, x + 6);
      for (int v = 0; v < 3; ++v)
      {
        for (int a = 0; a < 3; ++a)
        {
          node.Box[2 * a] = std::min(node.Box[2 * a], x[3 * v + a]);
          node.Box[2 * a + 1] = std::max(node.Box[2 * a + 1], x[3 * v + a]);
        }
      }
    }
    this->FitPlane(node, order);
    const int group = this->GroupOf[order[first]];
    const bool single = group >= 0 &&
      std::all_of(order.begin() + first, order.begin() + first + count,
        [&](size_t t) { return this->GroupOf[t] == group; });
    node.Planar =
      single && static_cast<vtkIdType>(count) == this->PlanarCaps[group].Count ? group : -1;
    if (count > LeafSize)
    {
      int axis = 0;
      for (int a = 1; a < 3; ++a)
      {
        if (node.Box[2 * a + 1] - node.Box[2 * a] > node.Box[2 * axis + 1] - node.Box[2 * axis])
        {
          axis = a;
        }
      }
      const size_t half = this->Halve(order, first, count, axis, single);
      node.Child = static_cast<int>(this->Nodes.size());
      this->Nodes.resize(this->Nodes.size() + 2);
      this->Split(order, first, half, node.Child);
      this->Split(order, first + half, count - half, node.Child + 1);
    }
    this->Nodes[index] = node;
  }

  std::vector<double> Coordinates; // 9 a triangle
  std::vector<double> Planes;      // 5 a triangle: unit normal, offset, area
  std::vector<Node> Nodes;
  std::vector<Caps::Planar> PlanarCaps;
  std::vector<int> GroupOf; // per triangle (as given): its planar cap, or -1
};
}

namespace
{
/**
 * The samples of one block of centres, [lo, hi] in index space, split in
 * octants while the caps' bound reaches 1/2.
 */
class BlockSampler
{
public:
  BlockSampler(const CapTree& tree, const vtkSlicemapGrid& grid)
    : Tree(tree)
    , Grid(grid)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Step[a] = grid.Spacing(a);
    }
  }

  void Visit(const int lo[3], const int hi[3], const CapTree::Frontier& frontier,
    std::vector<std::pair<vtkIdType, double>>& out) const
  {
    double plo[3], phi[3];
    for (int a = 0; a < 3; ++a)
    {
      plo[a] = this->Grid.Center(a, lo[a]);
      phi[a] = this->Grid.Center(a, hi[a]);
    }
    if (lo[0] == hi[0] && lo[1] == hi[1] && lo[2] == hi[2])
    {
      double c = 0.0;
      if (this->NeedsSample(plo, frontier, c))
      {
        const vtkIdType nx = this->Grid.Dims[0], ny = this->Grid.Dims[1];
        out.emplace_back(lo[0] + nx * (lo[1] + ny * static_cast<vtkIdType>(lo[2])), c);
      }
      return;
    }
    CapTree::Frontier inner;
    if (this->Tree.BoxBound(plo, phi, this->Step, 0.5 - Margin, frontier, &inner) < 0.5 - Margin)
    {
      return;
    }
    int mid[3];
    for (int a = 0; a < 3; ++a)
    {
      mid[a] = lo[a] + (hi[a] - lo[a]) / 2; // halves [lo, mid], [mid + 1, hi]
    }
    for (int octant = 0; octant < 8; ++octant)
    {
      int clo[3], chi[3];
      bool empty = false;
      for (int a = 0; a < 3; ++a)
      {
        const bool upper = (octant >> a) & 1;
        clo[a] = upper ? mid[a] + 1 : lo[a];
        chi[a] = upper ? hi[a] : mid[a];
        empty |= clo[a] > chi[a];
      }
      if (!empty)
      {
        this->Visit(clo, chi, inner, out);
      }
    }
  }

private:
  // c at centre p, refined until |c| >= 1/2 is decided; true when it may be.
  bool NeedsSample(const double p[3], const CapTree::Frontier& frontier, double& c) const
  {
    if (this->Tree.BoxBound(p, p, this->Step, 0.5 - Margin, frontier, nullptr) < 0.5 - Margin)
    {
      return false; // the areas' bound suffices, no solid angle needed
    }
    double far = 0.0;
    // coarse to fine; far parts in the plane of p (a planar cap's) count ~0
    // from 1e-12 on, so that the centres on a cap need no sum over all of it
    for (double accept : { 1e-2, 1e-4, 1e-12, 0.0 })
    {
      c = this->Tree.Winding<double>(p, accept, far);
      if (std::fabs(c) + far < 0.5 - Margin)
      {
        return false;
      }
      // c within rounding (the long double pass below refines it), or no
      // half-integer within its error: W - c is on the same side of 1/2 for
      // every integer W as it is exactly
      if (far < 0.1 * Margin || far < std::fabs(c - std::floor(c) - 0.5) - Margin)
      {
        break;
      }
    }
    // |W - c| may be within rounding of 1/2: once more in long double (far
    // parts of at most 1e-15 each only where they lie in the plane of p)
    if (std::fabs(c - std::floor(c) - 0.5) < Margin)
    {
      c = static_cast<double>(this->Tree.Winding<long double>(p, 1e-15, far));
    }
    return std::fabs(c) >= 0.5 - Margin;
  }

  const CapTree& Tree;
  const vtkSlicemapGrid& Grid;
  double Step[3]; // between centres
};
}

std::vector<std::pair<vtkIdType, double>> Sample(vtkPoints* points, const Caps& caps,
  const vtkSlicemapGrid& grid, const int extent[6], const std::function<bool()>& keepGoing)
{
  std::vector<std::pair<vtkIdType, double>> samples;
  if (caps.Triangles.empty())
  {
    return samples;
  }
  const CapTree tree(points, caps);
  const BlockSampler sampler(tree, grid);
  constexpr int Block = 16;
  int blocks[3];
  for (int a = 0; a < 3; ++a)
  {
    blocks[a] = (extent[2 * a + 1] - extent[2 * a] + Block) / Block;
  }
  const vtkIdType numBlocks = static_cast<vtkIdType>(blocks[0]) * blocks[1] * blocks[2];
  vtkSMPThreadLocal<std::vector<std::pair<vtkIdType, double>>> found;
  std::atomic<bool> stop(false);
  vtkSMPTools::For(0, numBlocks, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      auto& out = found.Local();
      for (vtkIdType b = begin; b < end && !stop; ++b)
      {
        const vtkIdType index[3] = { b % blocks[0], (b / blocks[0]) % blocks[1],
          b / (static_cast<vtkIdType>(blocks[0]) * blocks[1]) };
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a)
        {
          lo[a] = extent[2 * a] + static_cast<int>(index[a]) * Block;
          hi[a] = std::min(lo[a] + Block - 1, extent[2 * a + 1]);
        }
        sampler.Visit(lo, hi, CapTree::Frontier{}, out);
        if (!keepGoing())
        {
          stop = true;
        }
      }
    });
  for (auto& part : found)
  {
    samples.insert(samples.end(), part.begin(), part.end());
  }
  std::sort(samples.begin(), samples.end());
  return samples;
}
}
