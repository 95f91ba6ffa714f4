// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Random closed meshes for the property tests, drawn from a seed: unions of
// transformed spheres and boxes merged into one watertight surface (CGAL
// corefinement with exact constructions), and convex hulls of random points.
// CGAL's headers stay in SlicemapRandomShapes.cxx.
#ifndef SlicemapRandomShapes_h
#define SlicemapRandomShapes_h

#include "vtkSmartPointer.h"

class vtkPolyData;

namespace SlicemapTest
{
/**
 * The union of 2 to 4 spheres (ellipsoids) and boxes, each randomly scaled,
 * rotated and placed so that they overlap, as one closed, outward-oriented
 * triangle mesh. Empty polydata when CGAL could not merge them (reported).
 */
vtkSmartPointer<vtkPolyData> RandomUnion(unsigned int seed);

/**
 * The convex hull of 8 to 200 random points in a randomly rotated ellipsoid.
 */
vtkSmartPointer<vtkPolyData> RandomConvexHull(unsigned int seed);

/**
 * What RandomOverlappingScene made.
 */
struct SceneParts
{
  int Parts = 0;    // closed parts appended, cavities included
  int Flipped = 0;  // parts facing inward (not cavities)
  int Cavities = 0; // inward shells nested in a part (winding 0 inside)
  int Nested = 0;   // outward parts nested in a part (winding 2 inside)
};

/**
 * A scene of 2 to 7 closed parts appended into one polydata without any
 * boolean, overlapping: spheres (ellipsoids), boxes, tori and convex hulls,
 * randomly scaled, rotated and placed in a small region; about one part in
 * six flipped (facing inward); some parts given a nested shell: a smaller
 * copy inside, flipped (an inward cavity, winding 0 inside) or not (winding 2).
 * Every part is closed and consistently oriented; the scene overlaps itself.
 */
vtkSmartPointer<vtkPolyData> RandomOverlappingScene(unsigned int seed, SceneParts* parts = nullptr);

/**
 * True when every edge of the triangles has exactly two faces, oppositely
 * oriented (closed, manifold, consistently oriented).
 */
bool IsWatertight(vtkPolyData* mesh);
}

#endif
