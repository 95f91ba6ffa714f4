// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkSlicemapLabelOverlap.h
 * @brief   Private: the labels' own solids combined into one label volume by
 *          an overlap policy, with the voxels more than one label claims.
 *
 * Each label's solid is a block of the grid (its packed planes, layout
 * grid.SubGrid(extent)); the policy becomes an order in which the solids are
 * painted, each over the ones before it, so the last painted wins a voxel. The
 * ids are painted into the output's own array, one pass over the part of
 * each solid's block within the extent (its bits read in place), counting
 * as it goes; Paint over slabs of the extent gives the whole's slab by slab.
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

/**
 * The VTK type of "Labels" whose largest id is `largest`: VTK_UNSIGNED_CHAR
 * up to 255, VTK_UNSIGNED_SHORT to 65535, else VTK_UNSIGNED_INT.
 */
int LabelType(vtkIdType largest);

/**
 * Paint the solids in `order` over the voxels of `extent` (x fastest), each
 * over those before it: `labels` ("Labels": the winner's id, 0 where none
 * claims a voxel, in the smallest unsigned type that holds the largest id:
 * unsigned char, short or int), `claims` (one byte a voxel: 0, 1, or 2 where
 * more than one label claims it), counts[1 + index] the voxels each label won
 * (counts[0] the empty ones). Returns the voxels claimed more than once.
 * A `labels` given is refilled when its type and size fit and nothing else
 * holds it (the previous update's: its pages are in memory already).
 */
vtkIdType Paint(const vtkSlicemapGrid& grid, const int extent[6], const std::vector<Solid>& solids,
  const std::vector<size_t>& order, const std::vector<vtkIdType>& ids, unsigned char* claims,
  std::vector<vtkIdType>& counts, vtkSmartPointer<vtkDataArray>& labels);
}

#endif
// VTK-HeaderTest-Exclude: vtkSlicemapLabelOverlap.h
