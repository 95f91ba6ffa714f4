#include "vtkSlicemapRefractionPass.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkShaderProgram.h"
#include "vtkSlicemapCount.h"
#include "vtkSlicemapRefractionDec.h"
#include "vtkSlicemapRefractionImpl.h"
#include "vtkSlicemapRenderingInternals.h"
#include "vtkTextureObject.h"
#include "vtkTextureUnitManager.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <cmath>
#include <vector>

using namespace vtkSlicemapRendering;

struct vtkSlicemapRefractionPass::Internals
{
  vtkSmartPointer<vtkOpenGLRenderWindow> Window;
  GeometryBuffer Geometry;
  unsigned int Slicemap = 0;
  int SlicemapSize[3] = { 0, 0, 0 };
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> Color;
  vtkSmartPointer<vtkTextureObject> Depth;
  vtkSmartPointer<vtkOpenGLFramebufferObject> VolumeFramebuffer;
  vtkSmartPointer<vtkTextureObject> VolumeTexture;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;

  void Release(vtkWindow* w)
  {
    this->Geometry.Release();
    if (this->Slicemap)
    {
      glDeleteTextures(1, &this->Slicemap);
    }
    this->Slicemap = 0;
    std::fill(this->SlicemapSize, this->SlicemapSize + 3, 0);
    for (vtkTextureObject* t : { this->Color.Get(), this->Depth.Get(), this->VolumeTexture.Get() })
    {
      if (t)
      {
        t->ReleaseGraphicsResources(w);
      }
    }
    for (vtkOpenGLFramebufferObject* f : { this->Framebuffer.Get(), this->VolumeFramebuffer.Get() })
    {
      if (f)
      {
        f->ReleaseGraphicsResources(w);
      }
    }
    this->Color = this->Depth = this->VolumeTexture = nullptr;
    this->Framebuffer = this->VolumeFramebuffer = nullptr;
    this->Quad.reset();
  }
};

vtkStandardNewMacro(vtkSlicemapRefractionPass);
vtkCxxSetObjectMacro(vtkSlicemapRefractionPass, DelegatePass, vtkRenderPass);

vtkSlicemapRefractionPass::vtkSlicemapRefractionPass()
  : Internal(new Internals)
{
  this->Actors = vtkActorCollection::New();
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
  this->Actors->Delete();
}

void vtkSlicemapRefractionPass::AddActor(vtkActor* actor)
{
  if (actor && !this->Actors->IsItemPresent(actor))
  {
    this->Actors->AddItem(actor);
    this->Modified();
  }
}

void vtkSlicemapRefractionPass::RemoveActor(vtkActor* actor)
{
  if (actor && this->Actors->IsItemPresent(actor))
  {
    this->Actors->RemoveItem(actor);
    this->Modified();
  }
}

void vtkSlicemapRefractionPass::RemoveAllActors()
{
  this->Actors->RemoveAllItems();
  this->Modified();
}

vtkActorCollection* vtkSlicemapRefractionPass::GetActors()
{
  return this->Actors;
}

void vtkSlicemapRefractionPass::Render(const vtkRenderState* s)
{
  Internals& in = *this->Internal;
  this->NumberOfRenderedProps = 0;
  if (!this->DelegatePass)
  {
    vtkWarningMacro("No delegate pass: nothing is rendered.");
    return;
  }
  auto* ren = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  vtkOpenGLRenderWindow* win = vtkSlicemapRendering::UseRenderWindow(this, ren, in.Window);
  if (!win)
  {
    vtkErrorMacro("The renderer must be a vtkOpenGLRenderer in a vtkOpenGLRenderWindow.");
    return;
  }
  int major = 0, minor = 0;
  win->GetOpenGLVersion(major, minor);
  std::vector<vtkActor*> glass;
  vtkCollectionSimpleIterator it;
  this->Actors->InitTraversal(it);
  while (vtkActor* actor = this->Actors->GetNextActor(it))
  {
    if (CasterInput(actor))
    {
      glass.push_back(actor);
    }
  }
  if (major * 10 + minor < 33 || glass.empty())
  {
    if (major * 10 + minor < 33)
    {
      vtkErrorMacro("Refraction needs OpenGL 3.3; this context offers " << major << "." << minor
                                                                        << ": rendering without it.");
    }
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }

  // 1. The refractive actors' solid slicemap along the view: columns are the
  // viewport's pixels, slices span the actors' depth range.
  win->MakeCurrent();
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  in.Geometry.Update(glass, std::vector<int>(glass.size(), 0), std::vector<double>(1, 1.0));
  this->NumberOfRefractiveTriangles = in.Geometry.NumberOfTriangles;
  vtkCamera* camera = ren->GetActiveCamera();
  const double aspect = static_cast<double>(w) / h;
  double P[16], E[16];
  vtkMatrix4x4::DeepCopy(P, camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  vtkMatrix4x4::DeepCopy(E, camera->GetProjectionTransformMatrix(aspect, -1, 1));
  double zlo = VTK_DOUBLE_MAX, zhi = -VTK_DOUBLE_MAX;
  bool behind = false;
  for (int c = 0; c < 8; ++c)
  {
    const double p[4] = { in.Geometry.Bounds[(c & 1) ? 1 : 0], in.Geometry.Bounds[(c & 2) ? 3 : 2],
      in.Geometry.Bounds[(c & 4) ? 5 : 4], 1.0 };
    double q[4];
    vtkMatrix4x4::MultiplyPoint(P, p, q);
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
  const double zn = std::max(-1.0, zlo - pad), zf = std::min(1.0, zhi + pad);
  const int ns = this->NumberOfSlices;
  double toColumn[16];
  for (int k = 0; k < 4; ++k)
  {
    toColumn[0 * 4 + k] = 0.5 * w * (P[0 * 4 + k] + P[3 * 4 + k]);
    toColumn[1 * 4 + k] = 0.5 * h * (P[1 * 4 + k] + P[3 * 4 + k]);
    toColumn[2 * 4 + k] = ns / (zf - zn) * (P[2 * 4 + k] - zn * P[3 * 4 + k]);
    toColumn[3 * 4 + k] = P[3 * 4 + k];
  }
  if (in.SlicemapSize[0] != w || in.SlicemapSize[1] != h || in.SlicemapSize[2] != ns)
  {
    if (in.Slicemap)
    {
      glDeleteTextures(1, &in.Slicemap);
    }
    in.Slicemap = CreateSlicemapTexture(w, h, ns);
    in.SlicemapSize[0] = w;
    in.SlicemapSize[1] = h;
    in.SlicemapSize[2] = ns;
  }
  std::string error;
  if (!Bake(win, in.Geometry, toColumn, w, h, ns, true, { in.Slicemap }, error))
  {
    vtkErrorMacro("Cannot build the refraction slicemap: " << error << ".");
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }

  // 2. The rest of the scene into color and depth textures.
  if (!in.Framebuffer)
  {
    in.Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    in.Framebuffer->SetContext(win);
    in.Color = vtkSmartPointer<vtkTextureObject>::New();
    in.Color->SetContext(win);
    in.Color->SetMinificationFilter(vtkTextureObject::Linear);
    in.Color->SetMagnificationFilter(vtkTextureObject::Linear);
    in.Color->SetWrapS(vtkTextureObject::ClampToEdge);
    in.Color->SetWrapT(vtkTextureObject::ClampToEdge);
    in.Color->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
    in.Depth = vtkSmartPointer<vtkTextureObject>::New();
    in.Depth->SetContext(win);
    in.Depth->AllocateDepth(w, h, vtkTextureObject::Float32);
  }
  in.Color->Resize(w, h);
  in.Depth->Resize(w, h);
  std::vector<vtkProp*> rest;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* p = s->GetPropArray()[i];
    if (std::find(glass.begin(), glass.end(), p) == glass.end())
    {
      rest.push_back(p);
    }
  }
  vtkRenderState background(ren);
  background.SetPropArrayAndCount(rest.data(), static_cast<int>(rest.size()));
  background.SetFrameBuffer(in.Framebuffer);
  vtkOpenGLState* state = win->GetState();
  state->PushFramebufferBindings();
  in.Framebuffer->Bind();
  in.Framebuffer->AddColorAttachment(0, in.Color);
  in.Framebuffer->ActivateDrawBuffers(1);
  in.Framebuffer->AddDepthAttachment(in.Depth);
  in.Framebuffer->StartNonOrtho(w, h);
  this->DelegatePass->Render(&background);
  this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
  state->PopFramebufferBindings();

  // 3. Composite (and the volume) with one full-viewport program.
  if (!in.Quad)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(
      fs, "//VTK::FSQ::Decl", std::string(vtkSlicemapCount) + vtkSlicemapRefractionDec);
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl", vtkSlicemapRefractionImpl);
    in.Quad.reset(new vtkOpenGLQuadHelper(
      win, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), ""));
  }
  else
  {
    win->GetShaderCache()->ReadyShaderProgram(in.Quad->Program);
  }
  vtkShaderProgram* program = in.Quad->Program;
  if (!program || !program->GetCompiled())
  {
    vtkErrorMacro("Could not build the refraction composite program (glsl/vtkSlicemapCount.glsl, "
                  "vtkSlicemapRefractionDec.glsl and vtkSlicemapRefractionImpl.glsl in VTK's "
                  "full-screen-quad shader; the log above names the failing line).");
    return;
  }
  double clipToWorld[16];
  vtkMatrix4x4::Invert(P, clipToWorld);
  float m[16];
  ToGL(clipToWorld, m);
  program->SetUniformMatrix4x4("rfClipToWorld", m);
  ToGL(P, m);
  program->SetUniformMatrix4x4("rfWorldToClip", m);
  const float size[2] = { static_cast<float>(w), static_cast<float>(h) };
  const float origin[2] = { static_cast<float>(x0), static_cast<float>(y0) };
  program->SetUniform2f("rfSize", size);
  program->SetUniform2f("rfOrigin", origin);
  program->SetUniformi("rfSlices", ns);
  program->SetUniformf("rfZn", static_cast<float>(zn));
  program->SetUniformf("rfZf", static_cast<float>(zf));
  program->SetUniform3f("rfEye", camera->GetPosition());
  program->SetUniform3f("rfViewDirection", camera->GetDirectionOfProjection());
  program->SetUniformi("rfParallel", camera->GetParallelProjection() ? 1 : 0);
  program->SetUniformf("rfEta", static_cast<float>(1.0 / this->IndexOfRefraction));
  program->SetUniform3f("rfSigma", this->AbsorptionCoefficient);
  program->SetUniform3f("rfSurface", this->SurfaceColor);
  // a pixel's area at unit depth (perspective) or its area (parallel)
  program->SetUniformf("rfPixelArea", static_cast<float>(4.0 / (w * h * E[0] * E[5])));
  vtkTextureUnitManager* units = win->GetTextureUnitManager();
  const int slicemapUnit = units->Allocate();
  in.Color->Activate();
  in.Depth->Activate();
  state->vtkglActiveTexture(GL_TEXTURE0 + slicemapUnit);
  glBindTexture(GL_TEXTURE_2D_ARRAY, in.Slicemap);
  program->SetUniformi("bgColor", in.Color->GetTextureUnit());
  program->SetUniformi("bgDepth", in.Depth->GetTextureUnit());
  program->SetUniformi("slicemap", slicemapUnit);
  {
    vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
    state->vtkglDisable(GL_BLEND);
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_ALWAYS);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglViewport(x0, y0, w, h);
    state->vtkglScissor(x0, y0, w, h);
    program->SetUniformi("rfMode", 0);
    in.Quad->Render();

    this->Volume = 0;
    if (this->ComputeVolume)
    {
      if (!in.VolumeFramebuffer)
      {
        in.VolumeFramebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
        in.VolumeFramebuffer->SetContext(win);
        in.VolumeTexture = vtkSmartPointer<vtkTextureObject>::New();
        in.VolumeTexture->SetContext(win);
        in.VolumeTexture->Allocate2D(w, h, 4, VTK_FLOAT);
      }
      in.VolumeTexture->Resize(w, h);
      state->PushFramebufferBindings();
      in.VolumeFramebuffer->Bind();
      in.VolumeFramebuffer->AddColorAttachment(0, in.VolumeTexture);
      in.VolumeFramebuffer->ActivateDrawBuffers(1);
      in.VolumeFramebuffer->RemoveDepthAttachment();
      state->vtkglDisable(GL_DEPTH_TEST);
      state->vtkglViewport(0, 0, w, h);
      state->vtkglScissor(0, 0, w, h);
      const float zeroOrigin[2] = { 0.0f, 0.0f };
      program->SetUniform2f("rfOrigin", zeroOrigin);
      program->SetUniformi("rfMode", 1);
      in.Quad->Render();
      std::vector<float> pixels(static_cast<size_t>(w) * h * 4);
      state->vtkglReadBuffer(GL_COLOR_ATTACHMENT0);
      state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
      glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, pixels.data());
      double volume = 0;
      for (size_t i = 0; i < pixels.size(); i += 4)
      {
        volume += pixels[i];
      }
      this->Volume = volume;
      state->PopFramebufferBindings();
    }
  }
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  units->Free(slicemapUnit);
  in.Color->Deactivate();
  in.Depth->Deactivate();
}

void vtkSlicemapRefractionPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  vtkSlicemapRendering::ReleaseInWindow(w, this->Internal->Window, [&] { this->Internal->Release(w); });
}

void vtkSlicemapRefractionPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DelegatePass: " << this->DelegatePass << "\n";
  os << indent << "Actors: " << this->Actors->GetNumberOfItems() << "\n";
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
