// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapDelegateFramebuffer.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderPass.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

namespace vtkSlicemapRendering
{
DelegateFramebuffer::DelegateFramebuffer(DepthFormat depth, bool linearColor)
  : Depth(depth)
  , LinearColor(linearColor)
{
}

DelegateFramebuffer::~DelegateFramebuffer() = default;

void DelegateFramebuffer::FitViewport(vtkRenderer* ren)
{
  ren->GetTiledSizeAndOrigin(&this->Width, &this->Height, &this->X0, &this->Y0);
}

// The framebuffer and its textures, made on the first call, at the viewport's size.
void DelegateFramebuffer::ReadyTargets(vtkOpenGLRenderWindow* win)
{
  if (!this->Framebuffer)
  {
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(win);
    this->ColorTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->ColorTexture->SetContext(win);
    if (this->LinearColor)
    {
      this->ColorTexture->SetMinificationFilter(vtkTextureObject::Linear);
      this->ColorTexture->SetMagnificationFilter(vtkTextureObject::Linear);
      this->ColorTexture->SetWrapS(vtkTextureObject::ClampToEdge);
      this->ColorTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    }
    this->ColorTexture->Allocate2D(this->Width, this->Height, 4, VTK_UNSIGNED_CHAR);
    this->DepthTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->DepthTexture->SetContext(win);
    if (this->Depth == DepthFormat::WithStencil)
    {
      this->DepthTexture->AllocateDepthStencil(this->Width, this->Height);
    }
    else
    {
      this->DepthTexture->AllocateDepth(this->Width, this->Height, vtkTextureObject::Float32);
    }
  }
  this->ColorTexture->Resize(this->Width, this->Height);
  this->DepthTexture->Resize(this->Width, this->Height);
}

int DelegateFramebuffer::Render(
  vtkOpenGLRenderWindow* win, vtkRenderer* ren, vtkRenderPass* delegate, vtkProp** props, int count)
{
  this->ReadyTargets(win);
  vtkRenderState scene(ren);
  scene.SetPropArrayAndCount(props, count);
  scene.SetFrameBuffer(this->Framebuffer);
  vtkOpenGLState* state = win->GetState();
  state->PushFramebufferBindings();
  this->Framebuffer->Bind();
  this->Framebuffer->AddColorAttachment(0, this->ColorTexture);
  this->Framebuffer->ActivateDrawBuffers(1);
  this->Framebuffer->AddDepthAttachment(this->DepthTexture);
  if (this->Depth == DepthFormat::WithStencil)
  {
    // VTK 9.1 attaches a depth texture as depth only
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D,
      this->DepthTexture->GetHandle(), 0);
  }
  this->Framebuffer->StartNonOrtho(this->Width, this->Height);
  // The renderer's background and a cleared depth: a delegate without a
  // camera pass of its own (ParaView's vtkPVDefaultPass, after the camera
  // pass outside) would draw into what the framebuffer held.
  ren->Clear();
  delegate->Render(&scene);
  state->vtkglViewport(0, 0, this->Width, this->Height);
  state->vtkglScissor(0, 0, this->Width, this->Height);
  return delegate->GetNumberOfRenderedProps();
}

void DelegateFramebuffer::Unbind(vtkOpenGLRenderWindow* win)
{
  win->GetState()->PopFramebufferBindings();
}

vtkShaderProgram* DelegateFramebuffer::ReadyQuad(
  vtkOpenGLRenderWindow* win, const std::string& fragmentShader)
{
  if (!this->Quad)
  {
    this->Quad.reset(new vtkOpenGLQuadHelper(win,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fragmentShader.c_str(),
      ""));
  }
  else
  {
    win->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  vtkShaderProgram* program = this->Quad->Program;
  return program && program->GetCompiled() ? program : nullptr;
}

void DelegateFramebuffer::ActivateTextures(
  vtkShaderProgram* program, const char* colorSampler, const char* depthSampler)
{
  this->ColorTexture->Activate();
  this->DepthTexture->Activate();
  program->SetUniformi(colorSampler, this->ColorTexture->GetTextureUnit());
  program->SetUniformi(depthSampler, this->DepthTexture->GetTextureUnit());
}

void DelegateFramebuffer::DeactivateTextures()
{
  this->ColorTexture->Deactivate();
  this->DepthTexture->Deactivate();
}

void DelegateFramebuffer::DrawOverViewport(vtkOpenGLRenderWindow* win)
{
  vtkOpenGLState* state = win->GetState();
  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
  state->vtkglDisable(GL_BLEND);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_ALWAYS);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglViewport(this->X0, this->Y0, this->Width, this->Height);
  state->vtkglScissor(this->X0, this->Y0, this->Width, this->Height);
  this->Quad->Render();
}

void DelegateFramebuffer::DrawQuad()
{
  this->Quad->Render();
}

void DelegateFramebuffer::Release(vtkWindow* w)
{
  for (vtkTextureObject* t : { this->ColorTexture.Get(), this->DepthTexture.Get() })
  {
    if (t)
    {
      t->ReleaseGraphicsResources(w);
    }
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(w);
  }
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(w);
  }
  this->Forget();
}

void DelegateFramebuffer::Forget()
{
  this->ColorTexture = this->DepthTexture = nullptr;
  this->Framebuffer = nullptr;
  this->Quad.reset();
}
}
