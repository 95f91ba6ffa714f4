// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkSlicemapOpenVDBGrids.h
 * @brief   The one place that sees OpenVDB: conversions between vtkImageData
 *          point scalars and sparse OpenVDB grids (private to IOSlicemapOpenVDB).
 *
 * Index coordinate (i, j, k) of the grid is structured point (i, j, k) of the
 * image (its extent indices), and the grid's linear transform maps it to the
 * point's world position: origin + direction * (index * spacing). For an
 * axis-aligned image (identity direction, what the voxelizers produce) the
 * transform is a ScaleTranslateMap whose scale is the spacing and whose
 * translation is the origin, so both come back bit for bit.
 *
 * A voxel is active iff its value is not 0. Grids carry metadata
 * "slicemap_extent_min", "slicemap_extent_max" (the image extent, so that an
 * empty border survives) and "slicemap_vtk_scalar_type" (the VTK type of the
 * written array, restored on reading); a label grid also carries the label
 * table as the JSON string "slicemap_labels".
 */
#ifndef vtkSlicemapOpenVDBGrids_h
#define vtkSlicemapOpenVDBGrids_h

#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkType.h"         // for vtkIdType

#include <memory> // for std::shared_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataArray;
class vtkFieldData;
class vtkImageData;
class vtkSlicemapTileSink;

namespace vtkSlicemapOpenVDBGrids
{
enum GridKind
{
  BOOL_GRID = 0,  ///< openvdb::BoolGrid, value true where active
  FOG_GRID = 1,   ///< openvdb::FloatGrid of class fog volume, the value itself where active
  LABEL_GRID = 2, ///< openvdb::Int32Grid, the (integer) value itself where active
  LEVEL_SET = 3   ///< openvdb::FloatGrid of class level set: a narrow band of distances
};

/**
 * Write `scalars` (one component, one value a point of `image`) as one grid
 * named `gridName` into a new file; `labelTable`, when not empty, becomes the
 * grid's "slicemap_labels" metadata. A LABEL_GRID takes integer scalars in
 * [0, 2^31). A LEVEL_SET takes signed distances (float or double, negative
 * inside): its background is the largest |value| (the clamp
 * of a narrow band), the voxels nearer than that are active, the others
 * inactive at -background inside and +background outside (as OpenVDB's
 * signedFloodFill sets them). Returns false with `error` set.
 */
bool Write(const std::string& fileName, vtkImageData* image, vtkDataArray* scalars,
  const std::string& gridName, int kind, const std::string& labelTable, vtkIdType& activeVoxels,
  std::string& error);

/**
 * A sink that builds a grid of `kind` from a voxelizer's packed slicemap
 * tiles (see vtkSlicemapTileSink), never holding the dense volume: each 8^3
 * block of set bits becomes a leaf whose value mask is filled a byte of
 * slices at a time, a block wholly set an active tile, and blocks of 128^3
 * wholly set a tile of a level-2 node. A LABEL_GRID sink takes a label
 * volume's slabs instead (AcceptsLabels()), each copied into the grid as
 * Write() copies a dense one. A LEVEL_SET sink, and a FOG_GRID sink given
 * `valuesName` (the voxelizer's VolumeFraction, say), take that array's values
 * box by box (vtkSlicemapTileSink::ValuesName; SignedDistance for a level
 * set) and keep the voxels Write() keeps of a dense array.
 */
std::unique_ptr<vtkSlicemapTileSink> NewTileGrid(int kind, const std::string& valuesName = "");

/**
 * Write the grid a NewTileGrid() sink built (every tile added) as `gridName`
 * into a new file, with the same transform and metadata as Write() gives the
 * grid's image (`labelTable` as in Write(), for a LABEL_GRID sink). Returns
 * false with `error` set.
 */
bool WriteTileGrid(vtkSlicemapTileSink* sink, const std::string& fileName,
  const std::string& gridName, const std::string& labelTable, vtkIdType& activeVoxels,
  std::string& error);

/**
 * The label table in `fields` (a label volume's field data: LabelIds,
 * LabelNames, LabelVoxelCounts, LabelVolumes, ContestedVoxels) as the JSON a
 * label grid's "slicemap_labels" holds: {"labels": [{"id", "name", "voxels",
 * "volume"}, ...], "contested_voxels": N}; empty without LabelIds.
 */
std::string LabelTableJSON(vtkFieldData* fields);

/**
 * That JSON back into `fields` as those arrays (the columns it has). False
 * with `error` set when it is not such a table.
 */
bool AddLabelTable(const std::string& json, vtkFieldData* fields, std::string& error);

/**
 * A grid read from a file, described as a vtkImageData.
 */
struct Volume
{
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::string Name;                   ///< the grid's name, used as the array name
  std::string GridType;               ///< OpenVDB's value type name ("bool", "float", ...)
  int ScalarType = 0;                 ///< VTK type of the array to produce
  bool WrittenBySlicemap = false;     ///< the grid carries Slicemap's metadata
  std::string LabelTable;             ///< its "slicemap_labels" metadata (JSON), or empty
  vtkIdType ActiveVoxels = 0;         ///< active voxels (tiles counted voxel by voxel)
  std::vector<std::string> GridNames; ///< every grid in the file
  std::shared_ptr<void> Grid;         ///< the loaded openvdb::GridBase
};

/**
 * Load grid `gridName` of a file (the first one when empty) and describe it.
 * Supported value types: bool, float, double, int32, int64. Returns false
 * with `error` set.
 */
bool Read(
  const std::string& fileName, const std::string& gridName, Volume& volume, std::string& error);

/**
 * The values of the loaded grid over the extent, x fastest, as a new array
 * of volume.ScalarType named after the grid; null with `error` set.
 */
vtkSmartPointer<vtkDataArray> Values(const Volume& volume, std::string& error);
}

#endif
// VTK-HeaderTest-Exclude: vtkSlicemapOpenVDBGrids.h
