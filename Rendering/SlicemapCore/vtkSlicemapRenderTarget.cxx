// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapRenderTarget.h"

#include "vtkOpenGLRenderWindow.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>

namespace vtkSlicemapRendering
{
TargetLimits QueryTargetLimits()
{
  GLint maxTexture = 0, maxDrawBuffers = 0, maxColorAttachments = 0, maxLayers = 0;
  GLint maxViewport[2] = { 0, 0 };
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  glGetIntegerv(GL_MAX_DRAW_BUFFERS, &maxDrawBuffers);
  glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &maxColorAttachments);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);
  TargetLimits limits;
  limits.MaximumTileSize = std::min<int>({ maxTexture, maxViewport[0], maxViewport[1] });
  limits.TargetsPerPass = std::min<int>({ MaxTargetsPerPass, maxDrawBuffers, maxColorAttachments });
  limits.MaximumAttachments = maxColorAttachments;
  limits.MaximumLayers = maxLayers;
  return limits;
}

std::vector<SlicePass> SlicePasses(int slices, int targetsPerPass)
{
  std::vector<SlicePass> passes;
  const int slicesPerPass = targetsPerPass * SlicesPerTarget;
  for (int first = 0; first < slices && slicesPerPass > 0; first += slicesPerPass)
  {
    SlicePass pass;
    pass.FirstSlice = first;
    pass.Slices = std::min(slicesPerPass, slices - first);
    pass.Targets = (pass.Slices + SlicesPerTarget - 1) / SlicesPerTarget;
    passes.push_back(pass);
  }
  return passes;
}

std::vector<Tile> Tiles(int width, int height, int maximumSide, double bytesPerPixel, double budget)
{
  int tileW = std::min(width, maximumSide);
  int tileH = std::min(height, maximumSide);
  while (static_cast<double>(tileW) * tileH * bytesPerPixel > budget && std::max(tileW, tileH) > 1)
  {
    (tileW >= tileH ? tileW : tileH) = (std::max(tileW, tileH) + 1) / 2;
  }
  std::vector<Tile> tiles;
  for (int y = 0; y < height && tileH > 0; y += tileH)
  {
    for (int x = 0; x < width && tileW > 0; x += tileW)
    {
      tiles.push_back({ x, y, std::min(tileW, width - x), std::min(tileH, height - y) });
    }
  }
  return tiles;
}

RenderTarget::RenderTarget(vtkOpenGLRenderWindow* window, unsigned int fbo, Combine combine)
  : State(window->GetState())
  , Viewport(State)
  , ColorMask(State)
  , Scissor(State, GL_SCISSOR_TEST)
  , ScissorBox(State)
  , Depth(State, GL_DEPTH_TEST)
  , Blend(State, GL_BLEND)
  , Cull(State, GL_CULL_FACE)
  , Mode(combine)
{
  GLint maxColorAttachments = 0;
  glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &maxColorAttachments);
  this->MaximumAttachments = std::min<int>(maxColorAttachments, MaxTargetsPerPass);
  this->State->PushFramebufferBindings();
  this->State->vtkglDisable(GL_SCISSOR_TEST); // VTK may leave it on: every bit would read 0
  this->State->vtkglDisable(GL_DEPTH_TEST);
  this->State->vtkglDisable(GL_CULL_FACE);
  this->State->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  this->State->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
  this->State->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  this->State->vtkglBindFramebuffer(GL_FRAMEBUFFER, fbo);
  if (combine == Combine::Min)
  {
    this->State->vtkglEnable(GL_BLEND);
    this->State->vtkglBlendEquation(GL_MIN); // (near, -far): both minimized
    glDisable(GL_COLOR_LOGIC_OP);            // the logic op would replace blending
  }
  else
  {
    this->State->vtkglDisable(GL_BLEND);
    if (combine == Combine::Replace)
    {
      glDisable(GL_COLOR_LOGIC_OP);
    }
    else
    {
      glEnable(GL_COLOR_LOGIC_OP);
      glLogicOp(combine == Combine::Xor ? GL_XOR : GL_OR);
    }
  }
}

RenderTarget::~RenderTarget()
{
  if (this->Mode == Combine::Min)
  {
    this->State->vtkglBlendEquation(GL_FUNC_ADD);
  }
  else
  {
    glDisable(GL_COLOR_LOGIC_OP);
  }
  glBindVertexArray(0);
  this->State->PopFramebufferBindings();
}

bool RenderTarget::Attach(const unsigned int* textures, int count, std::string& error)
{
  for (int t = 0; t < count; ++t)
  {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + t, GL_TEXTURE_2D, textures[t], 0);
  }
  return this->Complete(count, error);
}

bool RenderTarget::AttachLayers(
  unsigned int arrayTexture, int firstLayer, int count, std::string& error)
{
  for (int t = 0; t < count; ++t)
  {
    glFramebufferTextureLayer(
      GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + t, arrayTexture, 0, firstLayer + t);
  }
  return this->Complete(count, error);
}

bool RenderTarget::AttachNone(int width, int height, std::string& error)
{
  glFramebufferParameteri(GL_FRAMEBUFFER, GL_FRAMEBUFFER_DEFAULT_WIDTH, width);
  glFramebufferParameteri(GL_FRAMEBUFFER, GL_FRAMEBUFFER_DEFAULT_HEIGHT, height);
  return this->Complete(0, error);
}

// Detach the targets from `count` on, draw into the first `count`.
bool RenderTarget::Complete(int count, std::string& error)
{
  for (int t = count; t < this->MaximumAttachments; ++t)
  {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + t, GL_TEXTURE_2D, 0, 0);
  }
  GLenum buffers[MaxTargetsPerPass];
  for (int t = 0; t < count; ++t)
  {
    buffers[t] = GL_COLOR_ATTACHMENT0 + t;
  }
  this->State->vtkglDrawBuffers(count, buffers);
  this->Attached = count;
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
  {
    error = "the slicemap framebuffer (" + std::to_string(count) +
      " render targets) is incomplete on this GL implementation";
    return false;
  }
  return true;
}

void RenderTarget::Clear()
{
  const GLuint zero[4] = { 0, 0, 0, 0 };
  for (int t = 0; t < this->Attached; ++t)
  {
    glClearBufferuiv(GL_COLOR, t, zero);
  }
}

void RenderTarget::Clear(const float value[4])
{
  for (int t = 0; t < this->Attached; ++t)
  {
    glClearBufferfv(GL_COLOR, t, value);
  }
}

void RenderTarget::DrawTriangles(int width, int height, vtkIdType first, vtkIdType count)
{
  this->State->vtkglViewport(0, 0, width, height);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count), GL_UNSIGNED_INT,
    reinterpret_cast<const void*>(first * sizeof(unsigned int)));
}

void RenderTarget::DrawPoints(int width, int height, vtkIdType count)
{
  this->State->vtkglViewport(0, 0, width, height);
  this->State->vtkglPointSize(1.0f);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(count));
}

void RenderTarget::Read(
  int t, int x, int y, int width, int height, unsigned int format, unsigned int type, void* out)
{
  this->State->vtkglReadBuffer(GL_COLOR_ATTACHMENT0 + t);
  glReadPixels(x, y, width, height, format, type, out);
}

void RenderTarget::Restrict(int x, int y, int width, int height)
{
  this->State->vtkglScissor(x, y, width, height);
  this->State->vtkglEnable(GL_SCISSOR_TEST);
}

bool RenderTarget::CheckError(const char* what, std::string& error)
{
  const GLenum code = glGetError();
  if (code == GL_NO_ERROR)
  {
    return true;
  }
  error = "OpenGL error " + std::to_string(code) + " while " + what;
  return false;
}
}
