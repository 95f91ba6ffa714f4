// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The transmittance pass's light fitting without GL: the column spaces of a
// directional, a point and a spot light around known bounds, each number
// checked against the fitting's rule (vtkSlicemapLightSpace.h), and the
// lights that get none (degenerate, casters behind, too wide a view).
#include "SlicemapTestUtilities.h"

#include "vtkMath.h"
#include "vtkSlicemapLightSpace.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace
{
using namespace vtkSlicemapRendering;
using SlicemapTest::Expect;

void ExpectNear(double value, double expected, const std::string& what)
{
  Expect(std::abs(value - expected) <= 1e-9 * (1 + std::abs(expected)),
    what + ": " + std::to_string(value) + ", expected " + std::to_string(expected));
}

// Columns x, y and slice of world point p: WorldToColumn applied, divided by w.
void ToColumn(const LightSpace& space, const double p[3], double out[3])
{
  const double* m = space.WorldToColumn;
  double h[4];
  for (int row = 0; row < 4; ++row)
  {
    h[row] = m[row * 4] * p[0] + m[row * 4 + 1] * p[1] + m[row * 4 + 2] * p[2] + m[row * 4 + 3];
  }
  for (int k = 0; k < 3; ++k)
  {
    out[k] = h[k] / h[3];
  }
}

void ExpectColumn(const LightSpace& space, const double p[3], double x, double y, double slice,
  const std::string& what)
{
  double c[3];
  ToColumn(space, p, c);
  ExpectNear(c[0], x, what + " column x");
  ExpectNear(c[1], y, what + " column y");
  ExpectNear(c[2], slice, what + " slice");
}

// A directional light from +z onto a 2 x 4 x 4 box: right = -y, up = +x,
// depths 6 .. 10, padded by 1e-3 of the diagonal (6), a column's margin.
void TestDirectional()
{
  const double eye[3] = { 0, 0, 10 }, focal[3] = { 0, 0, 0 };
  const double bounds[6] = { -1, 1, -2, 2, 0, 4 };
  const int res = 64, ns = 128;
  LightSpace space;
  Expect(FitLightSpace(eye, focal, false, 30, bounds, res, ns, space) == LightFit::Fitted,
    "directional: fitted");
  Expect(!space.Perspective, "directional: orthographic");
  const double pad = 6e-3 + 1e-12;
  const double scale = res / ((4 + 2 * pad) * (1 + 2.0 / res));
  const double depth = 4 + 2 * pad; // z1 - z0
  const double expected[16] = { 0, -scale, 0, res / 2.0, scale, 0, 0, res / 2.0, 0, 0, -ns / depth,
    ns / depth * (10 - (6 - pad)), 0, 0, 0, 1 };
  for (int i = 0; i < 16; ++i)
  {
    ExpectNear(
      space.WorldToColumn[i], expected[i], "directional: WorldToColumn[" + std::to_string(i) + "]");
  }
  ExpectNear(space.SliceLength, depth / ns, "directional: SliceLength");
  for (int k = 0; k < 3; ++k)
  {
    ExpectNear(space.Position[k], eye[k], "directional: Position");
    ExpectNear(space.Direction[k], k == 2 ? -1 : 0, "directional: Direction");
  }
  // the box's centre on the middle column; its widest side a column (and
  // the padding) in from each edge; the top and bottom pad / depth of the
  // slices in from the ends
  const double centre[3] = { 0, 0, 2 }, corner[3] = { 1, 2, 4 }, low[3] = { -1, -2, 0 };
  ExpectColumn(space, centre, res / 2.0, res / 2.0, ns / 2.0, "directional: centre");
  ExpectColumn(space, corner, res / 2.0 - 2 * scale, res / 2.0 + scale, ns * pad / depth,
    "directional: top corner");
  ExpectColumn(space, low, res / 2.0 + 2 * scale, res / 2.0 - scale, ns - ns * pad / depth,
    "directional: bottom corner");
  // a column's margin of the padded box: a little over one column of the box
  Expect(res / 2.0 - 2 * scale > 1 && res / 2.0 - 2 * scale < 1.1, "directional: margin");
}

// A point light (cone 90: not a spot) 10 above a unit cube: depths 9 .. 11,
// tangents +-1/9; slices even in 1 / depth from 0.999 x 9 to 1.001 x 11.
void TestPoint()
{
  const double eye[3] = { 0, 0, 10 }, focal[3] = { 0, 0, 0 };
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const int res = 64, ns = 100;
  LightSpace space;
  Expect(FitLightSpace(eye, focal, true, 90, bounds, res, ns, space) == LightFit::Fitted,
    "point: fitted");
  Expect(space.Perspective, "point: perspective");
  const double n = 0.999 * 9, f = 1.001 * 11;
  ExpectNear(space.InvNear, 1 / n, "point: InvNear");
  ExpectNear(space.InvStep, (1 / n - 1 / f) / ns, "point: InvStep");
  const double K = ns / (1 / n - 1 / f);
  const double margin = 1 / (1 + 2.0 / res); // a column, of the enlarged window
  const double top[3] = { 0, 0, 1 }, corner[3] = { 1, 1, 1 }, far[3] = { 0, 0, -1 };
  ExpectColumn(space, top, res / 2.0, res / 2.0, K * (1 / n - 1 / 9.0), "point: top centre");
  ExpectColumn(space, corner, margin, res - margin, K * (1 / n - 1 / 9.0), "point: top corner");
  ExpectColumn(space, far, res / 2.0, res / 2.0, K * (1 / n - 1 / 11.0), "point: bottom centre");
  ExpectNear(space.WorldToColumn[15], 10, "point: w is the depth below the light");
}

// A spot light (cone 30) inside the cube: the window is the cone's, the
// depths from 1e-3 x the farthest corner's (1) to 1.001.
void TestSpot()
{
  const double eye[3] = { 0, 0, 0 }, focal[3] = { 0, 0, -1 };
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const int res = 64, ns = 64;
  LightSpace space;
  Expect(FitLightSpace(eye, focal, true, 30, bounds, res, ns, space) == LightFit::Fitted,
    "spot: fitted");
  const double n = 1e-3, f = 1.001;
  ExpectNear(space.InvNear, 1 / n, "spot: InvNear");
  ExpectNear(space.InvStep, (1 / n - 1 / f) / ns, "spot: InvStep");
  const double t = std::tan(vtkMath::RadiansFromDegrees(30.0));
  const double margin = 1 / (1 + 2.0 / res);
  const double axis[3] = { 0, 0, -0.5 }, edge[3] = { 0.5 * t, 0, -0.5 };
  const double K = ns / (1 / n - 1 / f);
  ExpectColumn(space, axis, res / 2.0, res / 2.0, K * (1 / n - 2), "spot: axis");
  ExpectColumn(space, edge, res / 2.0, res - margin, K * (1 / n - 2), "spot: cone's edge");
}

void TestNoFit()
{
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const double above[3] = { 0, 0, 10 }, up[3] = { 0, 0, 20 }, origin[3] = { 0, 0, 0 };
  const double down[3] = { 0, 0, -1 };
  LightSpace space;
  Expect(FitLightSpace(above, above, true, 30, bounds, 64, 64, space) == LightFit::Degenerate,
    "a light on its focal point: degenerate");
  Expect(FitLightSpace(above, above, false, 90, bounds, 64, 64, space) == LightFit::Degenerate,
    "a directional light on its focal point: degenerate");
  Expect(FitLightSpace(above, up, true, 90, bounds, 64, 64, space) == LightFit::Missed,
    "casters behind a point light: missed");
  Expect(FitLightSpace(origin, down, true, 90, bounds, 64, 64, space) == LightFit::TooWide,
    "a point light among the casters: too wide");
  const double side[3] = { 5, 0, -10 }, away[3] = { 5, 0, 10 };
  Expect(FitLightSpace(side, away, true, 10, bounds, 64, 64, space) == LightFit::Missed,
    "a spot light's cone beside the casters: missed");
}
}

int TestSlicemapLightSpace(int, char*[])
{
  TestDirectional();
  TestPoint();
  TestSpot();
  TestNoFit();
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
