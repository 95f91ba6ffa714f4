// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to RenderingSlicemap (not installed): for the render passes,
// slicemap textures, baking the scene's triangles with the core's shaders
// and the window a pass's GL objects live in.
#ifndef vtkSlicemapRenderingInternals_h
#define vtkSlicemapRenderingInternals_h

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkSlicemapGeometryBuffer.h"
#include "vtkSlicemapRenderTarget.h"
#include "vtkSlicemapShaders.h"
#include "vtkType.h"
#include "vtkWeakPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkOpenGLRenderer;
class vtkRenderPass;
class vtkRenderState;

namespace vtkSlicemapRendering
{
/// A GL_TEXTURE_2D_ARRAY of GL_RGBA32UI, width x height x ceil(slices / 128) layers.
unsigned int CreateSlicemapTexture(int width, int height, int slices);

/// A GL_TEXTURE_2D of GL_RG32F, width x height: each column's (near, -far).
unsigned int CreateRangeTexture(int width, int height);

/**
 * Voxelize the geometry's groups into their textures (textures[g] for
 * geometry.Groups[g]): world to column space by the projective row-major
 * `worldToColumn` (x, y columns in [0, width) x [0, height), z slices in
 * [0, slices)); surface (OR) or solid (XOR) as the GPU core does, 1024
 * slices a pass as the core takes them. With `ranges` (a texture of
 * BakeRanges()), each column's slices spread between its own near and far
 * crossing instead (the core's adaptive grid). Not tiled: the passes sample
 * each map as one texture, so width and height are bounded by
 * GL_MAX_TEXTURE_SIZE and GL_MAX_VIEWPORT_DIMS, the slices by 128
 * GL_MAX_ARRAY_TEXTURE_LAYERS. Returns false with `error` set (naming the
 * limit) when GL cannot.
 */
bool Bake(vtkOpenGLRenderWindow* window, GeometryBuffer& geometry, const double worldToColumn[16],
  int width, int height, int slices, bool solid, const std::vector<unsigned int>& textures,
  std::string& error, unsigned int ranges = 0);

/**
 * The core's depth range pass on the GPU: each column's nearest and farthest
 * crossing of all the geometry's triangles, in slice coordinates of
 * `worldToColumn`, as (near, -far) into `ranges` (CreateRangeTexture);
 * (3e38, 3e38) where nothing crosses. False with `error` when GL fails.
 */
bool BakeRanges(vtkOpenGLRenderWindow* window, GeometryBuffer& geometry,
  const double worldToColumn[16], int width, int height, unsigned int ranges, std::string& error);

/// Row-major double to GL's column-major float.
void ToGL(const double m[16], float out[16]);

/**
 * The window a pass renders into: ren's, when ren is a vtkOpenGLRenderer in a
 * vtkOpenGLRenderWindow, else nullptr. A pass's GL objects live in one
 * window, `current`, held weakly: the window owns its renderers and a
 * renderer its pass, so a pass that held its window would close the cycle
 * window -> renderer -> pass -> window and keep all of it (actors, mappers,
 * GL context) alive for ever. On a change of window the objects are released
 * in the old one first (pass->ReleaseGraphicsResources); whatever is left
 * then, or when `current` is null (never rendered, released, or its window
 * was destroyed with the context the objects lived in), is `forget()`ed:
 * names dropped without GL calls. `current` then holds the new window.
 */
vtkOpenGLRenderWindow* UseRenderWindow(vtkRenderPass* pass, vtkOpenGLRenderer* ren,
  vtkWeakPointer<vtkOpenGLRenderWindow>& current, const std::function<void()>& forget);

/**
 * The start of the Render() of a pass that draws through `delegate`: the
 * window to render into (UseRenderWindow() of the render state's renderer),
 * or nullptr after a warning of `pass` when there is no delegate (nothing is
 * rendered) or an error when the renderer is not a vtkOpenGLRenderer in a
 * vtkOpenGLRenderWindow. A hardware selector's render (picking, ParaView's
 * selections) is the delegate's alone: the effects would only change the
 * colors that encode the ids, so it renders and nullptr is returned.
 */
vtkOpenGLRenderWindow* StartRender(vtkRenderPass* pass, vtkRenderPass* delegate,
  const vtkRenderState* s, vtkWeakPointer<vtkOpenGLRenderWindow>& current,
  const std::function<void()>& forget);

/**
 * Whether the window's context offers OpenGL 3.3, which the passes need;
 * when not, an error of `pass`: "<needs> OpenGL 3.3; this context offers
 * M.N: <otherwise>." (`needs`: "Refraction needs", `otherwise`: what is
 * drawn instead).
 */
bool CheckOpenGL33(
  vtkRenderPass* pass, vtkOpenGLRenderWindow* win, const char* needs, const char* otherwise);

/**
 * For a pass's ReleaseGraphicsResources(w): when w is the window its GL
 * objects live in (`current`), release() them there if w can be made current,
 * and forget the window either way. A window being destroyed has already
 * cleared `current` (a weak pointer) when it calls this: its context, and the
 * objects in it, go with it.
 */
template <typename Release>
void ReleaseInWindow(vtkWindow* w, vtkWeakPointer<vtkOpenGLRenderWindow>& current, Release release)
{
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(w);
  if (win && win == current.GetPointer())
  {
    win->MakeCurrent();
    if (win->IsCurrent())
    {
      release();
    }
    current = nullptr;
  }
}
}

#endif
