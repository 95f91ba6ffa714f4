// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapOpenVDBWriter
 * @brief   Write a volume's point scalars as a sparse OpenVDB grid (.vdb).
 *
 * Input: vtkImageData with one-component point scalars (by default the
 * active scalars, such as the voxelizers' "Occupancy"; another array through
 * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
 * name)). A voxel is active in the grid iff its value is not 0; the
 * background is 0. The grid is either
 * - a BoolGrid (default): true where active, one bit a voxel, or
 * - a fog FloatGrid: the value itself (1.0 for occupancy) where active,
 *   grid class "fog volume", as renderers such as Blender and Houdini expect,
 *   or
 * - a label grid: an Int32Grid of the (integer, non-negative) values, named
 *   "labels" unless GridName says otherwise, with LabelTable (the label
 *   table as JSON) as its string metadata "slicemap_labels". From a
 *   voxelizer with a LabelSource it is built slab by slab from the labels
 *   (vtkSlicemapTileSink::AddLabels), never the dense volume, or
 * - a level set: a FloatGrid of class level set of signed distances (see
 *   SetGridType), the narrow band active, as OpenVDB's tools expect.
 *
 * The grid's transform carries the image's geometry: index (i, j, k) (the
 * image's structured point, extent indices) maps to origin + direction *
 * (index * spacing), the world position of that point, i.e. of the voxel
 * center. For axis-aligned images it is a ScaleTranslateMap (scale =
 * spacing, translation = origin), stored bit for bit. The image extent and
 * the VTK array type are stored as grid metadata, so that
 * vtkSlicemapOpenVDBReader gives back the same vtkImageData exactly, empty
 * border included.
 *
 * Fed by a voxelizer (the input connection is output 0 or 1 of a
 * vtkSlicemapVoxelizerBase on the uniform grid) and with StreamFromVoxelizer
 * on (the default), Write() does not ask for the dense volume: it sets
 * itself up as the voxelizer's tile sink (vtkSlicemapVoxelizerBase::SetTileSink)
 * and updates it, so the grid is built tile by tile from the packed slicemap
 * words (8^3 leaves filled a byte of slices at a time, wholly set 8^3 blocks
 * as active tiles, wholly set 128^3 blocks as internal-node tiles); with the
 * GPU filter on one axis and the exact backend (without FuseAxes) only a
 * tile's words (TileMemoryLimit) are held. A label grid from a voxelizer
 * with a LabelSource is built the same way from slabs of labels (at most
 * TileMemoryLimit MiB of labels and claims at once, besides the labels'
 * packed solids); a label grid from a voxelizer without labels, or a bool
 * or fog grid from one with labels, writes its dense output instead. The
 * file has the same voxels, transform and metadata as a write of the
 * voxelizer's dense output. The voxelizer's outputs then hold no
 * scalars; it is marked modified, so its next update computes them again.
 *
 * Errors (no input, no or multi-component scalars, zero or non-finite
 * spacing, an unwritable file) are reported with vtkErrorMacro; Write()
 * then returns 0.
 *
 * @sa vtkSlicemapOpenVDBReader vtkSlicemapVoxelizer
 */
#ifndef vtkSlicemapOpenVDBWriter_h
#define vtkSlicemapOpenVDBWriter_h

#include "vtkIOSlicemapOpenVDBModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkImageData;
class vtkSlicemapVoxelizerBase;

class VTKIOSLICEMAPOPENVDB_EXPORT vtkSlicemapOpenVDBWriter : public vtkWriter
{
public:
  static vtkSlicemapOpenVDBWriter* New();
  vtkTypeMacro(vtkSlicemapOpenVDBWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum GridTypes
  {
    BOOL_GRID = 0,
    FOG_GRID = 1,
    LABEL_GRID = 2,
    LEVEL_SET_GRID = 3
  };

  ///@{
  /**
   * The file to write (conventionally ending in .vdb). Required.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * BoolGrid (default), fog FloatGrid, label Int32Grid or level set (a
   * FloatGrid of class level set from signed distances: the array to
   * process when it is float or double, else the point array
   * "SignedDistance", as a voxelizer's GenerateSignedDistance makes it;
   * background the largest |distance|, the band's clamp; the nearer voxels
   * active, the others inactive at -background inside and +background
   * outside; a warning when the voxels are not cubes, which OpenVDB's
   * level-set filters need). Fed by a voxelizer that generates
   * SignedDistance, it is built tile by tile from the distances of each
   * tile's columns; a fog grid of the array to process VolumeFraction, from a
   * voxelizer that generates it, likewise.
   */
  vtkSetClampMacro(GridType, int, BOOL_GRID, LEVEL_SET_GRID);
  vtkGetMacro(GridType, int);
  void SetGridTypeToBool() { this->SetGridType(BOOL_GRID); }
  void SetGridTypeToFog() { this->SetGridType(FOG_GRID); }
  void SetGridTypeToLabels() { this->SetGridType(LABEL_GRID); }
  void SetGridTypeToLevelSet() { this->SetGridType(LEVEL_SET_GRID); }
  ///@}

  ///@{
  /**
   * The label grid's "slicemap_labels" metadata: a JSON string (default:
   * none, meaning the label table in the written image's field data, as a
   * voxelizer with a LabelSource makes it: {"labels": [{"id", "name",
   * "voxels", "volume"}, ...], "contested_voxels": N}; no metadata without
   * one). Used with LABEL_GRID only.
   */
  vtkSetStringMacro(LabelTable);
  vtkGetStringMacro(LabelTable);
  ///@}

  ///@{
  /**
   * The grid's name (default: none, meaning "labels" for a label grid, else
   * the array's name, or "density" for a fog grid of an unnamed array,
   * "occupancy" for a bool one).
   */
  vtkSetStringMacro(GridName);
  vtkGetStringMacro(GridName);
  ///@}

  ///@{
  /**
   * Build the grid from the voxelizer's tiles when the input comes from one
   * (default on; see the class description). Off: write its dense output.
   */
  vtkSetMacro(StreamFromVoxelizer, vtkTypeBool);
  vtkGetMacro(StreamFromVoxelizer, vtkTypeBool);
  vtkBooleanMacro(StreamFromVoxelizer, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Most MiB of packed words in one tile when streaming from a voxelizer
   * (default 512: a 4096^3 grid's 4096^2 columns in 16 tiles; >= 1).
   */
  vtkSetClampMacro(TileMemoryLimit, int, 1, VTK_INT_MAX);
  vtkGetMacro(TileMemoryLimit, int);
  ///@}

  /**
   * Write the file; from the voxelizer's tiles when StreamFromVoxelizer
   * applies, else the input's scalars. 1 on success; 0 when nothing was
   * written (an input that failed to update included).
   */
  int Write() override;

  /**
   * Active voxels of the last written grid.
   */
  vtkGetMacro(NumberOfActiveVoxels, vtkIdType);

  vtkImageData* GetInput();

protected:
  vtkSlicemapOpenVDBWriter();
  ~vtkSlicemapOpenVDBWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  // The voxelizer the input comes from when its tiles are to be written, or null.
  vtkSlicemapVoxelizerBase* GetTileSource();
  // The voxelizer's array a tile path writes instead of bits: SignedDistance
  // for a level set, VolumeFraction for a fog grid of it; empty for bits.
  std::string TileValuesName();
  // A warning when a level set's voxels are not cubes (`spacing`).
  void WarnIfNotUniform(const double spacing[3]);
  int WriteTiles(vtkSlicemapVoxelizerBase* voxelizer);
  std::string ResolveGridName(const char* arrayName) const;
  std::string ResolveLabelTable(vtkImageData* image) const;

  char* FileName = nullptr;
  char* GridName = nullptr;
  char* LabelTable = nullptr;
  int GridType = BOOL_GRID;
  vtkTypeBool StreamFromVoxelizer = 1;
  int TileMemoryLimit = 512;
  vtkIdType NumberOfActiveVoxels = 0;
  bool Written = false; // WriteData's file, for Write()

private:
  vtkSlicemapOpenVDBWriter(const vtkSlicemapOpenVDBWriter&) = delete;
  void operator=(const vtkSlicemapOpenVDBWriter&) = delete;
};

#endif
