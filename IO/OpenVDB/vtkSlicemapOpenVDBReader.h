// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapOpenVDBReader
 * @brief   Read a grid of an OpenVDB file (.vdb) into a vtkImageData.
 *
 * The output's points are the grid's voxels (index (i, j, k) is structured
 * point (i, j, k)) with the grid's values as point scalars named after the
 * grid; origin, spacing and direction come from the grid's linear transform
 * (exact for scale-and-translate maps). For a file written by
 * vtkSlicemapOpenVDBWriter the extent and array type are restored from its
 * metadata: the same vtkImageData comes back, bit for bit. For other files
 * the extent is the active voxels' bounding box and the array type follows
 * the grid's (bool as unsigned char 0/1, float, double, int32 as int, int64
 * as long long); inactive voxels read as the background value. A label grid
 * with a label table ("slicemap_labels") reads as the voxelizer's label
 * volume: scalars named "Labels" and the table in field data (LabelIds,
 * LabelNames, LabelVoxelCounts, LabelVolumes, ContestedVoxels).
 *
 * Errors (missing or non-OpenVDB file, no such grid, unsupported value type,
 * a non-linear transform, an empty grid without a stored extent, a label
 * table that is not one) are reported
 * with vtkErrorMacro and leave the output empty.
 *
 * @sa vtkSlicemapOpenVDBWriter
 */
#ifndef vtkSlicemapOpenVDBReader_h
#define vtkSlicemapOpenVDBReader_h

#include "vtkIOSlicemapOpenVDBModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class VTKIOSLICEMAPOPENVDB_EXPORT vtkSlicemapOpenVDBReader : public vtkImageAlgorithm
{
public:
  static vtkSlicemapOpenVDBReader* New();
  vtkTypeMacro(vtkSlicemapOpenVDBReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to read. Required.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The grid to read (default: none, meaning the file's first grid).
   */
  vtkSetStringMacro(GridName);
  vtkGetStringMacro(GridName);
  ///@}

  ///@{
  /**
   * After an update: the grids of the file, the value type of the grid read
   * ("bool", "float", ...), its active voxels, and whether it was written by
   * vtkSlicemapOpenVDBWriter.
   */
  int GetNumberOfGrids();
  const char* GetGridNameOf(int i);
  const char* GetGridValueType();
  vtkIdType GetNumberOfActiveVoxels();
  bool GetWrittenBySlicemap();
  ///@}

  /**
   * After an update: the grid's label table, the JSON string a label grid of
   * vtkSlicemapOpenVDBWriter carries as "slicemap_labels" ("" when none).
   */
  const char* GetLabelTable();

protected:
  vtkSlicemapOpenVDBReader();
  ~vtkSlicemapOpenVDBReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  char* GridName = nullptr;

private:
  vtkSlicemapOpenVDBReader(const vtkSlicemapOpenVDBReader&) = delete;
  void operator=(const vtkSlicemapOpenVDBReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
