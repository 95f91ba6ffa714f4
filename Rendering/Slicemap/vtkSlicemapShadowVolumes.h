// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to RenderingSlicemap (not installed): the CPU side of
// vtkSlicemapShadowVolumePass. World triangles of a prop with coincident
// points welded, the light's frame, the receivers' light-space slicemap read
// as depth ranges, and the extrusion of a closed caster's silhouette into a
// (clamped) shadow volume.
#ifndef vtkSlicemapShadowVolumes_h
#define vtkSlicemapShadowVolumes_h

#include "vtkType.h"

#include <cstdint>
#include <vector>

class vtkMatrix4x4;
class vtkPolyData;

namespace vtkSlicemapShadowVolumes
{
/// A prop's triangles in world coordinates, points with equal model
/// coordinates welded into one (VTK's sources repeat the points of an edge
/// between faces with their own normals), and whether the surface is closed
/// and consistently oriented: every edge used as often in one direction as
/// in the other.
struct WorldMesh
{
  std::vector<double> Points; // xyz a point
  std::vector<vtkIdType> Triangles;
  bool Closed = false;
  vtkIdType OpenEdge[2] = { -1, -1 }; // the first edge that is not, when not closed
};

/// The polygons and strips of `inputs` (an actor's, CasterInputs()) as
/// triangles through `matrix` (row-major model to world, the actor's),
/// welded across them and checked for closedness.
void BuildWorldMesh(const std::vector<vtkPolyData*>& inputs, vtkMatrix4x4* matrix, WorldMesh& mesh);

/// A directional light's frame: W the direction the light travels, U and V
/// across it. A point's light depth is its dot product with W.
struct LightFrame
{
  double U[3], V[3], W[3];
};

/// The frame of a light travelling along `direction` (not normalized, not 0).
LightFrame MakeLightFrame(const double direction[3]);

/// The bounds of points in the light frame: (u lo, u hi, v lo, v hi, depth
/// lo, depth hi); `bounds` must be set to an empty box first, points are
/// added to it.
void AddLightBounds(const LightFrame& frame, const std::vector<double>& points, double bounds[6]);

/**
 * The receivers' light-space slicemap: Width x Height columns across the
 * light over the receivers' (u, v) bounds, Slices slices over their depth
 * range, voxelized conservatively (a voxel is set when a receiver triangle
 * touches its box). Planes as the GPU core lays them out.
 */
struct ReceiverMap
{
  int Width = 0, Height = 0, Slices = 0;
  double Origin[3] = { 0, 0, 0 }; // u, v, depth of the grid's corner
  double Spacing[3] = { 1, 1, 1 };
  std::vector<uint32_t> Planes;

  /// Size the grid over light-frame `bounds` (padded by one voxel each side).
  void Fit(const double bounds[6], int resolution, int slices);

  /// The meshes' points in column space (x, y columns, z slices), as float.
  std::vector<float> ColumnPoints(const LightFrame& frame, const std::vector<double>& points) const;

  /**
   * Where receivers can lie behind a caster: within the columns over
   * light-frame rectangle `uv` (u lo, u hi, v lo, v hi), among voxels whose
   * slice reaches depth `from` or beyond, the depths [near, far] of the
   * first and last set slices, padded by a slice. False when there are none:
   * no receiver lies there (the caster can be culled).
   */
  bool DepthRange(const double uv[4], double from, double& near, double& far) const;

private:
  // The lowest and highest set slice >= first in column (x, y); false if none.
  bool ColumnRange(int x, int y, int first, int& lo, int& hi) const;
};

/**
 * Where a caster's shadow volume is cut across the light: at light depth
 * Near (CutNear; beyond the whole caster, before every receiver under it)
 * and at Far (CutFar; beyond every receiver under it and not before the
 * caster's deepest point), both planes of the receivers' slicemap. A
 * clamped volume ends at the cuts; a plain one reaches infinity but is cut
 * there too, into pieces, so that each triangle a clamped volume keeps is
 * the plain volume's, vertex for vertex: the GPU rasterizes it to the same
 * pixels and depths in both.
 */
struct VolumeCuts
{
  bool CutNear = false;
  double Near = 0;
  bool CutFar = false;
  double Far = 0;
};

/**
 * Append the shadow volume of a closed caster to `vertices` (x, y, z, w a
 * vertex relative to `center`, three vertices a triangle, faces oriented
 * outward) for z-pass counting: the silhouette's edges extruded along the
 * light, cut across at `cuts`. The near cap (the light-facing triangles) is
 * left out where it would lie on the caster, which hides all behind it anyway.
 * Plain (`clamped` false): the side faces from the caster through the cuts
 * to infinity (vertices with w = 0, where the far cap collapses: left out).
 * Clamped (needs cuts.CutFar): only the side faces between the cuts (from
 * the caster when there is no near cut), closed by caps: the caster's faces
 * moved along the light onto the cut planes, sharing the side faces'
 * vertices. Returns the triangles appended.
 */
vtkIdType AppendShadowVolume(const WorldMesh& mesh, const LightFrame& frame, const VolumeCuts& cuts,
  bool clamped, const double center[3], std::vector<float>& vertices);
}

#endif
