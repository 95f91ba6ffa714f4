/**
 * @class   vtkSlicemapVoxelizerBase
 * @brief   Options, grid and output shared by the GPU and the exact voxelizers.
 *
 * Input: vtkPolyData. Polygons and triangle strips are triangulated; lines
 * and vertices are ignored with a warning. Output 0: vtkImageData whose points
 * are the voxel centers of the grid (see vtkSlicemapGrid), with unsigned char
 * point scalars "Occupancy" (0/1). Output 1, when GeneratePackedSlicemap is on:
 * the packed slicemap itself, one bit a voxel, as a vtkImageData of
 * (nu, nv, words) with unsigned int scalars "Slicemap" (layout in
 * vtkSlicemapGrid) and field data "SlicingAxis".
 *
 * - Surface: a voxel is set iff the surface crosses its column (the line
 *   through its center along the slicing axis) within the voxel's slice,
 *   [lower face, upper face).
 * - Solid: a voxel is set iff its center is inside by crossing parity along its
 *   column (CGAL's Side_of_triangle_mesh for closed meshes).
 *
 * Bounds default to the input's bounds grown by one voxel on every side, so
 * nothing touches the border; user bounds clip what lies outside. All grid
 * arithmetic is done in double. Bad input (NaN or infinite coordinates,
 * non-positive dims, a grid larger than this machine's memory) is refused with
 * an error before anything is allocated; empty input gives an empty volume
 * and a warning.
 *
 * Subclasses implement ComputeSlicemap().
 *
 * @sa vtkSlicemapVoxelizer vtkSlicemapExactVoxelizer vtkVoxelModeller
 */
#ifndef vtkSlicemapVoxelizerBase_h
#define vtkSlicemapVoxelizerBase_h

#include "vtkFiltersSlicemapModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <cstdint> // for uint32_t
#include <string>  // for std::string
#include <utility> // for std::pair
#include <vector>  // for std::vector

class vtkPoints;
class vtkPolyData;
class vtkSlicemapGrid;

class VTKFILTERSSLICEMAP_EXPORT vtkSlicemapVoxelizerBase : public vtkImageAlgorithm
{
public:
  vtkTypeMacro(vtkSlicemapVoxelizerBase, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    SURFACE = 0,
    SOLID = 1
  };

  ///@{
  /**
   * Voxels along x, y and z (default 128 each). Each must be positive.
   */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /**
   * Grid bounds (xmin, xmax, ymin, ymax, zmin, zmax). When min >= max on every
   * axis (the default) the input's bounds are used, grown by one voxel on each
   * side; on an axis where the input is flat its extent is taken from the
   * largest voxel size of the other axes. min >= max on some axes but not all
   * is an error. Bounds that miss the input give an empty volume and a warning.
   */
  vtkSetVector6Macro(ModelBounds, double);
  vtkGetVector6Macro(ModelBounds, double);
  ///@}

  ///@{
  /**
   * Surface (OR of crossings, default) or Solid (parity, for closed meshes).
   */
  vtkSetClampMacro(Mode, int, SURFACE, SOLID);
  vtkGetMacro(Mode, int);
  void SetModeToSurface() { this->SetMode(SURFACE); }
  void SetModeToSolid() { this->SetMode(SOLID); }
  const char* GetModeAsString();
  ///@}

  ///@{
  /**
   * Slicing (column) axis: 0 x, 1 y, 2 z (default).
   */
  vtkSetClampMacro(SlicingAxis, int, 0, 2);
  vtkGetMacro(SlicingAxis, int);
  void SetSlicingAxisToX() { this->SetSlicingAxis(0); }
  void SetSlicingAxisToY() { this->SetSlicingAxis(1); }
  void SetSlicingAxisToZ() { this->SetSlicingAxis(2); }
  ///@}

  ///@{
  /**
   * Produce the unsigned char "Occupancy" volume on output 0 (default on).
   * Turn off when only the packed slicemap (output 1) is wanted.
   */
  vtkSetMacro(GenerateOccupancy, vtkTypeBool);
  vtkGetMacro(GenerateOccupancy, vtkTypeBool);
  vtkBooleanMacro(GenerateOccupancy, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Produce the packed slicemap on output 1 (default off).
   */
  vtkSetMacro(GeneratePackedSlicemap, vtkTypeBool);
  vtkGetMacro(GeneratePackedSlicemap, vtkTypeBool);
  vtkBooleanMacro(GeneratePackedSlicemap, vtkTypeBool);
  ///@}

  /**
   * The packed slicemap (output 1).
   */
  vtkImageData* GetPackedOutput();

  ///@{
  /**
   * Seconds spent in each stage of the last update, in order. Every backend
   * reports "voxelize": everything from the input polydata to the finished
   * output, context creation excluded; the others are backend stages
   * (for the GPU: context, upload, render, readback, unpack).
   */
  int GetNumberOfStages() { return static_cast<int>(this->Stages.size()); }
  const char* GetStageName(int i);
  double GetStageSeconds(int i);
  double GetStageSeconds(const char* name);
  ///@}

  ///@{
  /**
   * Triangles voxelized, and voxels set, by the last update.
   */
  vtkGetMacro(NumberOfTriangles, vtkIdType);
  vtkGetMacro(NumberOfOccupiedVoxels, vtkIdType);
  ///@}

  /**
   * The grid of the last update (bounds resolved).
   */
  void GetGridBounds(double bounds[6]);

protected:
  vtkSlicemapVoxelizerBase();
  ~vtkSlicemapVoxelizerBase() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * Fill `planes` (grid.NumberOfPlaneWords() words, zeroed) with the packed
   * slicemap of the triangles (3 point ids each) on `grid`, in Mode. Return
   * false after reporting an error. Stage times go through AddStage().
   */
  virtual bool ComputeSlicemap(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, uint32_t* planes) = 0;

  /**
   * Seconds excluded from "voxelize" (creating a GL context, for instance).
   */
  void AddStage(const char* name, double seconds, bool excludeFromTotal = false);

  /**
   * Resolve the grid for this input; false (with `error` set) when it is unusable.
   */
  bool ResolveGrid(vtkPolyData* input, vtkSlicemapGrid& grid, std::string& error);

  int Dimensions[3];
  double ModelBounds[6];
  int Mode;
  int SlicingAxis;
  vtkTypeBool GenerateOccupancy;
  vtkTypeBool GeneratePackedSlicemap;
  vtkIdType NumberOfTriangles = 0;
  vtkIdType NumberOfOccupiedVoxels = 0;
  double GridBounds[6] = { 0, 0, 0, 0, 0, 0 };
  std::vector<std::pair<std::string, double>> Stages;
  double ExcludedSeconds = 0;

private:
  vtkSlicemapVoxelizerBase(const vtkSlicemapVoxelizerBase&) = delete;
  void operator=(const vtkSlicemapVoxelizerBase&) = delete;
};

#endif
