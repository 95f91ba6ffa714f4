// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapRefractionPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkShaderProgram.h"
#include "vtkSlicemapCount.h"
#include "vtkSlicemapDelegateFramebuffer.h"
#include "vtkSlicemapRefractionDec.h"
#include "vtkSlicemapRefractionImpl.h"
#include "vtkSlicemapRefractionSurfaceFS.h"
#include "vtkSlicemapRefractionSurfaceVS.h"
#include "vtkSlicemapRenderingInternals.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTextureUnitManager.h"
#include "vtkWeakPointer.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <cmath>
#include <vector>

using namespace vtkSlicemapRendering;

namespace
{
// Where the composite program's code comes from, for its error message.
const char* const CompositeFiles =
  "glsl/vtkSlicemapCount.glsl, vtkSlicemapRefractionDec.glsl and "
  "vtkSlicemapRefractionImpl.glsl in VTK's full-screen-quad shader";

// The actors that refract: those CasterInputs() takes (visible, with a
// vtkPolyDataMapper and points), closed by the caller's word.
std::vector<vtkActor*> CollectClosedActors(const std::vector<vtkWeakPointer<vtkActor>>& actors)
{
  std::vector<vtkActor*> glass;
  for (vtkActor* actor : actors)
  {
    if (!CasterInputs(actor).empty())
    {
      glass.push_back(actor);
    }
  }
  return glass;
}

// A predicate: the weak pointer refers to `actor`.
auto Is(vtkActor* actor)
{
  return [actor](const vtkWeakPointer<vtkActor>& a) { return a.Get() == actor; };
}

// The props of the render state other than the refractive actors.
std::vector<vtkProp*> BackgroundProps(const vtkRenderState* s, const std::vector<vtkActor*>& glass)
{
  std::vector<vtkProp*> rest;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* p = s->GetPropArray()[i];
    if (std::find(glass.begin(), glass.end(), p) == glass.end())
    {
      rest.push_back(p);
    }
  }
  return rest;
}

// The normalized device depths [zn, zf] of the bounds' corners (worldToClip
// row-major), padded; from the near plane on when a corner is behind the eye.
void DepthRange(const double worldToClip[16], const double bounds[6], double& zn, double& zf)
{
  double zlo = VTK_DOUBLE_MAX, zhi = -VTK_DOUBLE_MAX;
  bool behind = false;
  for (int c = 0; c < 8; ++c)
  {
    const double p[4] = { bounds[(c & 1) ? 1 : 0], bounds[(c & 2) ? 3 : 2], bounds[(c & 4) ? 5 : 4],
      1.0 };
    double q[4];
    vtkMatrix4x4::MultiplyPoint(worldToClip, p, q);
    if (q[3] <= 0)
    {
      behind = true;
      continue;
    }
    zlo = std::min(zlo, q[2] / q[3]);
    zhi = std::max(zhi, q[2] / q[3]);
  }
  if (behind || zlo > zhi)
  {
    zlo = -1.0;
    zhi = std::max(zhi, -1.0 + 1e-6);
  }
  const double pad = 1e-3 * (zhi - zlo) + 1e-7;
  zn = std::max(-1.0, zlo - pad);
  zf = std::min(1.0, zhi + pad);
}
}

struct vtkSlicemapRefractionPass::Internals
{
  // The refractive actors, weak: a mapper keeps the vtkOpenGLRenderPasses
  // that last drew it, so an actor may own a pass that owns this one.
  std::vector<vtkWeakPointer<vtkActor>> Actors;
  void PruneActors(); // those deleted elsewhere

  // GL objects, all in Window. Weak: it owns the renderer that owns this
  // pass (see UseRenderWindow).
  vtkWeakPointer<vtkOpenGLRenderWindow> Window;
  GeometryBuffer Geometry;
  unsigned int Slicemap = 0;
  int SlicemapSize[3] = { 0, 0, 0 };
  // the background (the delegate's scene without the refractive actors) and
  // the composite program over the viewport
  DelegateFramebuffer Background{ DelegateFramebuffer::DepthFormat::Float, true };
  vtkSmartPointer<vtkOpenGLFramebufferObject> VolumeFramebuffer;
  vtkSmartPointer<vtkTextureObject> VolumeTexture;
  // The surface pass: front (nearest) and back (farthest) surfaces' normals
  // and window depths, at the viewport's size, and their depth buffer.
  unsigned int SurfaceFBO = 0, SurfaceDepth = 0, Surfaces[2] = { 0, 0 };
  int SurfaceSize[2] = { 0, 0 };

  // The slicemap of this Render(), as FitSlicemap() fits it: columns are the
  // viewport's pixels (Background's Width x Height from X0, Y0), its Slices
  // slices span the normalized device depths [Zn, Zf].
  int Slices = 0;
  double Zn = -1.0, Zf = 1.0;
  double WorldToClip[16];   // the camera's composite projection, row-major
  double Projection[16];    // its projection alone
  double WorldToColumn[16]; // world to (column x, column y, slice)

  // The phases of Render(), in order.
  void FitSlicemap(vtkOpenGLRenderer* ren, int slices);
  bool BakeVolume(vtkOpenGLRenderWindow* win, std::string& error);
  bool RenderSurfaces(vtkOpenGLRenderWindow* win, std::string& error);
  int RenderBackground(vtkOpenGLRenderWindow* win, const vtkRenderState* s, vtkRenderPass* delegate,
    const std::vector<vtkActor*>& glass);
  vtkShaderProgram* BuildShaderCode(vtkOpenGLRenderWindow* win);
  void SetShaderParameters(
    vtkShaderProgram* program, vtkCamera* camera, const vtkSlicemapRefractionPass& pass);
  double Composite(vtkOpenGLRenderWindow* win, vtkShaderProgram* program, bool computeVolume);

  void ReadySurfaceTargets();
  double MeasureVolume(vtkOpenGLRenderWindow* win, vtkShaderProgram* program);
  void Release(vtkWindow* w);
  void Forget();
};

// The camera's matrices for the viewport, the actors' depth range and the
// world-to-column transform of NumberOfSlices slices over it.
void vtkSlicemapRefractionPass::Internals::FitSlicemap(vtkOpenGLRenderer* ren, int slices)
{
  this->Background.FitViewport(ren);
  const int w = this->Background.Width, h = this->Background.Height;
  this->Slices = slices;
  vtkCamera* camera = ren->GetActiveCamera();
  const double aspect = static_cast<double>(w) / h;
  double* P = this->WorldToClip;
  vtkMatrix4x4::DeepCopy(P, camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  vtkMatrix4x4::DeepCopy(this->Projection, camera->GetProjectionTransformMatrix(aspect, -1, 1));
  DepthRange(P, this->Geometry.Bounds, this->Zn, this->Zf);
  const double zn = this->Zn, zf = this->Zf;
  for (int k = 0; k < 4; ++k)
  {
    this->WorldToColumn[0 * 4 + k] = 0.5 * w * (P[0 * 4 + k] + P[3 * 4 + k]);
    this->WorldToColumn[1 * 4 + k] = 0.5 * h * (P[1 * 4 + k] + P[3 * 4 + k]);
    this->WorldToColumn[2 * 4 + k] = slices / (zf - zn) * (P[2 * 4 + k] - zn * P[3 * 4 + k]);
    this->WorldToColumn[3 * 4 + k] = P[3 * 4 + k];
  }
}

// The refractive actors' solid (XOR) slicemap, its texture resized first.
bool vtkSlicemapRefractionPass::Internals::BakeVolume(
  vtkOpenGLRenderWindow* win, std::string& error)
{
  const int size[3] = { this->Background.Width, this->Background.Height, this->Slices };
  if (!std::equal(size, size + 3, this->SlicemapSize))
  {
    if (this->Slicemap)
    {
      glDeleteTextures(1, &this->Slicemap);
    }
    this->Slicemap = CreateSlicemapTexture(size[0], size[1], size[2]);
    std::copy(size, size + 3, this->SlicemapSize);
  }
  return Bake(win, this->Geometry, this->WorldToColumn, size[0], size[1], size[2], true,
    { this->Slicemap }, error);
}

// The surface pass's framebuffer, float targets and depth buffer at the
// viewport's size.
void vtkSlicemapRefractionPass::Internals::ReadySurfaceTargets()
{
  if (!this->SurfaceFBO)
  {
    glGenFramebuffers(1, &this->SurfaceFBO);
    glGenRenderbuffers(1, &this->SurfaceDepth);
    glGenTextures(2, this->Surfaces);
  }
  if (this->SurfaceSize[0] == this->Background.Width &&
    this->SurfaceSize[1] == this->Background.Height)
  {
    return;
  }
  for (GLuint texture : this->Surfaces)
  {
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, this->Background.Width, this->Background.Height, 0,
      GL_RGBA, GL_FLOAT, nullptr);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, this->SurfaceDepth);
  glRenderbufferStorage(
    GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, this->Background.Width, this->Background.Height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  this->SurfaceSize[0] = this->Background.Width;
  this->SurfaceSize[1] = this->Background.Height;
}

// The surface pass: the refractive actors' interpolated normals and window
// depths, of the nearest surface (depth test LESS) into Surfaces[0] and of
// the farthest (GREATER) into Surfaces[1]; 'no surface' is depth 1 and 0.
bool vtkSlicemapRefractionPass::Internals::RenderSurfaces(
  vtkOpenGLRenderWindow* win, std::string& error)
{
  vtkShaderProgram* program = ReadyProgram(win, ShaderSource(vtkSlicemapRefractionSurfaceVS),
    std::string(), ShaderSource(vtkSlicemapRefractionSurfaceFS),
    "glsl/vtkSlicemapRefractionSurfaceVS.glsl, vtkSlicemapRefractionSurfaceFS.glsl", error);
  if (!program)
  {
    return false;
  }
  this->ReadySurfaceTargets();
  double centered[16]; // for points relative to the geometry's center
  std::copy(this->WorldToClip, this->WorldToClip + 16, centered);
  for (int row = 0; row < 4; ++row)
  {
    for (int k = 0; k < 3; ++k)
    {
      centered[row * 4 + 3] += this->WorldToClip[row * 4 + k] * this->Geometry.Center[k];
    }
  }
  float m[16];
  ToGL(centered, m);
  program->SetUniformMatrix4x4("worldToClip", m);
  RenderTarget target(win, this->SurfaceFBO, Combine::Replace);
  vtkOpenGLState* state = win->GetState();
  vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_TRUE);
  glFramebufferRenderbuffer(
    GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, this->SurfaceDepth);
  glBindVertexArray(this->Geometry.VAO);
  const GLuint buffers[2] = { this->Geometry.VBO, this->Geometry.NBO };
  for (GLuint location = 0; location < 2; ++location)
  {
    glBindBuffer(GL_ARRAY_BUFFER, buffers[location]);
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  this->Geometry.AttributeBound = false; // the bake binds its own position
  bool ok = true;
  for (int side = 0; side < 2 && ok; ++side)
  {
    if (!(ok = target.Attach(&this->Surfaces[side], 1, error)))
    {
      break;
    }
    const float none[4] = { 0, 0, 0, side == 0 ? 1.0f : 0.0f };
    const float depth = none[3];
    target.Clear(none);
    glClearBufferfv(GL_DEPTH, 0, &depth);
    state->vtkglDepthFunc(side == 0 ? GL_LESS : GL_GREATER);
    target.DrawTriangles(
      this->Background.Width, this->Background.Height, 0, this->Geometry.NumberOfTriangles * 3);
  }
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, 0);
  return ok && RenderTarget::CheckError("rendering the refractive surfaces", error);
}

// The scene without the refractive actors into the background's color and
// depth textures, by the delegate; returns the props it rendered.
int vtkSlicemapRefractionPass::Internals::RenderBackground(vtkOpenGLRenderWindow* win,
  const vtkRenderState* s, vtkRenderPass* delegate, const std::vector<vtkActor*>& glass)
{
  std::vector<vtkProp*> rest = BackgroundProps(s, glass);
  const int rendered = this->Background.Render(
    win, s->GetRenderer(), delegate, rest.data(), static_cast<int>(rest.size()));
  this->Background.Unbind(win);
  return rendered;
}

// The composite program (glsl/vtkSlicemapRefractionDec.glsl and
// vtkSlicemapRefractionImpl.glsl in VTK's full-screen-quad fragment shader),
// built on the first call, then readied; nullptr when it does not compile.
vtkShaderProgram* vtkSlicemapRefractionPass::Internals::BuildShaderCode(vtkOpenGLRenderWindow* win)
{
  std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
  vtkShaderProgram::Substitute(
    fs, "//VTK::FSQ::Decl", std::string(vtkSlicemapCount) + vtkSlicemapRefractionDec);
  vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl", vtkSlicemapRefractionImpl);
  return this->Background.ReadyQuad(win, fs);
}

// The composite's uniforms but its samplers and mode: the slicemap's
// geometry, the camera and the pass's optical settings.
void vtkSlicemapRefractionPass::Internals::SetShaderParameters(
  vtkShaderProgram* program, vtkCamera* camera, const vtkSlicemapRefractionPass& pass)
{
  const int w = this->Background.Width, h = this->Background.Height;
  double clipToWorld[16];
  vtkMatrix4x4::Invert(this->WorldToClip, clipToWorld);
  float m[16];
  ToGL(clipToWorld, m);
  program->SetUniformMatrix4x4("rfClipToWorld", m);
  ToGL(this->WorldToClip, m);
  program->SetUniformMatrix4x4("rfWorldToClip", m);
  const float size[2] = { static_cast<float>(w), static_cast<float>(h) };
  const float origin[2] = { static_cast<float>(this->Background.X0),
    static_cast<float>(this->Background.Y0) };
  program->SetUniform2f("rfSize", size);
  program->SetUniform2f("rfOrigin", origin);
  program->SetUniformi("rfSlices", this->Slices);
  program->SetUniformf("rfZn", static_cast<float>(this->Zn));
  program->SetUniformf("rfZf", static_cast<float>(this->Zf));
  program->SetUniform3f("rfEye", camera->GetPosition());
  program->SetUniform3f("rfViewDirection", camera->GetDirectionOfProjection());
  program->SetUniformi("rfParallel", camera->GetParallelProjection() ? 1 : 0);
  program->SetUniformf("rfEta", static_cast<float>(1.0 / pass.IndexOfRefraction));
  program->SetUniform3f("rfSigma", pass.AbsorptionCoefficient);
  program->SetUniform3f("rfSurface", pass.SurfaceColor);
  // a pixel's area at unit depth (perspective) or its area (parallel)
  const double* E = this->Projection;
  program->SetUniformf("rfPixelArea", static_cast<float>(4.0 / (w * h * E[0] * E[5])));
}

// The refracted scene over the viewport (rfMode 0), then with computeVolume
// the slicemap's volume (rfMode 1); returns the volume, 0 without.
double vtkSlicemapRefractionPass::Internals::Composite(
  vtkOpenGLRenderWindow* win, vtkShaderProgram* program, bool computeVolume)
{
  vtkOpenGLState* state = win->GetState();
  vtkTextureUnitManager* units = win->GetTextureUnitManager();
  const int slicemapUnit = units->Allocate();
  const int surfaceUnits[2] = { units->Allocate(), units->Allocate() };
  this->Background.ActivateTextures(program, "bgColor", "bgDepth");
  state->vtkglActiveTexture(GL_TEXTURE0 + slicemapUnit);
  glBindTexture(GL_TEXTURE_2D_ARRAY, this->Slicemap);
  for (int side = 0; side < 2; ++side)
  {
    state->vtkglActiveTexture(GL_TEXTURE0 + surfaceUnits[side]);
    glBindTexture(GL_TEXTURE_2D, this->Surfaces[side]);
  }
  program->SetUniformi("slicemap", slicemapUnit);
  program->SetUniformi("rfFrontSurface", surfaceUnits[0]);
  program->SetUniformi("rfBackSurface", surfaceUnits[1]);
  program->SetUniformi("rfMode", 0);
  this->Background.DrawOverViewport(win);
  const double volume = computeVolume ? this->MeasureVolume(win, program) : 0.0;
  for (int side = 0; side < 2; ++side)
  {
    state->vtkglActiveTexture(GL_TEXTURE0 + surfaceUnits[side]);
    glBindTexture(GL_TEXTURE_2D, 0);
    units->Free(surfaceUnits[side]);
  }
  state->vtkglActiveTexture(GL_TEXTURE0 + slicemapUnit);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  units->Free(slicemapUnit);
  this->Background.DeactivateTextures();
  return volume;
}

// The filled voxels' volume: each pixel's (rfMode 1) into a float texture,
// read back and summed. Called from Composite(), its textures bound.
double vtkSlicemapRefractionPass::Internals::MeasureVolume(
  vtkOpenGLRenderWindow* win, vtkShaderProgram* program)
{
  const int w = this->Background.Width, h = this->Background.Height;
  if (!this->VolumeFramebuffer)
  {
    this->VolumeFramebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->VolumeFramebuffer->SetContext(win);
    this->VolumeTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->VolumeTexture->SetContext(win);
    this->VolumeTexture->Allocate2D(w, h, 4, VTK_FLOAT);
  }
  this->VolumeTexture->Resize(w, h);
  vtkOpenGLState* state = win->GetState();
  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
  state->PushFramebufferBindings();
  this->VolumeFramebuffer->Bind();
  this->VolumeFramebuffer->AddColorAttachment(0, this->VolumeTexture);
  this->VolumeFramebuffer->ActivateDrawBuffers(1);
  this->VolumeFramebuffer->RemoveDepthAttachment();
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglViewport(0, 0, w, h);
  state->vtkglScissor(0, 0, w, h);
  const float zeroOrigin[2] = { 0.0f, 0.0f };
  program->SetUniform2f("rfOrigin", zeroOrigin);
  program->SetUniformi("rfMode", 1);
  this->Background.DrawQuad();
  std::vector<float> pixels(static_cast<size_t>(w) * h * 4);
  state->vtkglReadBuffer(GL_COLOR_ATTACHMENT0);
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, pixels.data());
  double volume = 0;
  for (size_t i = 0; i < pixels.size(); i += 4)
  {
    volume += pixels[i];
  }
  state->PopFramebufferBindings();
  return volume;
}

void vtkSlicemapRefractionPass::Internals::Release(vtkWindow* w)
{
  this->Geometry.Release();
  if (this->Slicemap)
  {
    glDeleteTextures(1, &this->Slicemap);
  }
  if (this->SurfaceFBO)
  {
    glDeleteFramebuffers(1, &this->SurfaceFBO);
    glDeleteRenderbuffers(1, &this->SurfaceDepth);
    glDeleteTextures(2, this->Surfaces);
  }
  this->Background.Release(w);
  if (this->VolumeTexture)
  {
    this->VolumeTexture->ReleaseGraphicsResources(w);
    this->VolumeFramebuffer->ReleaseGraphicsResources(w);
  }
  this->Forget();
}

// The GL objects dropped without GL calls of ours: the texture, framebuffer
// and quad objects were released by their window (VTK's resource callbacks)
// when its context went away.
void vtkSlicemapRefractionPass::Internals::Forget()
{
  this->Geometry.Forget();
  this->Slicemap = 0;
  std::fill(this->SlicemapSize, this->SlicemapSize + 3, 0);
  this->SurfaceFBO = this->SurfaceDepth = this->Surfaces[0] = this->Surfaces[1] = 0;
  this->SurfaceSize[0] = this->SurfaceSize[1] = 0;
  this->Background.Forget();
  this->VolumeTexture = nullptr;
  this->VolumeFramebuffer = nullptr;
}

vtkStandardNewMacro(vtkSlicemapRefractionPass);
vtkCxxSetObjectMacro(vtkSlicemapRefractionPass, DelegatePass, vtkRenderPass);

vtkSlicemapRefractionPass::vtkSlicemapRefractionPass()
  : Internal(new Internals)
{
  this->Internal->Geometry.WithNormals = true; // for the surface pass
  vtkNew<vtkRenderStepsPass> steps;
  this->SetDelegatePass(steps);
}

vtkSlicemapRefractionPass::~vtkSlicemapRefractionPass()
{
  if (this->Internal->Window)
  {
    this->ReleaseGraphicsResources(this->Internal->Window);
  }
  this->SetDelegatePass(nullptr);
}

void vtkSlicemapRefractionPass::Internals::PruneActors()
{
  this->Actors.erase(std::remove_if(this->Actors.begin(), this->Actors.end(),
                       [](const vtkWeakPointer<vtkActor>& a) { return !a.Get(); }),
    this->Actors.end());
}

void vtkSlicemapRefractionPass::AddActor(vtkActor* actor)
{
  auto& actors = this->Internal->Actors;
  this->Internal->PruneActors();
  if (actor && std::find_if(actors.begin(), actors.end(), Is(actor)) == actors.end())
  {
    actors.emplace_back(actor);
    this->Modified();
  }
}

void vtkSlicemapRefractionPass::RemoveActor(vtkActor* actor)
{
  auto& actors = this->Internal->Actors;
  this->Internal->PruneActors();
  const auto it = std::find_if(actors.begin(), actors.end(), Is(actor));
  if (actor && it != actors.end())
  {
    actors.erase(it);
    this->Modified();
  }
}

void vtkSlicemapRefractionPass::RemoveAllActors()
{
  this->Internal->Actors.clear();
  this->Modified();
}

int vtkSlicemapRefractionPass::GetNumberOfActors()
{
  this->Internal->PruneActors();
  return static_cast<int>(this->Internal->Actors.size());
}

vtkActor* vtkSlicemapRefractionPass::GetActor(int index)
{
  this->Internal->PruneActors();
  const auto& actors = this->Internal->Actors;
  return index >= 0 && index < static_cast<int>(actors.size()) ? actors[index].Get() : nullptr;
}

void vtkSlicemapRefractionPass::Render(const vtkRenderState* s)
{
  Internals& in = *this->Internal;
  this->NumberOfRenderedProps = 0;
  vtkOpenGLRenderWindow* win =
    StartRender(this, this->DelegatePass, s, in.Window, [&] { in.Forget(); });
  if (!win)
  {
    return;
  }
  auto* ren = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  auto renderWithoutRefraction = [&]
  {
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
  };
  const bool gl33 = CheckOpenGL33(this, win, "Refraction needs", "rendering without it");
  const std::vector<vtkActor*> glass = CollectClosedActors(this->Internal->Actors);
  if (!gl33 || glass.empty())
  {
    renderWithoutRefraction();
    return;
  }

  // 1. The refractive actors' solid slicemap along the view.
  win->MakeCurrent();
  in.Geometry.Update(glass, std::vector<int>(glass.size(), 0), std::vector<double>(1, 1.0));
  this->NumberOfRefractiveTriangles = in.Geometry.NumberOfTriangles;
  in.FitSlicemap(ren, this->NumberOfSlices);
  std::string error;
  if (!in.BakeVolume(win, error) || !in.RenderSurfaces(win, error))
  {
    vtkErrorMacro("Cannot build the refraction slicemap or surfaces: " << error << ".");
    renderWithoutRefraction();
    return;
  }

  // 2. The rest of the scene into color and depth textures.
  this->NumberOfRenderedProps = in.RenderBackground(win, s, this->DelegatePass, glass);

  // 3. Composite (and the volume) with one full-viewport program.
  vtkShaderProgram* program = in.BuildShaderCode(win);
  if (!program)
  {
    vtkErrorMacro("Could not build the refraction composite program ("
      << CompositeFiles << "; the log above names the failing line).");
    return;
  }
  in.SetShaderParameters(program, ren->GetActiveCamera(), *this);
  this->Volume = in.Composite(win, program, this->ComputeVolume);
}

void vtkSlicemapRefractionPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  vtkSlicemapRendering::ReleaseInWindow(
    w, this->Internal->Window, [&] { this->Internal->Release(w); });
}

void vtkSlicemapRefractionPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DelegatePass: " << this->DelegatePass << "\n";
  os << indent << "Actors: " << this->GetNumberOfActors() << "\n";
  os << indent << "NumberOfSlices: " << this->NumberOfSlices << "\n";
  os << indent << "AbsorptionCoefficient: " << this->AbsorptionCoefficient[0] << " "
     << this->AbsorptionCoefficient[1] << " " << this->AbsorptionCoefficient[2] << "\n";
  os << indent << "IndexOfRefraction: " << this->IndexOfRefraction << "\n";
  os << indent << "SurfaceColor: " << this->SurfaceColor[0] << " " << this->SurfaceColor[1] << " "
     << this->SurfaceColor[2] << "\n";
  os << indent << "ComputeVolume: " << this->ComputeVolume << "\n";
  os << indent << "Volume: " << this->Volume << "\n";
  os << indent << "NumberOfRefractiveTriangles: " << this->NumberOfRefractiveTriangles << "\n";
}
