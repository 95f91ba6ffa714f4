// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapTriangleBoxFilter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
// Unit roundoff of double, and an absolute term for products that underflow.
constexpr double Epsilon = std::numeric_limits<double>::epsilon() / 2;
constexpr double Tiny = 1e-300;

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
}

//------------------------------------------------------------------------------
vtkSlicemapTriangleBoxFilter::vtkSlicemapTriangleBoxFilter(const double maxFace[3])
  : Plane()
  , Edges()
  , NumberOfEdgeAxes()
{
  std::copy(maxFace, maxFace + 3, this->MaxFace);
}

//------------------------------------------------------------------------------
void vtkSlicemapTriangleBoxFilter::Scale(const double v[3][3], double scale[3]) const
{
  // |q_k| + |v_k| for any box point q and vertex v: the scale of every error term
  for (int k = 0; k < 3; ++k)
  {
    scale[k] =
      this->MaxFace[k] + std::max({ std::fabs(v[0][k]), std::fabs(v[1][k]), std::fabs(v[2][k]) });
  }
}

//------------------------------------------------------------------------------
double vtkSlicemapTriangleBoxFilter::AddEdgeAxes(int b, const double v[3][3], const double scale[3])
{
  // Edge e x box axis b. The differences e are rounded, but their signs, hence the box
  // corners chosen, are exact; v[j] and v[j + 1] project alike on the exact axis.
  const int b1 = (b + 1) % 3, b2 = (b + 2) % 3;
  double margins = 0.0;
  this->NumberOfEdgeAxes[b] = 0;
  for (int j = 0; j < 3; ++j)
  {
    const double* p = v[j];
    const double* q = v[(j + 1) % 3];
    const double* r = v[(j + 2) % 3];
    const double e1 = q[b1] - p[b1], e2 = q[b2] - p[b2];
    if (e1 == 0.0 && e2 == 0.0)
    {
      continue; // the edge is parallel to axis b: no axis
    }
    Axis& axis = this->Edges[b][this->NumberOfEdgeAxes[b]++];
    axis.A[b] = 0.0;
    axis.A[b1] = e2;
    axis.A[b2] = -e1;
    const double tp = Dot(axis.A, p), tr = Dot(axis.A, r);
    axis.TMin = std::min(tp, tr);
    axis.TMax = std::max(tp, tr);
    axis.Margin =
      16 * Epsilon * (std::fabs(axis.A[b1]) * scale[b1] + std::fabs(axis.A[b2]) * scale[b2]) + Tiny;
    margins += axis.Margin;
  }
  return margins;
}

//------------------------------------------------------------------------------
bool vtkSlicemapTriangleBoxFilter::SetEdgeAxes(int b, const double v[3][3])
{
  double scale[3];
  this->Scale(v, scale);
  return std::isfinite(this->AddEdgeAxes(b, v, scale));
}

//------------------------------------------------------------------------------
bool vtkSlicemapTriangleBoxFilter::SetTriangle(const double v[3][3])
{
  double scale[3];
  this->Scale(v, scale);
  double margins = 0.0;
  for (int b = 0; b < 3; ++b)
  {
    margins += this->AddEdgeAxes(b, v, scale);
  }
  // The normal (v1 - v0) x (v2 - v0): its components' signs may be wrong where they are
  // within their error; the margin covers the corner chosen by a wrong sign, too.
  const double e0[3] = { v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2] };
  const double e1[3] = { v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2] };
  double magnitude = 0.0;
  bool proper = false; // a component of the normal certainly not 0
  for (int k = 0; k < 3; ++k)
  {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const double l = e0[i] * e1[j], r = e0[j] * e1[i];
    this->Plane.A[k] = l - r;
    proper |= std::fabs(this->Plane.A[k]) > 8 * Epsilon * (std::fabs(l) + std::fabs(r)) + Tiny;
    magnitude += (std::fabs(l) + std::fabs(r) + std::fabs(this->Plane.A[k])) * scale[k];
  }
  this->Plane.TMin = this->Plane.TMax = Dot(this->Plane.A, v[0]);
  this->Plane.Margin = 32 * Epsilon * magnitude + Tiny;
  return proper && std::isfinite(margins + this->Plane.Margin);
}

//------------------------------------------------------------------------------
int vtkSlicemapTriangleBoxFilter::DominantAxis() const
{
  const double* n = this->Plane.A;
  const int xy = std::fabs(n[1]) > std::fabs(n[0]) ? 1 : 0;
  return std::fabs(n[2]) > std::fabs(n[xy]) ? 2 : xy;
}
