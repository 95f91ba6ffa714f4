// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkSlicemapBoundaryCaps.h
 * @brief   Private: the caps that close a mesh's open edges, and their winding
 *          number near them (the WINDING fill rule).
 *
 * The generalized winding number w of a mesh M with open edges splits exactly
 * (DESIGN.md, "Winding numbers of open meshes"):
 *
 *   w_M(p) = W_{M + caps}(p) - c(p)
 *
 * where the caps close every loop of open edges (an edge a -> b used by more
 * triangles listing a then b than b then a, as often as the difference) with
 * its own triangle (a loop of three edges) or fans (around the loop's
 * centroid; a long loop: around the centroids of its runs of 8 edges, their
 * chords closed the same way), W_{M + caps} is the integer winding number
 * of the closed mesh M + caps (what the nonzero rule's column scan gives) and
 * c the caps' generalized winding number: the sum of their triangles' signed
 * solid angles (Van Oosterom & Strackee) over 4 pi. A centre is inside iff
 * |w| > 1/2: where |c| < 1/2 that is W != 0; so c is sampled only where
 * |c| >= 1/2 may hold, found with the bound |c| <= area / (4 pi d^2) of caps at
 * distance d from a box of centres, over a bounding-volume hierarchy of the
 * cap triangles and an octree of the grid's blocks. Far from small holes no
 * voxel needs a sample; cracks (loops of collinear edges) have caps of no area.
 *
 * Precision: each triangle's solid angle is computed in double from
 * coordinates relative to the centre; a sample within 1e-9 of a half-integer
 * (where W - c may be within rounding of 1/2) is computed again in long
 * double. Centres closer than that to 1/2 are ties (DESIGN.md, semantics).
 */
#ifndef vtkSlicemapBoundaryCaps_h
#define vtkSlicemapBoundaryCaps_h

#include "vtkType.h" // for vtkIdType

#include <functional> // for std::function
#include <utility>    // for std::pair
#include <vector>     // for std::vector

class vtkPoints;
class vtkSlicemapGrid;

namespace vtkSlicemapBoundaryCaps
{
/// The caps of a mesh: fans that close each loop of open edges.
struct Caps
{
  vtkIdType OpenEdges = 0;          // boundary edges (with multiplicity)
  vtkIdType Loops = 0;              // closed loops they form
  std::vector<double> Apexes;       // the fans' apexes, 3 each
  std::vector<vtkIdType> Triangles; // (b, a, apex) for each open edge a -> b and each chord
                                    // of the fans, (c, b, a) for a loop a -> b -> c -> a;
                                    // apex ids follow the mesh's points
  /**
   * The cap of a planar loop that is star-shaped from its centroid (a hole in
   * a planar face): Triangles' triangles [First, First + Count) lie within
   * Slab of the plane (Normal, Offset); seen from outside that slab they have
   * the winding number of a planar region of Area covered once, give or take
   * Perimeter * Slab / (4 pi h^2) at distance h beyond the slab (the ribbon
   * between the loop and its projection on the plane).
   */
  struct Planar
  {
    vtkIdType First, Count;
    double Normal[3], Offset, Slab, Area, Perimeter;
  };
  std::vector<Planar> PlanarCaps;
  double Area = 0.0;     // of the cap triangles
  double MeshArea = 0.0; // of the mesh's triangles
};

/**
 * The caps of `triangles` (3 point ids each; ids through `canonical`, the ids
 * welded by coordinates, when given). Degenerate triangles (two equal ids)
 * have no edges. `boundaryPoints` (when given: ids through
 * `canonical`) holds the lower id of every edge that may be open (in any order), as
 * vtkSlicemapComponents::Report::BoundaryPoints lists them; only those
 * edges are looked at.
 */
Caps Build(vtkPoints* points, const std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>* canonical, const std::vector<vtkIdType>* boundaryPoints = nullptr);

/**
 * c at each centre of `extent` (of `grid`) where |c| >= 1/2 may hold, as
 * (voxel id i + nx (j + ny k) of the whole grid, c). Each c is within 1e-9
 * or, farther from every half-integer, nearer to c than any half-integer
 * is: what deciding |W - c| > 1/2 for an integer W needs. `keepGoing` is called
 * between blocks (from any thread); when it returns false the sampling stops
 * and returns what it has.
 */
std::vector<std::pair<vtkIdType, double>> Sample(vtkPoints* points, const Caps& caps,
  const vtkSlicemapGrid& grid, const int extent[6], const std::function<bool()>& keepGoing);

/// The area of triangle (a, b, c).
double TriangleArea(const double a[3], const double b[3], const double c[3]);

/// The signed solid angle of triangle (a, b, c) seen from p, over 4 pi.
double TriangleWinding(const double a[3], const double b[3], const double c[3], const double p[3]);
}

#endif
// VTK-HeaderTest-Exclude: vtkSlicemapBoundaryCaps.h
