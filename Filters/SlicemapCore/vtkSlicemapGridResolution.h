// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkSlicemapGridResolution.h
 * @brief   Private: the grid a voxelizer's options give for an input (dimensions,
 *          bounds, slicing axis), and the options' validation.
 *
 * vtkSlicemapVoxelizerBase resolves its grid here at every RequestInformation
 * and RequestData; the rules are documented on its Dimensions,
 * LongestDimension, ModelBounds and BoundsPadding options:
 * - Dimensions (0, 0, 0): LongestDimension voxels along the longest side of
 *   the bounds the grid is sized from (the user's ModelBounds when given,
 *   else the input's bounds before padding), cubic voxels: the other axes
 *   get round(LongestDimension * extent / longest) voxels, rounding half to
 *   even, at least 1; all LongestDimension when the bounds have no size.
 *   Other non-positive dimensions are refused.
 * - ModelBounds with min < max on every axis are the grid's bounds; min >=
 *   max on every axis: the input's points' bounds grown by BoundsPadding
 *   voxels on each side (a flat axis borrows the largest voxel size of the
 *   others); min >= max on some axes only is refused.
 */
#ifndef vtkSlicemapGridResolution_h
#define vtkSlicemapGridResolution_h

#include <string> // for std::string

class vtkPolyData;
class vtkSlicemapGrid;

namespace vtkSlicemapGridResolution
{
/// The options a grid is resolved from (a voxelizer's, by pointer: not owned).
struct Options
{
  const int* Dimensions = nullptr;     // 3; (0, 0, 0): from LongestDimension
  int LongestDimension = 256;          // > 0
  const double* ModelBounds = nullptr; // 6; min >= max everywhere: the input's
  double BoundsPadding = 1.0;          // voxels, >= 0
  int SlicingAxis = 2;
};

/**
 * Whether Dimensions are (0, 0, 0), i.e. come from LongestDimension and the
 * bounds.
 */
bool DimensionsFromBounds(const Options& options);

/**
 * The options alone: false (with `error` set) when they are unusable;
 * `userBounds` when ModelBounds are given on every axis.
 */
bool CheckOptions(const Options& options, bool& userBounds, std::string& error);

/**
 * `longest` voxels along the longest side of `bounds` (xmin, xmax, ...),
 * cubic voxels, the other axes rounded half to even, at least 1; `longest`
 * on every axis when the bounds have no finite positive size.
 */
void LongestSideDimensions(const double bounds[6], int longest, int dims[3]);

/**
 * The grid for `input` (nullptr or without points: the unit box): its
 * dimensions, bounds and axis. False (with `error` set) when unusable.
 */
bool Resolve(const Options& options, vtkPolyData* input, vtkSlicemapGrid& grid, std::string& error);
}

#endif
// VTK-HeaderTest-Exclude: vtkSlicemapGridResolution.h
