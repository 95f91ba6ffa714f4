// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapGridResolution without a filter: the dimensions from the longest
// side (rounding half to even, at least 1, flat and empty bounds), the
// options refused (dims, LongestDimension, ModelBounds on some axes only,
// non-finite bounds) and the grid resolved for an input (padding by voxels, a
// flat axis borrowing the largest voxel size, user bounds kept as given).
#include "SlicemapTestUtilities.h"

#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapGridResolution.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>

namespace
{
using SlicemapTest::Expect;
namespace Resolution = vtkSlicemapGridResolution;

std::string DimsText(const int dims[3])
{
  std::ostringstream text;
  text << dims[0] << " x " << dims[1] << " x " << dims[2];
  return text.str();
}

void ExpectDims(const double bounds[6], int longest, int nx, int ny, int nz, const char* what)
{
  int dims[3];
  Resolution::LongestSideDimensions(bounds, longest, dims);
  Expect(
    dims[0] == nx && dims[1] == ny && dims[2] == nz, std::string(what) + ": " + DimsText(dims));
}

void TestLongestSide()
{
  const double box[6] = { 0, 4, 0, 2, 0, 1 };
  ExpectDims(box, 256, 256, 128, 64, "4 x 2 x 1 box");
  // 0.5 voxel exactly: half to even (as Python's round): 2.5 -> 2, 3.5 -> 4
  const double halfEven[6] = { 0, 10, 0, 2.5, 0, 3.5 };
  ExpectDims(halfEven, 10, 10, 2, 4, "half to even");
  const double flat[6] = { 0, 1, 0, 1, 0, 0 };
  ExpectDims(flat, 32, 32, 32, 1, "a flat axis gets 1 voxel");
  const double point[6] = { 1, 1, 2, 2, 3, 3 };
  ExpectDims(point, 16, 16, 16, 16, "no size: longest on every axis");
  const double inverted[6] = { 1, 0, 0, 2, 0, 1 };
  ExpectDims(inverted, 20, 1, 20, 10, "an inverted axis counts as flat");
  const double inf = std::numeric_limits<double>::infinity();
  const double infinite[6] = { 0, inf, 0, 1, 0, 1 };
  ExpectDims(infinite, 8, 8, 8, 8, "infinite size: longest on every axis");
}

bool Check(const int dims[3], int longest, const double bounds[6], bool& user, std::string& error)
{
  Resolution::Options options;
  options.Dimensions = dims;
  options.LongestDimension = longest;
  options.ModelBounds = bounds;
  return Resolution::CheckOptions(options, user, error);
}

void TestCheckOptions()
{
  const double none[6] = { 0, -1, 0, -1, 0, -1 };
  const double given[6] = { 0, 1, 0, 2, 0, 3 };
  const int fromBounds[3] = { 0, 0, 0 };
  const int explicitDims[3] = { 4, 5, 6 };
  bool user = true;
  std::string error;
  Expect(Check(fromBounds, 256, none, user, error) && !user, "defaults accepted, input bounds");
  Expect(Check(explicitDims, 256, given, user, error) && user, "explicit dims and bounds");
  const int someZero[3] = { 0, 5, 5 };
  Expect(!Check(someZero, 256, none, user, error) &&
      error.find("Dimensions must be positive") != std::string::npos,
    "a zero among given Dimensions refused: " + error);
  const int negative[3] = { 4, -1, 4 };
  Expect(!Check(negative, 256, none, user, error), "negative Dimensions refused");
  Expect(!Check(fromBounds, 0, none, user, error) &&
      error.find("LongestDimension must be positive") != std::string::npos,
    "LongestDimension 0 refused: " + error);
  const double partial[6] = { 0, 1, 0, -1, 0, 1 };
  Expect(!Check(explicitDims, 256, partial, user, error) &&
      error.find("min >= max on y only") != std::string::npos,
    "ModelBounds on some axes only refused, naming them: " + error);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double notFinite[6] = { 0, 1, nan, 1, 0, 1 };
  Expect(
    !Check(explicitDims, 256, notFinite, user, error) && error.find("finite") != std::string::npos,
    "non-finite ModelBounds refused: " + error);
}

bool Near(double a, double b)
{
  return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b));
}

void TestResolve()
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(4, 2, 0); // flat in z
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  const int fromBounds[3] = { 0, 0, 0 };
  const double none[6] = { 0, -1, 0, -1, 0, -1 };
  Resolution::Options options;
  options.Dimensions = fromBounds;
  options.LongestDimension = 10;
  options.ModelBounds = none;
  options.BoundsPadding = 1.0;
  options.SlicingAxis = 1;
  vtkSlicemapGrid grid;
  std::string error;
  Expect(Resolution::Resolve(options, input, grid, error), "resolved: " + error);
  Expect(grid.Dims[0] == 10 && grid.Dims[1] == 5 && grid.Dims[2] == 1 && grid.Axis == 1,
    "dims from the longest side, axis kept: " + DimsText(grid.Dims));
  // x: 10 voxels, one of padding a side: 4 / 8 = 0.5 each, bounds -0.5 .. 4.5
  Expect(Near(grid.Bounds[0], -0.5) && Near(grid.Bounds[1], 4.5), "x padded by one voxel");
  // y: 5 voxels, 3 usable: 2 / 3 each
  Expect(Near(grid.Spacing(1), 2.0 / 3.0) && Near(grid.Bounds[2], -2.0 / 3.0), "y padded");
  // z: flat, so the largest voxel size (2 / 3) centred on 0
  Expect(Near(grid.Spacing(2), 2.0 / 3.0) && Near(grid.Bounds[4], -1.0 / 3.0),
    "a flat axis borrows the largest voxel size");

  const int explicitDims[3] = { 8, 8, 8 };
  const double given[6] = { -1, 1, -2, 2, -3, 3 };
  options.Dimensions = explicitDims;
  options.ModelBounds = given;
  Expect(Resolution::Resolve(options, input, grid, error), "user bounds: " + error);
  bool same = grid.Dims[0] == 8 && grid.Dims[1] == 8 && grid.Dims[2] == 8;
  for (int i = 0; i < 6; ++i)
  {
    same = same && grid.Bounds[i] == given[i];
  }
  Expect(same, "explicit dims and ModelBounds kept as given, no padding");

  vtkNew<vtkPolyData> single;
  vtkNew<vtkPoints> one;
  one->InsertNextPoint(1, 2, 3);
  single->SetPoints(one);
  options.Dimensions = fromBounds;
  options.ModelBounds = none;
  Expect(!Resolution::Resolve(options, single, grid, error) &&
      error.find("zero size") != std::string::npos,
    "a single point without ModelBounds refused: " + error);
  Expect(Resolution::Resolve(options, nullptr, grid, error) && Near(grid.Bounds[0], -0.125) &&
      Near(grid.Bounds[1], 1.125),
    "no input: the unit box, padded");
}
}

int TestSlicemapGridResolution(int, char*[])
{
  TestLongestSide();
  TestCheckOptions();
  TestResolve();
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
