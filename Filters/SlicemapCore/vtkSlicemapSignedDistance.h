// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapSignedDistance
 * @brief   Signed Euclidean distance from voxel centres to a triangulated
 *          surface, exact in a narrow band, over any block of a grid
 *          (private to FiltersSlicemapCore).
 *
 * The distance of a voxel centre is the least distance, in double, to the
 * closest point of every triangle (Ericson's point-triangle routine,
 * vtkSlicemapTriangleGeometry), for every voxel whose distance is less than
 * the band's half-width r = K h, h the grid's largest spacing
 * (VoxelSize()); the others get r: the value is min(distance, r). The sign is
 * the caller's occupancy, never recomputed: negative (-0 on the surface)
 * exactly where the occupancy is set.
 *
 * The triangles, sorted along a Morton curve of their centroids, go in
 * chunks of neighbours (at most 16, spanning at most two voxels). Chunks and
 * triangles have two bounds each, whose distances bound theirs from below: a
 * sphere, and a cylinder along their (mean) normal, of their lateral radius
 * and thickness, which keeps the flat neighbours of a voxel's nearest point
 * out far better than a sphere does. The voxels go in blocks of 4^3,
 * processed in parallel, each writing its own voxels: a block lists the
 * chunks whose sphere grown by r reaches the box of its voxel centres; each
 * 2^3 sub-block sorts those by their lower bound over its own box (then by
 * chunk). Each voxel starts from its predecessor's nearest chunk, then takes
 * the chunks in that order until their bound reaches its distance, skipping
 * those whose bounds are no nearer, and of the others the triangles whose
 * bounds are nearer: an exact point-triangle distance each. Every voxel sees
 * the same chunks in the same order whatever the threads, and keeps the least
 * value (the float output rounds it: rounding keeps the order), so the result
 * does not depend on the number of threads.
 *
 * With an infinite band (the whole grid) the band of K = 3 is computed so,
 * keeping each voxel's nearest chunk; the other voxels then take the least
 * exact distance to the triangles of their neighbours' nearest chunks,
 * propagated by sweeps along x, y and z, both ways, four times (as vector
 * distance transforms propagate nearest points): exact to some triangle, so
 * never below the true distance, and equal to it but where the nearest
 * triangle is none of those the neighbours found (measured: see
 * docs/semantics.md).
 */
#ifndef vtkSlicemapSignedDistance_h
#define vtkSlicemapSignedDistance_h

#include "vtkType.h" // for vtkIdType

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkPoints;
class vtkSlicemapGrid;

class vtkSlicemapSignedDistance
{
public:
  /// The band an infinite K stands for before propagation.
  static constexpr double PROPAGATED_BAND = 3.0;

  /// h: the voxel size the band counts in, the largest spacing of `grid`.
  static double VoxelSize(const vtkSlicemapGrid& grid);

  /**
   * The surface: `numberOfTriangles` triangles of 3 point ids each, into
   * `points` (read once, in double).
   */
  void SetTriangles(vtkPoints* points, const vtkIdType* triangles, vtkIdType numberOfTriangles);

  /**
   * The signed distances at the centres of the voxels of `extent` (of
   * `grid`; x fastest) into `distances` (that many values), with the sign of
   * `occupancy` (the same voxels; nonzero: inside, negative), for a band of
   * `band` > 0 voxels (infinity: the whole grid). Returns the voxels whose
   * distance is less than the band's half-width (every voxel for the whole
   * grid). Triangles outside the extent grown by the band count too: a slab
   * of a larger grid gets the values the whole grid would. The triangles'
   * order and chunks are kept for the next Compute on a grid of the same
   * bounds and voxel size (a slab-wise caller sorts them once).
   */
  template <typename T>
  vtkIdType Compute(const vtkSlicemapGrid& grid, const int extent[6],
    const unsigned char* occupancy, double band, T* distances) const;

  vtkSlicemapSignedDistance();
  ~vtkSlicemapSignedDistance();

private:
  template <typename T>
  class Walk;
  struct Prepared;
  std::unique_ptr<Prepared> Cache; // the triangles' order and chunks of the last grid
  std::vector<double> Points;      // x, y, z a point
  const vtkIdType* Triangles = nullptr;
  vtkIdType NumberOfTriangles = 0;
};

#endif
