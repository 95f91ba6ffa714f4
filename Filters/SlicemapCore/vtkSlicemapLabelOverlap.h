// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkSlicemapLabelOverlap.h
 * @brief   Private: the labels' own solids combined into one label volume by
 *          an overlap policy, with the voxels more than one label claims.
 *
 * Each label's solid is a block of the grid (its packed planes, layout
 * grid.SubGrid(extent)); the policy becomes an order in which the solids are
 * painted, each over the ones before it, so the last painted wins a voxel.
 */
#ifndef vtkSlicemapLabelOverlap_h
#define vtkSlicemapLabelOverlap_h

#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkType.h"         // for vtkIdType

#include <cstdint> // for uint32_t
#include <vector>  // for std::vector

class vtkDataArray;
class vtkSlicemapGrid;

namespace vtkSlicemapLabelOverlap
{
/// One label's solid: a block of the grid (empty when min > max) and its voxels.
struct Solid
{
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
  std::vector<uint32_t> Planes;
  vtkIdType Count = 0;
};

/**
 * The order to paint the labels in (indices into `ids`, ascending ids) so that
 * the policy's winner is painted last: OVERLAP_LAST ascending, OVERLAP_FIRST
 * descending, OVERLAP_SMALLEST by decreasing Count (equal counts ascending),
 * OVERLAP_PRIORITY the labels not in `priority` ascending, then the listed
 * ones from the last listed to the first.
 */
std::vector<size_t> PaintOrder(int policy, const std::vector<vtkIdType>& ids,
  const std::vector<Solid>& solids, const std::vector<vtkIdType>& priority);

/// The flag of `owner` (see Paint) on a voxel more than one label claims.
constexpr uint32_t CONTESTED = 0x80000000u;

/**
 * Paint the solids in `order` over the voxels of `extent` (x fastest):
 * owner[i] & ~CONTESTED is 1 + the index of the label that wins voxel i, 0
 * where none claims it; CONTESTED is set where more than one label does.
 */
void Paint(const vtkSlicemapGrid& grid, const int extent[6], const std::vector<Solid>& solids,
  const std::vector<size_t>& order, std::vector<uint32_t>& owner);

/**
 * From `owner`, in one pass: `labels` ("Labels": ids[label - 1], 0 for none, in
 * the smallest unsigned type that holds the largest id: unsigned char, short
 * or int), the union into `occupied` (0/1, one a voxel), the voxels each label
 * won (counts[1 + index]; counts[0] the empty ones); returns the contested voxels.
 */
vtkIdType Resolve(const std::vector<uint32_t>& owner, const std::vector<vtkIdType>& ids,
  unsigned char* occupied, std::vector<vtkIdType>& counts, vtkSmartPointer<vtkDataArray>& labels);
}

#endif
// VTK-HeaderTest-Exclude: vtkSlicemapLabelOverlap.h
