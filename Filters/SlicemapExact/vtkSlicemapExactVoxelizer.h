// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapExactVoxelizer
 * @brief   Exact CPU voxelizer with the slicemap semantics (CGAL predicates).
 *
 * The reference voxelizer of Slicemap: the same grid, options and output as
 * vtkSlicemapVoxelizer (see vtkSlicemapVoxelizerBase and vtkSlicemapGrid),
 * computed on the CPU with CGAL's exact predicates, exact for the double
 * values of the grid. It is vtkSlicemapVoxelizerBase over a
 * vtkSlicemapExactBackend of its own (GetExactBackend()): that class
 * describes the method, its tie rule, cost and stages; the backend's options
 * are forwarded here.
 *
 * @warning Solid results on open or self-intersecting meshes are undefined.
 * Side_of_triangle_mesh expects a closed mesh; a warning is given when the
 * input is not closed.
 *
 * @sa vtkSlicemapExactBackend vtkSlicemapVoxelizerBase vtkSlicemapVoxelizer vtkSlicemapGrid
 */
#ifndef vtkSlicemapExactVoxelizer_h
#define vtkSlicemapExactVoxelizer_h

#include "vtkFiltersSlicemapExactModule.h" // for export macro
#include "vtkSlicemapBackend.h"            // for vtkSlicemapForwardBooleanMacro
#include "vtkSlicemapVoxelizerBase.h"
#include "vtkSmartPointer.h" // for ivars

class vtkSlicemapExactBackend;

class VTKFILTERSSLICEMAPEXACT_EXPORT vtkSlicemapExactVoxelizer : public vtkSlicemapVoxelizerBase
{
public:
  static vtkSlicemapExactVoxelizer* New();
  vtkTypeMacro(vtkSlicemapExactVoxelizer, vtkSlicemapVoxelizerBase);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * In solid mode, classify each voxel center with CGAL::Side_of_triangle_mesh
   * (ON_BOUNDARY counts as inside) instead of crossing parity (default off).
   * For validation on small grids; ignored, with a warning, in surface mode.
   * (The backend's, see vtkSlicemapExactBackend.)
   */
  vtkSlicemapForwardBooleanMacro(UseSideOfTriangleMesh);
  ///@}

  ///@{
  /**
   * In conservative mode, test each triangle against each box in double with a
   * proven error margin first, and with CGAL's exact predicates only where the
   * result is within the margin (default on). Off: CGAL for every box, the
   * slower path kept as the check of the filter (same voxels either way).
   * (The backend's.)
   */
  vtkSlicemapForwardBooleanMacro(UseConservativeFilter);
  ///@}

  /**
   * Columns that the last solid parity run found crossed an odd number of
   * times in all, or with FillRule NonZero whose signed crossings do not sum
   * to 0 (see vtkSlicemapExactBackend::GetNumberOfOddColumns()); -1 when not
   * computed.
   */
  vtkIdType GetNumberOfOddColumns();

  /**
   * The backend this filter made and runs.
   */
  vtkSlicemapExactBackend* GetExactBackend();

protected:
  vtkSlicemapExactVoxelizer();
  ~vtkSlicemapExactVoxelizer() override;

  vtkSmartPointer<vtkSlicemapExactBackend> ExactBackend;

private:
  vtkSlicemapExactVoxelizer(const vtkSlicemapExactVoxelizer&) = delete;
  void operator=(const vtkSlicemapExactVoxelizer&) = delete;
};

#endif
