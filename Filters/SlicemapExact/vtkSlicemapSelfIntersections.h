// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapSelfIntersections
 * @brief   Counts the pairs of triangles of a mesh that intersect (CGAL).
 *
 * CountPairs() triangulates the polygons and strips of a vtkPolyData (a mesh
 * of triangles only is taken as it is, not triangulated again), merges
 * points with equal coordinates, drops degenerate triangles
 * (CGAL::Polygon_mesh_processing::repair_polygon_soup), builds a surface mesh
 * from the soup and returns the number of face pairs that
 * CGAL::Polygon_mesh_processing::self_intersections reports: pairs that
 * intersect other than along the edge or vertex they share, decided with
 * exact predicates. Overlapping closed parts of one file (not booleaned)
 * intersect where their surfaces cross; a clean closed mesh gives 0.
 *
 * Parity leaves the overlaps of such parts empty; the nonzero fill rule
 * fills them (see vtkSlicemapVoxelizerBase::FillRule). The command line
 * reports the count in --stats and warns when it is not 0.
 *
 * Cost: a box-intersection pass over the triangles' bounding boxes, then an
 * exact test per candidate pair: about a second per million triangles.
 *
 * @sa vtkSlicemapVoxelizerBase vtkSlicemapExactVoxelizer
 */
#ifndef vtkSlicemapSelfIntersections_h
#define vtkSlicemapSelfIntersections_h

#include "vtkFiltersSlicemapExactModule.h" // for export macro
#include "vtkObject.h"

class vtkPolyData;

class VTKFILTERSSLICEMAPEXACT_EXPORT vtkSlicemapSelfIntersections : public vtkObject
{
public:
  static vtkSlicemapSelfIntersections* New();
  vtkTypeMacro(vtkSlicemapSelfIntersections, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The number of intersecting triangle pairs of `mesh`; 0 for none or an
   * empty mesh, -1 when `mesh` is null or refers to missing points.
   */
  static vtkIdType CountPairs(vtkPolyData* mesh);

protected:
  vtkSlicemapSelfIntersections() = default;
  ~vtkSlicemapSelfIntersections() override = default;

private:
  vtkSlicemapSelfIntersections(const vtkSlicemapSelfIntersections&) = delete;
  void operator=(const vtkSlicemapSelfIntersections&) = delete;
};

#endif
