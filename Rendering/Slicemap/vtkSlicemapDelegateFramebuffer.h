// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to RenderingSlicemap (not installed): what the render passes that
// draw the scene through a delegate into a framebuffer of their own share
// (vtkSlicemapShadowVolumePass, vtkSlicemapRefractionPass).
#ifndef vtkSlicemapDelegateFramebuffer_h
#define vtkSlicemapDelegateFramebuffer_h

#include "vtkSmartPointer.h"

#include <memory>
#include <string>

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkProp;
class vtkRenderPass;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace vtkSlicemapRendering
{
/**
 * The scene as a pass's delegate renders it into a framebuffer of the
 * pass's own, at the size of the renderer's viewport: a color texture
 * (RGBA8) and a depth texture (32-bit float, or depth and stencil for a pass
 * that counts in the stencil), made in the first window Render() is called
 * with and resized with the viewport; and a program over VTK's full-screen
 * quad that puts a result computed from them onto the viewport. All its GL
 * objects live in that one window: Release() there, or Forget() them when
 * the window's context is gone.
 */
class DelegateFramebuffer
{
public:
  enum class DepthFormat
  {
    Float,       // a GL_DEPTH_COMPONENT32F texture
    WithStencil, // a GL_DEPTH24_STENCIL8 texture, attached as depth and stencil
  };

  /// `linearColor`: the color texture filtered linearly and clamped to its
  /// edges (for a pass that samples it between pixels), else nearest.
  DelegateFramebuffer(DepthFormat depth, bool linearColor);
  ~DelegateFramebuffer();
  DelegateFramebuffer(const DelegateFramebuffer&) = delete;
  DelegateFramebuffer& operator=(const DelegateFramebuffer&) = delete;

  /// The renderer's viewport (its tiled size and origin in the window):
  /// the size of the textures and where DrawOverViewport() draws.
  void FitViewport(vtkRenderer* ren);
  int Width = 0, Height = 0, X0 = 0, Y0 = 0;

  /**
   * Bind the framebuffer (its textures readied at the viewport's size) and
   * render `delegate` with the renderer's props [props, props + count) into
   * it; returns the props rendered. The framebuffer stays bound, with its
   * full size as viewport and scissor (a delegate may leave another: VTK
   * 9.1's camera pass restores the viewport it found, 1x1 on a window's
   * first frame), until Unbind() restores the bindings found.
   */
  int Render(vtkOpenGLRenderWindow* win, vtkRenderer* ren, vtkRenderPass* delegate, vtkProp** props,
    int count);
  void Unbind(vtkOpenGLRenderWindow* win);

  /**
   * The quad program of `fragmentShader` with VTK's full-screen-quad vertex
   * shader: built on the first call, then readied; nullptr when it does not
   * compile (VTK logs the source and GL's log).
   */
  vtkShaderProgram* ReadyQuad(vtkOpenGLRenderWindow* win, const std::string& fragmentShader);

  /// The color and depth textures on texture units, named to `program` as
  /// its samplers `colorSampler` and `depthSampler`; DeactivateTextures() after.
  void ActivateTextures(
    vtkShaderProgram* program, const char* colorSampler, const char* depthSampler);
  void DeactivateTextures();

  /// The quad over the viewport with blending off and every fragment's depth
  /// written (test GL_ALWAYS), VTK's state restored after.
  void DrawOverViewport(vtkOpenGLRenderWindow* win);

  /// The quad alone, in the current state (another target, another viewport).
  void DrawQuad();

  void Release(vtkWindow* w);
  void Forget();

private:
  void ReadyTargets(vtkOpenGLRenderWindow* win);

  DepthFormat Depth;
  bool LinearColor;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> ColorTexture;
  vtkSmartPointer<vtkTextureObject> DepthTexture;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
};
}

#endif
