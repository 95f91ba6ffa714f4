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
 *   grid class "fog volume", as renderers such as Blender and Houdini expect.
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

class vtkImageData;

class VTKIOSLICEMAPOPENVDB_EXPORT vtkSlicemapOpenVDBWriter : public vtkWriter
{
public:
  static vtkSlicemapOpenVDBWriter* New();
  vtkTypeMacro(vtkSlicemapOpenVDBWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum GridTypes
  {
    BOOL_GRID = 0,
    FOG_GRID = 1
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
   * BoolGrid (default) or fog FloatGrid.
   */
  vtkSetClampMacro(GridType, int, BOOL_GRID, FOG_GRID);
  vtkGetMacro(GridType, int);
  void SetGridTypeToBool() { this->SetGridType(BOOL_GRID); }
  void SetGridTypeToFog() { this->SetGridType(FOG_GRID); }
  ///@}

  ///@{
  /**
   * The grid's name (default: none, meaning the array's name, or "density"
   * for a fog grid of an unnamed array, "occupancy" for a bool one).
   */
  vtkSetStringMacro(GridName);
  vtkGetStringMacro(GridName);
  ///@}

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

  char* FileName = nullptr;
  char* GridName = nullptr;
  int GridType = BOOL_GRID;
  vtkIdType NumberOfActiveVoxels = 0;

private:
  vtkSlicemapOpenVDBWriter(const vtkSlicemapOpenVDBWriter&) = delete;
  void operator=(const vtkSlicemapOpenVDBWriter&) = delete;
};

#endif
