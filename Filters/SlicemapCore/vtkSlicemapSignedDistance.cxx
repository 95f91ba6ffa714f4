// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapSignedDistance.h"

#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapTriangleGeometry.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <utility>

namespace
{
using namespace vtkSlicemapTriangleGeometry;

// A chunk's triangles: at most this many, spanning at most this many voxels.
constexpr vtkIdType ChunkTriangles = 16;
constexpr double ChunkVoxels = 2.0;
// The voxels a block has along each axis: its chunks are sorted once for them.
constexpr int BlockSide = 4;

// The bits of x spread three apart (x < 2^21): one axis of a Morton code.
uint64_t Spread(uint64_t x)
{
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

// A bounding sphere: centre and radius.
struct Sphere
{
  double Centre[3];
  double Radius;
};

// A cylinder holding a piece of surface: centre, unit axis (0: none, a
// sphere), lateral radius and half height. Far more of a flat piece's
// neighbours are farther than a voxel's distance by this bound than by a
// sphere's.
struct Cylinder
{
  double Centre[3];
  double Axis[3];
  double Radius = 0.0;
  double Half = 0.0;

  // grown to hold point v
  void Hold(const double v[3])
  {
    double u[3], w[3];
    Subtract(v, this->Centre, u);
    const double a = Dot(this->Axis, u);
    for (int c = 0; c < 3; ++c)
    {
      w[c] = u[c] - a * this->Axis[c];
    }
    this->Radius = std::max(this->Radius, std::sqrt(Dot(w, w)));
    this->Half = std::max(this->Half, std::fabs(a));
  }

  // the squared distance from p to the cylinder: a lower bound of its piece's
  double Distance2(const double p[3]) const
  {
    double u[3], w[3];
    Subtract(p, this->Centre, u);
    const double a = Dot(this->Axis, u);
    for (int c = 0; c < 3; ++c)
    {
      w[c] = u[c] - a * this->Axis[c];
    }
    const double along = std::max(0.0, std::fabs(a) - this->Half);
    const double across = std::max(0.0, std::sqrt(Dot(w, w)) - this->Radius);
    return along * along + across * across;
  }
};

// The unit vector of n, or 0 for a null one.
void Normalize(const double n[3], double unit[3])
{
  const double length = std::sqrt(Dot(n, n));
  for (int c = 0; c < 3; ++c)
  {
    unit[c] = length > 0.0 ? n[c] / length : 0.0;
  }
}

// A triangle's bounds: its sphere, and its cylinder (about its centroid,
// along its normal, of no height).
struct TriangleBounds
{
  Sphere Ball;
  Cylinder Shape;
};

}

// The triangles in Morton order and their chunks, for the grid of Key
// (its bounds and voxel size): kept by the owner between Computes.
struct vtkSlicemapSignedDistance::Prepared
{
  std::vector<double> Ordered;        // the triangles' corners, in Morton order
  std::vector<TriangleBounds> Bounds; // each ordered triangle's
  std::vector<vtkIdType> ChunkStart;  // chunk c: ordered triangles [start[c], start[c+1])
  std::vector<Sphere> ChunkSpheres;
  std::vector<Cylinder> ChunkShapes;
  double Key[7] = { 0, 0, 0, 0, 0, 0, -1 };
};

namespace
{
// A chunk as a block sees it: its bound over the block's voxels, its sphere
// and its cylinder.
struct Candidate
{
  double Bound;
  Sphere Ball;
  const Cylinder* Shape;
  vtkIdType Chunk;
  bool operator<(const Candidate& other) const
  {
    return this->Bound < other.Bound || (this->Bound == other.Bound && this->Chunk < other.Chunk);
  }
};

// The squared distance from p to a sphere's centre.
double CentreDistance2(const Sphere& s, const double p[3])
{
  double d[3];
  Subtract(p, s.Centre, d);
  return Dot(d, d);
}
}

vtkSlicemapSignedDistance::vtkSlicemapSignedDistance()
  : Cache(std::make_unique<Prepared>())
{
}

vtkSlicemapSignedDistance::~vtkSlicemapSignedDistance() = default;

double vtkSlicemapSignedDistance::VoxelSize(const vtkSlicemapGrid& grid)
{
  return std::max({ grid.Spacing(0), grid.Spacing(1), grid.Spacing(2) });
}

void vtkSlicemapSignedDistance::SetTriangles(
  vtkPoints* points, const vtkIdType* triangles, vtkIdType numberOfTriangles)
{
  vtkSlicemapTriangleGeometry::CopyPoints(points, this->Points);
  this->Triangles = triangles;
  this->NumberOfTriangles = numberOfTriangles;
  this->Cache = std::make_unique<Prepared>();
}

// One Compute: the triangles in Morton order and their chunks, the slabs
// each chunk reaches, the output (and, for the whole grid, nearest triangles).
template <typename T>
class vtkSlicemapSignedDistance::Walk
{
public:
  Walk(const vtkSlicemapSignedDistance& owner, const vtkSlicemapGrid& grid, const int extent[6],
    double band, T* distances)
    : Owner(owner)
    , Grid(grid)
    , S(*owner.Cache)
    , Distances(distances)
  {
    std::copy(extent, extent + 6, this->Extent);
    for (int a = 0; a < 3; ++a)
    {
      this->Centres[a].resize(grid.Dims[a]);
      for (int k = 0; k < grid.Dims[a]; ++k)
      {
        this->Centres[a][k] = grid.Center(a, k);
      }
    }
    this->WholeGrid = std::isinf(band);
    this->Reach = (this->WholeGrid ? PROPAGATED_BAND : band) * VoxelSize(grid);
    this->NX = extent[1] - extent[0] + 1;
    this->NY = extent[3] - extent[2] + 1;
    this->NZ = extent[5] - extent[4] + 1;
  }

  // The distances, unsigned; the voxels in the band.
  void Run();

private:
  void Order();
  void MakeChunks();
  void BoundChunk(vtkIdType c);
  bool Range(const Sphere& s, int a, int& first, int& last) const;
  void Bucket();
  double BoxDistance(const Sphere& s, const int first[3], const int last[3]) const;
  void BlockVoxels(const int b[3], int first[3], int last[3]) const;
  void Block(vtkIdType block, std::vector<Candidate>& order);
  bool Chunk(vtkIdType voxel, const double p[3], vtkIdType chunk, T& best);
  void Voxel(
    vtkIdType voxel, const double p[3], const std::vector<Candidate>& order, vtkIdType& seed);
  void Propagate(int axis);
  vtkIdType Index(int x, int y, int z) const
  {
    return ((static_cast<vtkIdType>(z) - this->Extent[4]) * this->NY + (y - this->Extent[2])) *
      this->NX +
      (x - this->Extent[0]);
  }
  const double (*Vertices(vtkIdType i) const)[3]
  {
    return reinterpret_cast<const double(*)[3]>(this->S.Ordered.data() + 9 * i);
  }

  const vtkSlicemapSignedDistance& Owner;
  const vtkSlicemapGrid& Grid;
  T* Distances;
  int Extent[6];
  std::vector<double> Centres[3];
  bool WholeGrid;
  double Reach; // r: the band's half-width
  vtkIdType NX, NY, NZ;
  Prepared& S;                        // the owner's triangles in chunks, for this grid
  vtkIdType Blocks[3];                // blocks of BlockSide^3 voxels along x, y, z
  std::vector<vtkIdType> BlockStarts; // block b's chunks: BlockChunks[starts[b], starts[b+1])
  std::vector<vtkIdType> BlockChunks;
  std::vector<vtkIdType> Nearest; // the whole grid's: each voxel's nearest chunk, or -1
};

// The triangles sorted by the Morton code of their centroids (then by id):
// neighbours in space are neighbours in the order, whatever the input's.
template <typename T>
void vtkSlicemapSignedDistance::Walk<T>::Order()
{
  const vtkIdType n = this->Owner.NumberOfTriangles;
  std::vector<std::pair<uint64_t, vtkIdType>> keys(n);
  const double scale = static_cast<double>(1 << 21);
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType t = b; t < e; ++t)
      {
        uint64_t code = 0;
        for (int a = 0; a < 3; ++a)
        {
          double c = 0.0;
          for (int j = 0; j < 3; ++j)
          {
            c += this->Owner.Points[3 * this->Owner.Triangles[3 * t + j] + a];
          }
          const double lo = this->Grid.Bounds[2 * a], hi = this->Grid.Bounds[2 * a + 1];
          const double q = std::min(std::max((c / 3.0 - lo) / (hi - lo), 0.0), 1.0) * (scale - 1);
          code |= Spread(static_cast<uint64_t>(q)) << a;
        }
        keys[t] = { code, t };
      }
    });
  vtkSMPTools::Sort(keys.begin(), keys.end());
  this->S.Ordered.resize(9 * static_cast<size_t>(n));
  this->S.Bounds.resize(n);
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        const vtkIdType* ids = this->Owner.Triangles + 3 * keys[i].second;
        double* v = this->S.Ordered.data() + 9 * i;
        for (int j = 0; j < 3; ++j)
        {
          Copy(&this->Owner.Points[3 * ids[j]], v + 3 * j);
        }
        TriangleBounds& bounds = this->S.Bounds[i];
        Sphere& s = bounds.Ball;
        for (int a = 0; a < 3; ++a)
        {
          s.Centre[a] =
            0.5 * (std::min({ v[a], v[3 + a], v[6 + a] }) + std::max({ v[a], v[3 + a], v[6 + a] }));
        }
        s.Radius = std::sqrt(std::max(
          { CentreDistance2(s, v), CentreDistance2(s, v + 3), CentreDistance2(s, v + 6) }));
        double e1[3], e2[3], normal[3];
        Subtract(v + 3, v, e1);
        Subtract(v + 6, v, e2);
        Cross(e1, e2, normal);
        Cylinder& shape = bounds.Shape;
        Normalize(normal, shape.Axis);
        for (int a = 0; a < 3; ++a)
        {
          shape.Centre[a] = (v[a] + v[3 + a] + v[6 + a]) / 3.0;
        }
        for (int j = 0; j < 3; ++j)
        {
          shape.Hold(v + 3 * j);
        }
      }
    });
}

// Runs of neighbouring triangles, each with a sphere holding their spheres.
template <typename T>
void vtkSlicemapSignedDistance::Walk<T>::MakeChunks()
{
  const vtkIdType n = this->Owner.NumberOfTriangles;
  const double span = ChunkVoxels * VoxelSize(this->Grid);
  double lo[3], hi[3];
  for (vtkIdType i = 0; i < n; ++i)
  {
    const Sphere& s = this->S.Bounds[i].Ball;
    bool fits = !this->S.ChunkStart.empty() && i - this->S.ChunkStart.back() < ChunkTriangles;
    for (int a = 0; a < 3 && fits; ++a)
    {
      fits =
        std::max(hi[a], s.Centre[a] + s.Radius) - std::min(lo[a], s.Centre[a] - s.Radius) <= span;
    }
    if (!fits)
    {
      this->S.ChunkStart.push_back(i);
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = hi[a] = s.Centre[a];
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], s.Centre[a] - s.Radius);
      hi[a] = std::max(hi[a], s.Centre[a] + s.Radius);
    }
  }
  this->S.ChunkStart.push_back(n);
  const vtkIdType chunks = static_cast<vtkIdType>(this->S.ChunkStart.size()) - 1;
  this->S.ChunkSpheres.resize(chunks);
  this->S.ChunkShapes.resize(chunks);
  vtkSMPTools::For(0, chunks,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        this->BoundChunk(c);
      }
    });
}

// Chunk c's sphere (about its triangles' spheres' box) and cylinder (about
// the sphere's centre, along the area-weighted normal).
template <typename T>
void vtkSlicemapSignedDistance::Walk<T>::BoundChunk(vtkIdType c)
{
  Sphere& chunk = this->S.ChunkSpheres[c];
  double lo[3], hi[3];
  for (vtkIdType i = this->S.ChunkStart[c]; i < this->S.ChunkStart[c + 1]; ++i)
  {
    const Sphere& s = this->S.Bounds[i].Ball;
    for (int a = 0; a < 3; ++a)
    {
      const double l = s.Centre[a] - s.Radius, h = s.Centre[a] + s.Radius;
      lo[a] = i == this->S.ChunkStart[c] ? l : std::min(lo[a], l);
      hi[a] = i == this->S.ChunkStart[c] ? h : std::max(hi[a], h);
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    chunk.Centre[a] = 0.5 * (lo[a] + hi[a]);
  }
  chunk.Radius = 0.0;
  double normal[3] = { 0.0, 0.0, 0.0 };
  for (vtkIdType i = this->S.ChunkStart[c]; i < this->S.ChunkStart[c + 1]; ++i)
  {
    const Sphere& s = this->S.Bounds[i].Ball;
    chunk.Radius = std::max(chunk.Radius, std::sqrt(CentreDistance2(chunk, s.Centre)) + s.Radius);
    const double(*v)[3] = this->Vertices(i);
    double e1[3], e2[3], n[3];
    Subtract(v[1], v[0], e1);
    Subtract(v[2], v[0], e2);
    Cross(e1, e2, n);
    for (int a = 0; a < 3; ++a)
    {
      normal[a] += n[a]; // area-weighted
    }
  }
  Cylinder& shape = this->S.ChunkShapes[c];
  Copy(chunk.Centre, shape.Centre);
  Normalize(normal, shape.Axis);
  for (vtkIdType i = this->S.ChunkStart[c]; i < this->S.ChunkStart[c + 1]; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      shape.Hold(this->Vertices(i)[j]);
    }
  }
}

// The voxels of the extent along axis a whose centres lie within r of the
// sphere's reach along a (one more each side: rounding; the voxel test decides).
template <typename T>
bool vtkSlicemapSignedDistance::Walk<T>::Range(const Sphere& s, int a, int& first, int& last) const
{
  const double reach = s.Radius + this->Reach;
  const double h = this->Grid.Spacing(a), origin = this->Centres[a][0];
  const double lo = std::floor((s.Centre[a] - reach - origin) / h) - 1.0;
  const double hi = std::ceil((s.Centre[a] + reach - origin) / h) + 1.0;
  first = static_cast<int>(std::max(lo, static_cast<double>(this->Extent[2 * a])));
  last = static_cast<int>(std::min(hi, static_cast<double>(this->Extent[2 * a + 1])));
  return first <= last;
}

// Each block's chunks, those whose reach (their sphere grown by r) meets the
// box of its voxel centres; in any order (each block sorts its own).
template <typename T>
void vtkSlicemapSignedDistance::Walk<T>::Bucket()
{
  const vtkIdType chunks = static_cast<vtkIdType>(this->S.ChunkSpheres.size());
  const vtkIdType n[3] = { this->NX, this->NY, this->NZ };
  for (int a = 0; a < 3; ++a)
  {
    this->Blocks[a] = (n[a] + BlockSide - 1) / BlockSide;
  }
  const vtkIdType blocks = this->Blocks[0] * this->Blocks[1] * this->Blocks[2];
  auto visit = [&](vtkIdType c, auto&& add)
  {
    const Sphere& s = this->S.ChunkSpheres[c];
    int first[3], last[3];
    for (int a = 0; a < 3; ++a)
    {
      if (!this->Range(s, a, first[a], last[a]))
      {
        return;
      }
      first[a] = (first[a] - this->Extent[2 * a]) / BlockSide;
      last[a] = (last[a] - this->Extent[2 * a]) / BlockSide;
    }
    const double reach = s.Radius + this->Reach;
    for (int k = first[2]; k <= last[2]; ++k)
    {
      for (int j = first[1]; j <= last[1]; ++j)
      {
        for (int i = first[0]; i <= last[0]; ++i)
        {
          const int b[3] = { i, j, k };
          int lo[3], hi[3];
          this->BlockVoxels(b, lo, hi);
          if (this->BoxDistance(s, lo, hi) < reach)
          {
            add((static_cast<vtkIdType>(k) * this->Blocks[1] + j) * this->Blocks[0] + i);
          }
        }
      }
    }
  };
  std::vector<std::atomic<vtkIdType>> counts(blocks + 1);
  vtkSMPTools::For(0, blocks + 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        counts[i].store(0, std::memory_order_relaxed);
      }
    });
  vtkSMPTools::For(0, chunks,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        visit(
          c, [&](vtkIdType block) { counts[block + 1].fetch_add(1, std::memory_order_relaxed); });
      }
    });
  this->BlockStarts.resize(blocks + 1);
  vtkIdType sum = 0;
  for (vtkIdType i = 0; i <= blocks; ++i)
  {
    sum += counts[i].load(std::memory_order_relaxed);
    this->BlockStarts[i] = sum;
    counts[i].store(sum, std::memory_order_relaxed); // the next free place of block i
  }
  this->BlockChunks.resize(sum);
  vtkSMPTools::For(0, chunks,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        visit(c,
          [&](vtkIdType block)
          { this->BlockChunks[counts[block].fetch_add(1, std::memory_order_relaxed)] = c; });
      }
    });
}

// The voxels of block b: first[a] to last[a] along each axis.
template <typename T>
void vtkSlicemapSignedDistance::Walk<T>::BlockVoxels(
  const int b[3], int first[3], int last[3]) const
{
  for (int a = 0; a < 3; ++a)
  {
    first[a] = this->Extent[2 * a] + b[a] * BlockSide;
    last[a] = std::min(first[a] + BlockSide - 1, this->Extent[2 * a + 1]);
  }
}

// The distance from a sphere's centre to the box of the centres of the
// voxels first[a] to last[a].
template <typename T>
double vtkSlicemapSignedDistance::Walk<T>::BoxDistance(
  const Sphere& s, const int first[3], const int last[3]) const
{
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double lo = this->Centres[a][first[a]], hi = this->Centres[a][last[a]];
    const double d =
      s.Centre[a] < lo ? lo - s.Centre[a] : (s.Centre[a] > hi ? s.Centre[a] - hi : 0.0);
    d2 += d * d;
  }
  return std::sqrt(d2);
}

// The least of `best` and the distances from p to the triangles of `chunk`
// that their bounds (sphere and cylinder) do not keep farther; true when one
// was nearer.
template <typename T>
bool vtkSlicemapSignedDistance::Walk<T>::Chunk(
  vtkIdType voxel, const double p[3], vtkIdType chunk, T& best)
{
  bool nearer = false;
  for (vtkIdType i = this->S.ChunkStart[chunk]; i < this->S.ChunkStart[chunk + 1]; ++i)
  {
    const TriangleBounds& t = this->S.Bounds[i];
    const double b = static_cast<double>(best);
    const double tb = b + t.Ball.Radius;
    if (CentreDistance2(t.Ball, p) >= tb * tb || t.Shape.Distance2(p) >= b * b)
    {
      continue;
    }
    const double d2 = SquaredDistance(this->Vertices(i), p);
    if (d2 < b * b)
    {
      best = static_cast<T>(std::sqrt(d2));
      nearer = true;
      if (this->WholeGrid)
      {
        this->Nearest[voxel] = chunk;
      }
    }
  }
  return nearer;
}

// Voxel `voxel` at p: first the chunk `seed` (the previous voxel's nearest:
// a distance close to the least, so that the others are mostly skipped),
// then the chunks in the order of their bound over the block, until that
// bound reaches the distance, those whose sphere is nearer than it. `seed`
// becomes this voxel's nearest chunk.
template <typename T>
void vtkSlicemapSignedDistance::Walk<T>::Voxel(
  vtkIdType voxel, const double p[3], const std::vector<Candidate>& order, vtkIdType& seed)
{
  T& best = this->Distances[voxel];
  const vtkIdType first = seed;
  this->Chunk(voxel, p, first, best);
  for (const Candidate& candidate : order)
  {
    if (candidate.Bound >= static_cast<double>(best))
    {
      return; // the others are no nearer
    }
    const double bound = static_cast<double>(best) + candidate.Ball.Radius;
    if (candidate.Chunk != first && CentreDistance2(candidate.Ball, p) < bound * bound &&
      candidate.Shape->Distance2(p) < static_cast<double>(best) * static_cast<double>(best) &&
      this->Chunk(voxel, p, candidate.Chunk, best))
    {
      seed = candidate.Chunk;
    }
  }
}

// The voxels of block `block`, in sub-blocks of 2^3: for each, the block's
// chunks that can reach it sorted by their lower bound over it (the distance
// to the box of its voxel centres less the chunk's radius), then each voxel,
// its predecessor's nearest chunk first.
template <typename T>
void vtkSlicemapSignedDistance::Walk<T>::Block(vtkIdType block, std::vector<Candidate>& order)
{
  const int b[3] = { static_cast<int>(block % this->Blocks[0]),
    static_cast<int>((block / this->Blocks[0]) % this->Blocks[1]),
    static_cast<int>(block / (this->Blocks[0] * this->Blocks[1])) };
  int first[3], last[3];
  this->BlockVoxels(b, first, last);
  vtkIdType seed = this->BlockChunks[this->BlockStarts[block]];
  int lo[3], hi[3];
  for (lo[2] = first[2]; lo[2] <= last[2]; lo[2] += 2)
  {
    for (lo[1] = first[1]; lo[1] <= last[1]; lo[1] += 2)
    {
      for (lo[0] = first[0]; lo[0] <= last[0]; lo[0] += 2)
      {
        for (int a = 0; a < 3; ++a)
        {
          hi[a] = std::min(lo[a] + 1, last[a]);
        }
        order.clear();
        for (vtkIdType i = this->BlockStarts[block]; i < this->BlockStarts[block + 1]; ++i)
        {
          const vtkIdType chunk = this->BlockChunks[i];
          const Sphere& s = this->S.ChunkSpheres[chunk];
          const double bound = std::max(0.0, this->BoxDistance(s, lo, hi) - s.Radius);
          if (bound < this->Reach)
          {
            order.push_back({ bound, s, &this->S.ChunkShapes[chunk], chunk });
          }
        }
        if (order.empty())
        {
          continue;
        }
        std::sort(order.begin(), order.end());
        double p[3];
        for (int z = lo[2]; z <= hi[2]; ++z)
        {
          p[2] = this->Centres[2][z];
          for (int y = lo[1]; y <= hi[1]; ++y)
          {
            p[1] = this->Centres[1][y];
            for (int x = lo[0]; x <= hi[0]; ++x)
            {
              p[0] = this->Centres[0][x];
              this->Voxel(this->Index(x, y, z), p, order, seed);
            }
          }
        }
      }
    }
  }
}

// One sweep along `axis` each way: a voxel takes the triangles of its
// predecessor's nearest chunk that are nearer than its own.
template <typename T>
void vtkSlicemapSignedDistance::Walk<T>::Propagate(int axis)
{
  const vtkIdType n[3] = { this->NX, this->NY, this->NZ };
  const vtkIdType stride[3] = { 1, this->NX, this->NX * this->NY };
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  vtkSMPTools::For(0, n[u] * n[v],
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType line = b; line < e; ++line)
      {
        int index[3];
        index[u] = static_cast<int>(line % n[u]);
        index[v] = static_cast<int>(line / n[u]);
        double p[3];
        p[u] = this->Centres[u][this->Extent[2 * u] + index[u]];
        p[v] = this->Centres[v][this->Extent[2 * v] + index[v]];
        const vtkIdType start = index[u] * stride[u] + index[v] * stride[v];
        for (int direction = 0; direction < 2; ++direction)
        {
          vtkIdType previous = -1;
          for (vtkIdType k = 0; k < n[axis]; ++k)
          {
            const vtkIdType step = direction == 0 ? k : n[axis] - 1 - k;
            const vtkIdType voxel = start + step * stride[axis];
            const vtkIdType own = this->Nearest[voxel];
            if (previous >= 0 && previous != own)
            {
              p[axis] = this->Centres[axis][this->Extent[2 * axis] + step];
              this->Chunk(voxel, p, previous, this->Distances[voxel]);
            }
            previous = this->Nearest[voxel];
          }
        }
      }
    });
}

template <typename T>
void vtkSlicemapSignedDistance::Walk<T>::Run()
{
  const vtkIdType voxels = this->NX * this->NY * this->NZ;
  const T far = static_cast<T>(this->Reach);
  vtkSMPTools::Fill(this->Distances, this->Distances + voxels, far);
  if (this->WholeGrid)
  {
    this->Nearest.assign(voxels, -1);
  }
  // (the triangles' order and chunks depend on the grid's bounds and voxel size only)
  const double key[7] = { this->Grid.Bounds[0], this->Grid.Bounds[1], this->Grid.Bounds[2],
    this->Grid.Bounds[3], this->Grid.Bounds[4], this->Grid.Bounds[5], VoxelSize(this->Grid) };
  if (!std::equal(key, key + 7, this->S.Key))
  {
    this->Order();
    this->S.ChunkStart.clear();
    this->MakeChunks();
    std::copy(key, key + 7, this->S.Key);
  }
  this->Bucket();
  vtkSMPThreadLocal<std::vector<Candidate>> orders;
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->BlockStarts.size()) - 1,
    [&](vtkIdType b, vtkIdType e)
    {
      auto& order = orders.Local();
      for (vtkIdType i = b; i < e; ++i)
      {
        if (this->BlockStarts[i] < this->BlockStarts[i + 1])
        {
          this->Block(i, order);
        }
      }
    });
  if (!this->WholeGrid)
  {
    return;
  }
  // beyond the band: nothing known yet, then the neighbours' nearest triangles
  const T infinity = std::numeric_limits<T>::infinity();
  vtkSMPTools::For(0, voxels,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        if (this->Nearest[i] < 0)
        {
          this->Distances[i] = infinity;
        }
      }
    });
  for (int cycle = 0; cycle < 4; ++cycle)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      this->Propagate(axis);
    }
  }
}

template <typename T>
vtkIdType vtkSlicemapSignedDistance::Compute(const vtkSlicemapGrid& grid, const int extent[6],
  const unsigned char* occupancy, double band, T* distances) const
{
  Walk<T> walk(*this, grid, extent, band, distances);
  walk.Run();
  const vtkIdType voxels = static_cast<vtkIdType>(extent[1] - extent[0] + 1) *
    (extent[3] - extent[2] + 1) * (extent[5] - extent[4] + 1);
  const T reach =
    std::isinf(band) ? std::numeric_limits<T>::infinity() : static_cast<T>(band * VoxelSize(grid));
  std::atomic<vtkIdType> inBand(0);
  vtkSMPTools::For(0, voxels,
    [&](vtkIdType b, vtkIdType e)
    {
      vtkIdType count = 0;
      for (vtkIdType i = b; i < e; ++i)
      {
        count += distances[i] < reach;
        distances[i] = occupancy[i] ? -distances[i] : distances[i];
      }
      inBand += count;
    });
  return inBand;
}

template vtkIdType vtkSlicemapSignedDistance::Compute<float>(
  const vtkSlicemapGrid&, const int[6], const unsigned char*, double, float*) const;
template vtkIdType vtkSlicemapSignedDistance::Compute<double>(
  const vtkSlicemapGrid&, const int[6], const unsigned char*, double, double*) const;
