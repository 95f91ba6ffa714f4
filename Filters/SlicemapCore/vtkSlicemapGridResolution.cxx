// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapGridResolution.h"

#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapGrid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
// The input's points' bounds; the unit box without points.
void InputBounds(vtkPolyData* input, double bounds[6])
{
  const double unit[6] = { 0, 1, 0, 1, 0, 1 };
  std::copy(unit, unit + 6, bounds);
  if (input && input->GetNumberOfPoints() > 0)
  {
    input->GetPoints()->GetBounds(bounds);
  }
}

// `bounds` grown by `padding` voxels of `grid` on each side into grid.Bounds;
// flat axes borrow the largest voxel size.
bool PadBounds(const double bounds[6], double padding, vtkSlicemapGrid& grid, std::string& error)
{
  double spacing[3];
  double largest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double extent = bounds[2 * a + 1] - bounds[2 * a];
    const int n = grid.Dims[a];
    const double usable = n - 2.0 * padding;
    spacing[a] = usable >= 1.0 ? extent / usable : 2.0 * extent / n;
    largest = std::max(largest, spacing[a]);
  }
  if (!(largest > 0.0) || !std::isfinite(largest))
  {
    error = "The input's bounds have zero size (a single point); give ModelBounds.";
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    const double center = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
    const double s = spacing[a] > 0.0 ? spacing[a] : largest;
    const double half = 0.5 * s * grid.Dims[a];
    grid.Bounds[2 * a] = center - half;
    grid.Bounds[2 * a + 1] = center + half;
    if (!(grid.Bounds[2 * a] < grid.Bounds[2 * a + 1]))
    {
      error = "The input's extent is too small for double precision at its position; give "
              "ModelBounds.";
      return false;
    }
  }
  return true;
}

bool CheckDimensions(const vtkSlicemapGridResolution::Options& options, std::string& error)
{
  const int* dims = options.Dimensions;
  if (vtkSlicemapGridResolution::DimensionsFromBounds(options))
  {
    if (options.LongestDimension > 0)
    {
      return true;
    }
    std::ostringstream msg;
    msg << "LongestDimension must be positive, got " << options.LongestDimension << ".";
    error = msg.str();
    return false;
  }
  if (dims[0] > 0 && dims[1] > 0 && dims[2] > 0)
  {
    return true;
  }
  std::ostringstream msg;
  msg << "Dimensions must be positive, got (" << dims[0] << ", " << dims[1] << ", " << dims[2]
      << ") (0, 0, 0: from LongestDimension).";
  error = msg.str();
  return false;
}
}

bool vtkSlicemapGridResolution::DimensionsFromBounds(const Options& options)
{
  const int* dims = options.Dimensions;
  return dims[0] == 0 && dims[1] == 0 && dims[2] == 0;
}

bool vtkSlicemapGridResolution::CheckOptions(
  const Options& options, bool& userBounds, std::string& error)
{
  if (!CheckDimensions(options, error))
  {
    return false;
  }
  const double* bounds = options.ModelBounds;
  int validAxes = 0;
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(bounds[2 * a]) || !std::isfinite(bounds[2 * a + 1]))
    {
      error = "ModelBounds must be finite.";
      return false;
    }
    validAxes += bounds[2 * a] < bounds[2 * a + 1];
  }
  if (validAxes != 0 && validAxes != 3)
  {
    std::ostringstream msg;
    msg << "ModelBounds (" << bounds[0] << ", " << bounds[1] << ", " << bounds[2] << ", "
        << bounds[3] << ", " << bounds[4] << ", " << bounds[5] << ") have min >= max on";
    for (int a = 0; a < 3; ++a)
    {
      if (!(bounds[2 * a] < bounds[2 * a + 1]))
      {
        msg << " "
            << "xyz"[a];
      }
    }
    msg << " only: give min < max on every axis, or min >= max on every axis to use the "
           "input's bounds.";
    error = msg.str();
    return false;
  }
  userBounds = validAxes == 3;
  return true;
}

void vtkSlicemapGridResolution::LongestSideDimensions(
  const double bounds[6], int longest, int dims[3])
{
  double extents[3];
  for (int a = 0; a < 3; ++a)
  {
    extents[a] = std::max(bounds[2 * a + 1] - bounds[2 * a], 0.0);
  }
  const double top = std::max({ extents[0], extents[1], extents[2] });
  for (int a = 0; a < 3; ++a)
  {
    // nearbyint: half to even, as Python's round() (the command line's rule before)
    dims[a] = top > 0.0 && std::isfinite(top)
      ? std::max(1, static_cast<int>(std::nearbyint(longest * extents[a] / top)))
      : longest;
  }
}

bool vtkSlicemapGridResolution::Resolve(
  const Options& options, vtkPolyData* input, vtkSlicemapGrid& grid, std::string& error)
{
  grid.Axis = options.SlicingAxis;
  bool userBounds = false;
  if (!CheckOptions(options, userBounds, error))
  {
    return false;
  }
  double inputBounds[6];
  InputBounds(input, inputBounds);
  if (DimensionsFromBounds(options))
  {
    const bool points = input && input->GetNumberOfPoints() > 0;
    const double none[6] = { 0, 0, 0, 0, 0, 0 };
    LongestSideDimensions(userBounds ? options.ModelBounds : (points ? inputBounds : none),
      options.LongestDimension, grid.Dims);
  }
  else
  {
    std::copy(options.Dimensions, options.Dimensions + 3, grid.Dims);
  }
  if (userBounds)
  {
    std::copy(options.ModelBounds, options.ModelBounds + 6, grid.Bounds);
    return true;
  }
  return PadBounds(inputBounds, options.BoundsPadding, grid, error);
}
