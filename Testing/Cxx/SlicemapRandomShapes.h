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
 * True when every edge of the triangles has exactly two faces, oppositely
 * oriented (closed, manifold, consistently oriented).
 */
bool IsWatertight(vtkPolyData* mesh);
}

#endif
