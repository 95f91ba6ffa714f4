// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to RenderingSlicemapCore (not installed): drawing slicemaps into GL
// render targets, for the GPU core and the render passes' baking alike.
#ifndef vtkSlicemapRenderTarget_h
#define vtkSlicemapRenderTarget_h

#include "vtkOpenGLState.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkOpenGLRenderWindow;

namespace vtkSlicemapRendering
{
constexpr int MaxTargetsPerPass = 8; // mask outputs of the voxelizing fragment shader
constexpr int SlicesPerTarget = 128; // one GL_RGBA32UI texel: 4 x 32 bits

/// What the current context allows a slicemap draw.
struct TargetLimits
{
  int MaximumTileSize = 0; // GL_MAX_TEXTURE_SIZE and GL_MAX_VIEWPORT_DIMS
  int TargetsPerPass = 0;  // GL_MAX_DRAW_BUFFERS, GL_MAX_COLOR_ATTACHMENTS, 8
  int MaximumAttachments = 0;
  int MaximumLayers = 0; // GL_MAX_ARRAY_TEXTURE_LAYERS
};
/// The limits of the current context.
TargetLimits QueryTargetLimits();

/// Slices [FirstSlice, FirstSlice + Slices) drawn in one pass into Targets targets.
struct SlicePass
{
  int FirstSlice = 0;
  int Slices = 0;
  int Targets = 0;
};
/// The passes of a column of `slices` slices, at most `targetsPerPass` targets each.
std::vector<SlicePass> SlicePasses(int slices, int targetsPerPass);

/// A rectangle of a width x height image of columns.
struct Tile
{
  int X = 0;
  int Y = 0;
  int Width = 0;
  int Height = 0;
};
/**
 * The tiles covering a width x height image, row by row: at most
 * `maximumSide` pixels a side, halved (the larger side first) until
 * `bytesPerPixel` render-target bytes a pixel fit in `budget` bytes.
 */
std::vector<Tile> Tiles(
  int width, int height, int maximumSide, double bytesPerPixel, double budget);

/// How a render target combines the fragments of a pixel.
enum class Combine
{
  Or,     // surface slicemaps: glLogicOp(GL_OR)
  Xor,    // solid slicemaps: glLogicOp(GL_XOR)
  Min,    // depth ranges: blending with GL_MIN
  Replace // plain writes, no logic op or blending (float query targets)
};

/**
 * A slicemap draw into the framebuffer `fbo`, scoped: the constructor binds
 * it and sets the state that draws masks (no scissor, depth test, culling or
 * other blending, full color mask, `combine`); the destructor restores VTK's
 * state, the framebuffer bindings and the vertex array binding, whatever
 * happened in between. The caller binds its geometry and program.
 */
class RenderTarget
{
public:
  RenderTarget(vtkOpenGLRenderWindow* window, unsigned int fbo, Combine combine);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  ///@{
  /**
   * Draw into `count` targets: 2D textures, or layers firstLayer .. firstLayer
   * + count - 1 of a 2D array texture; the other attachments are detached.
   * False (with `error`) when GL finds the framebuffer incomplete.
   */
  bool Attach(const unsigned int* textures, int count, std::string& error);
  bool AttachLayers(unsigned int arrayTexture, int firstLayer, int count, std::string& error);
  /// No targets: a width x height framebuffer whose fragments only have side
  /// effects (buffer writes); OpenGL 4.3.
  bool AttachNone(int width, int height, std::string& error);
  ///@}

  /// Clear every attached target to 0 (integer targets) or to `value` (float ones).
  void Clear();
  void Clear(const float value[4]);

  /// Draw `count` triangle indices from `first` over a width x height viewport.
  void DrawTriangles(int width, int height, vtkIdType first, vtkIdType count);

  /// Draw the first `count` vertices as 1-pixel points over a width x height viewport.
  void DrawPoints(int width, int height, vtkIdType count);

  /// Read target `t`'s width x height texels from (x, y) (GL format and type).
  void Read(
    int t, int x, int y, int width, int height, unsigned int format, unsigned int type, void* out);

  /// Clear and draw only the width x height rectangle at (x, y) of the
  /// viewport (the scissor test; restored with the rest of the state).
  void Restrict(int x, int y, int width, int height);

  /// False (with `error` naming `what`) when GL reported an error since the last call.
  static bool CheckError(const char* what, std::string& error);

private:
  bool Complete(int count, std::string& error);

  vtkOpenGLState* State;
  vtkOpenGLState::ScopedglViewport Viewport;
  vtkOpenGLState::ScopedglColorMask ColorMask;
  vtkOpenGLState::ScopedglEnableDisable Scissor;
  vtkOpenGLState::ScopedglScissor ScissorBox;
  vtkOpenGLState::ScopedglEnableDisable Depth;
  vtkOpenGLState::ScopedglEnableDisable Blend;
  vtkOpenGLState::ScopedglEnableDisable Cull;
  Combine Mode;
  int Attached = 0;
  int MaximumAttachments = 0;
};
}

#endif
