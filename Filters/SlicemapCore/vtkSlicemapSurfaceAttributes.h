// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapSurfaceAttributes
 * @brief   Point and cell data of a triangulated surface carried into the
 *          voxels of its conservative shell (private to FiltersSlicemapCore).
 *
 * A voxel is on the shell iff some triangle touches its closed box (the faces
 * Bounds + k * Spacing, as the exact backend's conservative mode places them):
 * the separating axis test (Akenine-Möller 2001: the box normals, by visiting
 * only the boxes that meet the triangle's bounding box, then the triangle's
 * normal and the nine edge-by-axis cross products) in double, with
 * closed comparisons, so touching counts; it is complete for degenerate
 * triangles too (a segment's or a point's axes are among those). Each
 * comparison keeps a margin of 1e-12 of the magnitudes involved, far above its
 * rounding error: no voxel of the exact shell is missed, and the only extra
 * ones are near-ties, boxes a triangle misses by less than that (the default
 * BoundsPadding puts the mesh's extreme vertices within rounding of a face,
 * where the exact backend decides by exact predicates). Each touching
 * triangle gives the voxel a value per array: its cell's tuple (cell data), or
 * the barycentric interpolation of its corners' tuples at its closest point to
 * the voxel centre (point data); the values are reduced per component by mean,
 * max, min or area (the mean weighted by the area of the triangle inside the
 * closed box; a voxel whose triangles all meet it in zero area, at an edge or a
 * corner, takes their plain mean).
 *
 * The work is a walk over the voxels of each triangle's bounding box, in slabs
 * of the output's z slices processed in parallel: each slab accumulates its own
 * triangles (those reaching its slices, in the order of their first row, then
 * of their ids) into float accumulators of its voxels, then writes the voxels
 * they touched (the others keep the fill value), so the result does not depend
 * on the number of threads.
 */
#ifndef vtkSlicemapSurfaceAttributes_h
#define vtkSlicemapSurfaceAttributes_h

#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkType.h"         // for vtkIdType

#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataArray;
class vtkPoints;
class vtkPolyData;
class vtkSlicemapGrid;

class vtkSlicemapSurfaceAttributes
{
public:
  /// The reductions, as vtkSlicemapVoxelizerBase::ATTRIBUTE_* number them.
  enum Reduction
  {
    MEAN = 0,
    MAX = 1,
    MIN = 2,
    AREA = 3
  };

  /**
   * The arrays of `input` named `names` (point data first, then cell data).
   * False, with `error` saying why, when one is missing (naming the point and
   * cell arrays there are), is not numeric (a vtkStringArray), has fewer
   * tuples than points or cells, or is named like the output's "Occupancy".
   */
  bool SetArrays(vtkPolyData* input, const std::vector<std::string>& names, std::string& error);

  /// Bytes a voxel of the output arrays takes (after SetArrays).
  double BytesPerVoxel() const;

  /**
   * The surface: `triangles` (3 point ids each, into `points`, whose first
   * points are the input's) and, for cell data, each triangle's cell of the
   * input: `cells[t]`, or `firstCell + t` when `cells` is null. Reads the
   * arrays' values (after SetArrays).
   */
  void SetTriangles(vtkPoints* points, const vtkIdType* triangles, vtkIdType numberOfTriangles,
    const vtkIdType* cells, vtkIdType firstCell);

  /**
   * One array per name, over the voxels of `extent` (x fastest), named and
   * sized as the input's: unsigned char for unsigned char colours (3 or 4
   * components; rounded and clamped, the fill value too), float otherwise;
   * `fill` off the shell.
   */
  std::vector<vtkSmartPointer<vtkDataArray>> Compute(
    const vtkSlicemapGrid& grid, const int extent[6], int reduction, double fill) const;

private:
  struct Source
  {
    std::string Name;
    bool OnCells;
    bool Colour;
    int Components;
    vtkSmartPointer<vtkDataArray> Data;
    std::vector<float> Values; // Data's tuples (SetTriangles), components fastest
  };
  class Walk;

  std::vector<Source> Sources;
  std::vector<double> Points; // x, y, z a point
  const vtkIdType* Triangles = nullptr;
  vtkIdType NumberOfTriangles = 0;
  const vtkIdType* Cells = nullptr;
  vtkIdType FirstCell = 0;
};

#endif
