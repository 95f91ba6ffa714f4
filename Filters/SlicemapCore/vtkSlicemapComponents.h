// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkSlicemapComponents.h
 * @brief   Private: connected components of a triangle list, their orientation
 *          (made consistent where it is not), and the reversal of closed
 *          components that face inward and do not lie inside the others.
 *
 * Triangles are connected where they share a point (as
 * vtkPolyDataConnectivityFilter connects cells; point ids through `canonical`,
 * the ids welded by coordinates, when given), so that one pass of union-find
 * over the points finds the components. A component is
 * - open when some edge of it is used by an odd number of its triangles;
 * - inconsistently oriented when some edge is used by as many triangles as
 *   it needs to be closed but not traversed equally often in each direction
 *   (two neighbours that disagree on which side is out);
 * - inward when it is closed and consistent (after the repair below) and its
 *   signed volume (the sum of det(a, b, c) / 6 over its triangles, in double,
 *   relative to one of its points) is negative: its triangles face into what
 *   they bound.
 * The triangles of an inconsistent component are oriented alike where they
 * can be (as vtkPolyDataNormals' Consistency does): breadth first across the
 * manifold edges (used by exactly two of its triangles; open and non-manifold
 * edges do not propagate), a neighbour that traverses the shared edge in the
 * same direction is flipped. Each patch so connected (a component is one
 * patch unless it is pinched at a point or a non-manifold edge) then takes the
 * orientation that keeps the larger share of its triangles as given, by area
 * (ties by count, then as given), so that a minority of flipped faces is
 * turned back and a consistent component is never touched. A patch where the
 * propagation meets itself with the other orientation (a Moebius-like strip)
 * is not orientable and stays as given.
 * An inward component *lies inside the others* when the winding number of all
 * the other triangles (as repaired, before any reversal) is not 0 at each of its
 * six extreme vertices (its lowest and highest along x, y and z), counted as
 * signed crossings of a ray along +z in double. One that does not (it lies
 * in no other, or only partly overlaps others) is a part whose file faces
 * inward, not the cavity of an enclosing shell; Analyze() lists its
 * triangles and Reverse() reverses them (the nonzero fill rule), so it fills. An inward
 * component inside the others stays as it is (a cavity).
 */
#ifndef vtkSlicemapComponents_h
#define vtkSlicemapComponents_h

#include "vtkType.h" // for vtkIdType

#include <vector> // for std::vector

class vtkPoints;

namespace vtkSlicemapComponents
{
/// Edges used by an odd number of triangles (open) and by more than two.
struct EdgeCounts
{
  vtkIdType Open = 0;
  vtkIdType NonManifold = 0;
};

struct Report
{
  vtkIdType Components = 0;         // connected by shared points
  vtkIdType Inconsistent = 0;       // as given, orientation disagrees across some edge
  vtkIdType Repaired = 0;           // inconsistent as given, consistent after ToFlip
  vtkIdType NonOrientable = 0;      // with a patch that no flips make consistent
  vtkIdType Inward = 0;             // closed, consistent, negative signed volume
  vtkIdType Reversed = 0;           // inward, not inside the others: to be reversed
  EdgeCounts Edges;                 // as CountEdges() counts them
  std::vector<vtkIdType> ToFlip;    // triangles against the majority of their patch
  std::vector<vtkIdType> ToReverse; // the triangles of the reversed components
  // The lower point ids (through `canonical`), sorted, of every edge that
  // may be open once ToFlip and ToReverse are applied: used an odd number of
  // times, unevenly, or by more than two triangles. (Repairs flip whole
  // patches and components, so an edge of two triangles that agree stays
  // closed.) What the winding rule's caps need instead of all the edges.
  std::vector<vtkIdType> BoundaryPoints;
};

/**
 * Analyze the triangles (3 point ids each, ids through `canonical` when
 * given). Degenerate triangles (two equal ids) belong to no component.
 */
Report Analyze(vtkPoints* points, const std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>* canonical);

/**
 * Reverse the report's ToFlip triangles, then its ToReverse triangles, in
 * place (swapping two ids each; a triangle in both ends as given), so that
 * the inconsistent components are oriented alike and the inward components
 * that lie in no other face outward.
 */
void Reverse(std::vector<vtkIdType>& triangles, const Report& report);

/**
 * Only the open and non-manifold edges (what parity needs): the edge pass of
 * Analyze() without components.
 */
EdgeCounts CountEdges(const std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>* canonical, vtkIdType numPoints);

/**
 * The open and non-manifold edges as the filters count them: by point ids,
 * or, when those leave some edge open or non-manifold, by the ids welded by
 * coordinates (Welded; empty when the ids sufficed).
 */
struct EdgeSurvey
{
  EdgeCounts Edges;
  std::vector<vtkIdType> Welded;
};
EdgeSurvey SurveyEdges(vtkPoints* points, const std::vector<vtkIdType>& triangles);

/**
 * Each triangle's connected component (triangles sharing a point, ids
 * through `canonical` when given; a degenerate triangle too), numbered from 0
 * in order of first triangle: label volumes by component.
 */
std::vector<vtkIdType> TriangleComponents(const std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>* canonical, vtkIdType numPoints);

/**
 * Point ids welded by exact coordinates: canonical[i] is the smallest id of
 * the points equal to point i.
 */
std::vector<vtkIdType> WeldedIds(vtkPoints* points);
}

#endif
// VTK-HeaderTest-Exclude: vtkSlicemapComponents.h
