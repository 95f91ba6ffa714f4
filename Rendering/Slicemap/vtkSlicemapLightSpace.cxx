// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapLightSpace.h"

#include "vtkMath.h"
#include "vtkType.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace vtkSlicemapRendering
{
namespace
{
double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void Cross(const double a[3], const double b[3], double out[3])
{
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

bool Normalize(double v[3])
{
  const double n = std::sqrt(Dot(v, v));
  if (!(n > 0))
  {
    return false;
  }
  v[0] /= n;
  v[1] /= n;
  v[2] /= n;
  return true;
}

/// A light's frame (eye, unit right, up, direction) and the casters' bounding
/// box corners in it, relative to the eye.
struct LightFrame
{
  double Eye[3], Right[3], Up[3], Direction[3];
  std::array<std::array<double, 3>, 8> Corners;
};

/// False when the light has no direction.
bool MakeLightFrame(
  const double position[3], const double f[3], const double bounds[6], LightFrame& frame)
{
  double* e = frame.Eye;
  double* d = frame.Direction;
  std::copy(position, position + 3, e);
  for (int k = 0; k < 3; ++k)
  {
    d[k] = f[k] - e[k];
  }
  if (!Normalize(d))
  {
    return false;
  }
  double up[3] = { 0, 0, 1 };
  if (std::abs(d[2]) > 0.9)
  {
    up[0] = 1;
    up[2] = 0;
  }
  Cross(d, up, frame.Right);
  Normalize(frame.Right);
  Cross(frame.Right, d, frame.Up);
  for (int c = 0; c < 8; ++c)
  {
    const double p[3] = { bounds[(c & 1) ? 1 : 0] - e[0], bounds[(c & 2) ? 3 : 2] - e[1],
      bounds[(c & 4) ? 5 : 4] - e[2] };
    frame.Corners[c] = { Dot(frame.Right, p), Dot(frame.Up, p), Dot(d, p) };
  }
  return true;
}

/// An orthographic map (a directional light) around the casters' box: rows
/// applied to (p - eye, 1).
void FitOrthographic(const LightFrame& frame, int res, int ns, double rows[4][4], LightSpace& space)
{
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (const auto& c : frame.Corners)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], c[k]);
      hi[k] = std::max(hi[k], c[k]);
    }
  }
  const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
    (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  const double pad = 1e-3 * diag + 1e-12;
  const double extent = (std::max(hi[0] - lo[0], hi[1] - lo[1]) + 2 * pad) * (1.0 + 2.0 / res);
  const double z0 = lo[2] - pad, z1 = hi[2] + pad;
  const double scale = res / extent;
  for (int k = 0; k < 3; ++k)
  {
    rows[0][k] = scale * frame.Right[k];
    rows[1][k] = scale * frame.Up[k];
    rows[2][k] = ns / (z1 - z0) * frame.Direction[k];
  }
  rows[0][3] = res / 2.0 - scale * 0.5 * (lo[0] + hi[0]);
  rows[1][3] = res / 2.0 - scale * 0.5 * (lo[1] + hi[1]);
  rows[2][3] = -ns / (z1 - z0) * z0;
  rows[3][3] = 1;
  space.SliceLength = (z1 - z0) / ns;
}

/// The casters' corners' tangents across the light's right and up axes.
void TangentBounds(const LightFrame& frame, double lo[2], double hi[2])
{
  for (const auto& c : frame.Corners)
  {
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], c[k] / c[2]);
      hi[k] = std::max(hi[k], c[k] / c[2]);
    }
  }
}

/**
 * A perspective map's window on the casters (tangents lo .. hi across the
 * light's right and up axes, bounded by a spot light's cone) and its depth
 * range zNear .. zFar along the light's direction.
 */
LightFit PerspectiveWindow(
  const LightFrame& frame, double cone, double lo[2], double hi[2], double& zNear, double& zFar)
{
  const bool spot = cone < 90.0;
  double zmin = VTK_DOUBLE_MAX, zmax = -VTK_DOUBLE_MAX;
  for (const auto& c : frame.Corners)
  {
    zmin = std::min(zmin, c[2]);
    zmax = std::max(zmax, c[2]);
  }
  if (!(zmax > 0))
  {
    return LightFit::Missed; // every caster behind the light
  }
  lo[0] = lo[1] = VTK_DOUBLE_MAX;
  hi[0] = hi[1] = -VTK_DOUBLE_MAX;
  const bool allInFront = zmin > 1e-6 * zmax;
  if (allInFront)
  {
    TangentBounds(frame, lo, hi);
  }
  const double maxTangent = std::tan(vtkMath::RadiansFromDegrees(80.0));
  if (spot)
  {
    const double t = std::tan(vtkMath::RadiansFromDegrees(std::max(cone, 0.5)));
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = allInFront ? std::max(lo[k], -t) : -t;
      hi[k] = allInFront ? std::min(hi[k], t) : t;
    }
  }
  if (!spot && (!allInFront || std::max({ -lo[0], -lo[1], hi[0], hi[1] }) > maxTangent))
  {
    return LightFit::TooWide;
  }
  if (!(hi[0] > lo[0]) || !(hi[1] > lo[1]))
  {
    return LightFit::Missed; // the cone misses the casters
  }
  zNear = allInFront ? 0.999 * zmin : 1e-3 * zmax;
  zFar = 1.001 * zmax;
  return LightFit::Fitted;
}

/// A perspective map (a positional or spot light): rows applied to (p - eye, 1).
LightFit FitPerspective(
  const LightFrame& frame, double cone, int res, int ns, double rows[4][4], LightSpace& space)
{
  double lo[2], hi[2], n = 0, f = 0;
  const LightFit fit = PerspectiveWindow(frame, cone, lo, hi, n, f);
  if (fit != LightFit::Fitted)
  {
    return fit;
  }
  const double* r = frame.Right;
  const double* u = frame.Up;
  const double* d = frame.Direction;
  const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]) * (1.0 + 2.0 / res);
  const double scale = res / extent;
  const double ca = 0.5 * (lo[0] + hi[0]), cb = 0.5 * (lo[1] + hi[1]);
  const double K = ns / (1.0 / n - 1.0 / f);
  for (int k = 0; k < 3; ++k)
  {
    rows[0][k] = scale * (r[k] - ca * d[k]) + res / 2.0 * d[k];
    rows[1][k] = scale * (u[k] - cb * d[k]) + res / 2.0 * d[k];
    rows[2][k] = K / n * d[k];
    rows[3][k] = d[k];
  }
  rows[2][3] = -K;
  space.Perspective = true;
  space.InvNear = 1.0 / n;
  space.InvStep = (1.0 / n - 1.0 / f) / ns;
  return LightFit::Fitted;
}

}

LightFit FitLightSpace(const double position[3], const double focalPoint[3], bool positional,
  double coneAngle, const double bounds[6], int res, int ns, LightSpace& space)
{
  LightFrame frame;
  if (!MakeLightFrame(position, focalPoint, bounds, frame))
  {
    return LightFit::Degenerate;
  }
  double rows[4][4] = {}; // applied to (p - e, 1)
  if (!positional)
  {
    FitOrthographic(frame, res, ns, rows, space);
  }
  else
  {
    const LightFit fit = FitPerspective(frame, coneAngle, res, ns, rows, space);
    if (fit != LightFit::Fitted)
    {
      return fit;
    }
  }
  // world = (p - e): fold the translation in
  for (int row = 0; row < 4; ++row)
  {
    for (int k = 0; k < 3; ++k)
    {
      space.WorldToColumn[row * 4 + k] = rows[row][k];
    }
    space.WorldToColumn[row * 4 + 3] = rows[row][3] - Dot(rows[row], frame.Eye);
  }
  std::copy(frame.Eye, frame.Eye + 3, space.Position);
  std::copy(frame.Direction, frame.Direction + 3, space.Direction);
  return LightFit::Fitted;
}
}
