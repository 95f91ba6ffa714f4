// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to RenderingSlicemap (not installed): the transmittance pass's
// slicemaps of a light, and the blocker counts read back from them
// (vtkSlicemapTransmittancePass::ComputeBlockerCounts).
#ifndef vtkSlicemapTransmittanceQuery_h
#define vtkSlicemapTransmittanceQuery_h

#include "vtkLight.h" // for vtkSmartPointer<vtkLight>
#include "vtkSlicemapLightSpace.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkOpenGLRenderWindow;
class vtkPoints;
class vtkShaderProgram;

namespace vtkSlicemapRendering
{
/// One shadowing light's slicemaps: its column space and the textures baked in it.
struct LightMap : LightSpace
{
  vtkSmartPointer<vtkLight> Light;
  int LightIndex = -1;                // among the renderer's switched-on lights (the shader's)
  std::vector<unsigned int> Textures; // one 2D array a group
  std::vector<int> Units;
  unsigned int Ranges = 0; // AdaptiveSlices: each column's (near, -far)
  bool Fitted = false;     // baked with the ranges (the last Render()'s AdaptiveSlices)
  int RangeUnit = -1;
};

/// What a blocker count reads besides the maps: the pass's grid and bias,
/// and the casters' center (the maps' triangles are relative to it).
struct BlockerQuerySettings
{
  int Slices;
  int Resolution;
  double Bias;
  const double* Center;
};

/**
 * How many set slices of a light's maps lie between the light and each of a
 * list of points: a program draws a point a pixel into a float target, once a
 * map (an opacity group), and the counts are read back and summed. The GL
 * objects are kept from one count to the next.
 */
class BlockerQuery
{
public:
  /**
   * Each point's count summed over the map's groups into `total` (-1 for a
   * point off the map), or false with `error` when GL cannot. The context
   * must be current.
   */
  bool Count(vtkOpenGLRenderWindow* win, const LightMap& map, const BlockerQuerySettings& settings,
    vtkPoints* points, std::vector<int>& total, std::string& error);
  /// Delete the GL objects (context current), then Forget().
  void Release();
  /// Drop the GL objects' names without GL calls (their context is gone).
  void Forget();

private:
  void Prepare(int width, int height);
  void UploadPoints(vtkShaderProgram* program, vtkPoints* points, const double center[3]);
  void SetUniforms(vtkShaderProgram* program, const LightMap& map,
    const BlockerQuerySettings& settings, int width, int height);
  bool Draw(vtkOpenGLRenderWindow* win, const LightMap& map, int unit, int width, int height,
    std::vector<int>& total, std::string& error);

  unsigned int VAO = 0, VBO = 0, FBO = 0, Texture = 0;
  int Size[2] = { 0, 0 };
};
}

#endif
