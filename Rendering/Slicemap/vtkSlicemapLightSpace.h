// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to RenderingSlicemap (not installed): a light's column space for
// the transmittance pass, fitted to the casters' bounds. Pure geometry, no GL
// (TestSlicemapLightSpace checks it without a context).
#ifndef vtkSlicemapLightSpace_h
#define vtkSlicemapLightSpace_h

namespace vtkSlicemapRendering
{
/// Whether a light's column space could be fitted to the casters, and why not.
enum class LightFit
{
  Fitted,
  Missed,    // no caster in front of the light or within its cone
  TooWide,   // a positional light sees the casters over more than 2 x 80 degrees
  Degenerate // the light's position and focal point coincide
};

/// A light's column space: world to res x res columns of ns slices.
struct LightSpace
{
  double WorldToColumn[16]; // row-major, world coordinates
  bool Perspective = false;
  double SliceLength = 0;          // orthographic: world length of one slice
  double InvNear = 0, InvStep = 0; // perspective depth of slice coordinates
  double Position[3] = { 0, 0, 0 };
  double Direction[3] = { 0, 0, 1 }; // unit, from the light
};

/**
 * The column space (res x res columns, ns slices) of a light at `position`
 * looking at `focalPoint`, fitted to the casters' `bounds`: orthographic
 * for a directional light (a box around the casters, padded by 1e-3 of its
 * diagonal, a column's margin on each side); perspective for a positional
 * one (the casters' tangent window with a column's margin, clipped to a
 * spot light's `coneAngle` below 90 degrees; depths from 0.999 x the nearest
 * corner's, or 1e-3 x the farthest's when a corner is behind the light, to
 * 1.001 x the farthest's), the slices even in 1 / depth. `space` is complete
 * only when Fitted is returned.
 */
LightFit FitLightSpace(const double position[3], const double focalPoint[3], bool positional,
  double coneAngle, const double bounds[6], int res, int ns, LightSpace& space);
}

#endif
