// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to RenderingSlicemap (not installed): the scene's triangles kept
// on the GPU for the render passes.
#ifndef vtkSlicemapGeometryBuffer_h
#define vtkSlicemapGeometryBuffer_h

#include "vtkType.h"

#include <vector>

class vtkActor;
class vtkPolyData;

namespace vtkSlicemapRendering
{
/**
 * Triangles of a list of actors in world coordinates, re-centred and
 * uploaded as float, their indices sorted by group. With a line width > 0
 * the actors' lines (polylines, strands of hair) are ribbons of that width:
 * two vertices a line point, p -/+ width / 2 * s, s the unit normal of the
 * plane through the line's tangent at p (p[i+1] - p[i-1], one-sided at the
 * ends) and the direction to the light, so each ribbon faces the light it is
 * baked for (FaceRibbons() places them). Consecutive points' vertices make
 * two triangles a segment, in the line's group.
 */
struct GeometryBuffer
{
  struct Group
  {
    double Opacity = 1.0;
    vtkIdType FirstTriangle = 0;
    vtkIdType NumberOfTriangles = 0;
  };
  unsigned int VAO = 0, VBO = 0, IBO = 0, FBO = 0;
  // With WithNormals set before Update(): each point's normal (the sum of
  // its triangles' area-weighted normals, unit) in NBO, for surface passes.
  bool WithNormals = false;
  unsigned int NBO = 0;
  bool AttributeBound = false;
  std::vector<double> Signature;
  double Center[3] = { 0, 0, 0 };
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  std::vector<Group> Groups; // the non-empty ones
  vtkIdType NumberOfTriangles = 0;
  // the ribbons' lines: world points (xyz), and where each line's points
  // start (one entry more than lines); their vertices follow the meshes'
  double LineWidth = 0;
  std::vector<double> LinePoints;
  std::vector<vtkIdType> LineStarts;
  vtkIdType FirstRibbonVertex = 0;

  /**
   * Upload the actors' triangles (polygons fanned, strips split; each actor's
   * matrix applied), actor a into group groupOf[a] of opacity
   * groupOpacity[groupOf[a]], unless actors, matrices, inputs and groups are
   * those of the last call. The context must be current.
   */
  void Update(const std::vector<vtkActor*>& actors, const std::vector<int>& groupOf,
    const std::vector<double>& groupOpacity, double lineWidth = 0);

  /**
   * Place the ribbons' vertices facing a light at `eye` (positional) or
   * shining along the unit `direction` (directional), into the vertex buffer
   * (context current). Nothing to do without lines.
   */
  void FaceRibbons(const double eye[3], const double direction[3], bool positional);

  /// Delete the GL objects (context current), then Forget().
  void Release();

  /// Drop the GL objects' names without GL calls (their context is gone).
  void Forget();

private:
  // The groups' triangles one after the other; Groups set to the non-empty ones.
  std::vector<unsigned int> SortByGroup(
    const std::vector<std::vector<unsigned int>>& indices, const std::vector<double>& groupOpacity);
  // The lines of pd (points from `base` in the world points) as ribbons:
  // their points kept, their triangles appended to `indices`, numbered from
  // the first ribbon vertex.
  void AppendRibbons(vtkPolyData* pd, vtkIdType base, const std::vector<double>& world,
    std::vector<unsigned int>& indices);
  // The points' unit normals from the triangles `indices` into NBO.
  void UploadNormals(const std::vector<double>& world, const std::vector<unsigned int>& indices);
  // World points re-centred to float, and the indices, into the GL buffers.
  void Upload(const std::vector<double>& world, const std::vector<unsigned int>& indices);
};

/// Triangles of one polydata (polygons fanned, strips split) appended to
/// `indices` (offset by `base`).
void AppendTriangles(vtkPolyData* pd, vtkIdType base, std::vector<unsigned int>& indices);

/**
 * The polydata a visible actor with a vtkPolyDataMapper draws (the mapper
 * updated): its input, or the visible polydata leaves of a composite input
 * (vtkCompositePolyDataMapper2's, as ParaView's representations feed it:
 * blocks its display attributes hide left out), those with points only;
 * empty when it draws none.
 */
std::vector<vtkPolyData*> CasterInputs(vtkActor* actor);
}

#endif
