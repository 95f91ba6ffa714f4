// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapShadowVolumePass.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPolyData.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkShaderProgram.h"
#include "vtkSlicemapDelegateFramebuffer.h"
#include "vtkSlicemapGPUVoxelizer.h"
#include "vtkSlicemapRenderingInternals.h"
#include "vtkSlicemapShadowVolumeCopyFS.h"
#include "vtkSlicemapShadowVolumeFS.h"
#include "vtkSlicemapShadowVolumeVS.h"
#include "vtkSlicemapShadowVolumes.h"
#include "vtkSlicemapTransmittancePass.h"
#include "vtkWeakPointer.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#ifndef GL_FRAGMENT_SHADER_INVOCATIONS_ARB
#define GL_FRAGMENT_SHADER_INVOCATIONS_ARB 0x82F4
#endif

using namespace vtkSlicemapShadowVolumes;

namespace
{
const char* const ProgramFiles =
  "glsl/vtkSlicemapShadowVolumeVS.glsl and glsl/vtkSlicemapShadowVolumeFS.glsl";

// The stencil bit that marks receiver pixels; the volumes count in the others.
const unsigned int ReceiverBit = 0x80;

// The light whose shadows are drawn: the first switched-on one that is not
// positional, among those carrying vtkSlicemapTransmittancePass::SHADOWING_LIGHT()
// if some do (nullptr if none); `positional` tells whether one was skipped.
vtkLight* ShadowLight(vtkRenderer* ren, bool& positional)
{
  auto keyed = [](vtkLight* light)
  {
    vtkInformation* info = light->GetInformation();
    return info && info->Has(vtkSlicemapTransmittancePass::SHADOWING_LIGHT());
  };
  std::vector<vtkLight*> candidates, tagged;
  vtkCollectionSimpleIterator it;
  vtkLightCollection* lights = ren->GetLights();
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch())
    {
      (keyed(light) ? tagged : candidates).push_back(light);
    }
  }
  positional = false;
  for (vtkLight* light : tagged.empty() ? candidates : tagged)
  {
    if (!light->GetPositional())
    {
      return light;
    }
    positional = true;
  }
  return nullptr;
}

// The renderer's actors that carry `key` (and that CasterInputs() takes);
// all of them, not only the render state's: VTK's frustum culler leaves out
// props outside the view, whose shadows may still fall into it.
std::vector<vtkActor*> ActorsWithKey(vtkRenderer* ren, vtkInformationIntegerKey* key)
{
  std::vector<vtkActor*> found;
  vtkActorCollection* actors = ren->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    vtkInformation* keys = actor->GetPropertyKeys();
    if (keys && keys->Has(key) && !vtkSlicemapRendering::CasterInputs(actor).empty())
    {
      found.push_back(actor);
    }
  }
  return found;
}

bool HasExtension(const char* name)
{
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i)
  {
    const char* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, i));
    if (e && std::strcmp(e, name) == 0)
    {
      return true;
    }
  }
  return false;
}

// An actor's mesh is rebuilt when its input, the input's time or its matrix change.
std::vector<double> MeshSignature(vtkActor* actor, const std::vector<vtkPolyData*>& inputs)
{
  std::vector<double> signature;
  for (vtkPolyData* pd : inputs)
  {
    signature.push_back(static_cast<double>(reinterpret_cast<uintptr_t>(pd)));
    signature.push_back(static_cast<double>(pd->GetMTime()));
  }
  const double* m = actor->GetMatrix()->GetData();
  signature.insert(signature.end(), m, m + 16);
  return signature;
}

// The full-viewport quad in clip space (two triangles), for the darkening.
const float ViewportQuad[24] = { -1, -1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1, -1, -1, 0, 1, 1, 1, 0, 1,
  -1, 1, 0, 1 };
}

struct vtkSlicemapShadowVolumePass::Internals
{
  // GL objects, all in Window (weak: see vtkSlicemapRendering::UseRenderWindow).
  vtkWeakPointer<vtkOpenGLRenderWindow> Window;
  vtkNew<vtkSlicemapGPUVoxelizer> Voxelizer;
  unsigned int VAO = 0, VBO = 0;
  unsigned int Queries[2] = { 0, 0 }; // samples passed, fragment shader invocations
  int PipelineStatistics = -1;        // the context has the query (-1: not asked yet)

  struct CachedMesh
  {
    std::vector<double> Signature;
    WorldMesh Mesh;
  };
  std::map<vtkActor*, CachedMesh> Meshes; // this frame's casters and receivers
  ReceiverMap Receivers;
  std::vector<double> ReceiverSignature;
  double Center[3] = { 0, 0, 0 };
  std::vector<float> Vertices; // the quad, then the volumes' triangles

  // The scene's own framebuffer: color and a depth-stencil texture
  // (VTK's window framebuffers may have no stencil), and the copy onto the window.
  vtkSlicemapRendering::DelegateFramebuffer Scene{
    vtkSlicemapRendering::DelegateFramebuffer::DepthFormat::WithStencil, false
  };

  void RenderShadowed(vtkSlicemapShadowVolumePass& pass, vtkOpenGLRenderWindow* win,
    const vtkRenderState* s, vtkLight* light, const std::vector<vtkActor*>& casters,
    const std::vector<vtkActor*>& receivers);
  bool CopyToWindow(vtkOpenGLRenderWindow* win);
  void DrawShadows(vtkSlicemapShadowVolumePass& pass, vtkOpenGLRenderWindow* win, vtkRenderer* ren,
    vtkLight* light, const std::vector<vtkActor*>& casters,
    const std::vector<vtkActor*>& receivers);
  const WorldMesh& Mesh(vtkActor* actor);
  void KeepMeshes(const std::vector<vtkActor*>& casters, const std::vector<vtkActor*>& receivers);
  bool UpdateReceivers(vtkOpenGLRenderWindow* win, const std::vector<vtkActor*>& receivers,
    const LightFrame& frame, int resolution, int slices);
  void BuildVolumes(vtkSlicemapShadowVolumePass& pass, const std::vector<vtkActor*>& casters,
    const LightFrame& frame);
  bool CastVolume(vtkSlicemapShadowVolumePass& pass, vtkActor* caster, const LightFrame& frame);
  void Upload(vtkShaderProgram* program);
  void MarkReceivers(
    vtkOpenGLRenderWindow* win, vtkRenderer* ren, const std::vector<vtkActor*>& receivers);
  void CountVolumes(vtkOpenGLRenderWindow* win, vtkShaderProgram* program, vtkRenderer* ren,
    vtkSlicemapShadowVolumePass& pass);
  void Darken(vtkOpenGLRenderWindow* win, vtkShaderProgram* program, double factor);
  void Release(vtkWindow* w);
  void Forget();
};

const WorldMesh& vtkSlicemapShadowVolumePass::Internals::Mesh(vtkActor* actor)
{
  const std::vector<vtkPolyData*> inputs = vtkSlicemapRendering::CasterInputs(actor);
  CachedMesh& cached = this->Meshes[actor];
  std::vector<double> signature = MeshSignature(actor, inputs);
  if (signature != cached.Signature)
  {
    BuildWorldMesh(inputs, actor->GetMatrix(), cached.Mesh);
    cached.Signature = std::move(signature);
  }
  return cached.Mesh;
}

// Drop the cached meshes of actors no longer in the scene (so that a new
// actor at a freed address is never taken for an old one).
void vtkSlicemapShadowVolumePass::Internals::KeepMeshes(
  const std::vector<vtkActor*>& casters, const std::vector<vtkActor*>& receivers)
{
  for (auto it = this->Meshes.begin(); it != this->Meshes.end();)
  {
    const bool used = std::count(casters.begin(), casters.end(), it->first) ||
      std::count(receivers.begin(), receivers.end(), it->first);
    it = used ? std::next(it) : this->Meshes.erase(it);
  }
}

// The receivers' conservative slicemap across the light, rebuilt when the
// light, the grid or a receiver changed. False (with an error) when the GPU
// core fails.
bool vtkSlicemapShadowVolumePass::Internals::UpdateReceivers(vtkOpenGLRenderWindow* win,
  const std::vector<vtkActor*>& receivers, const LightFrame& frame, int resolution, int slices)
{
  std::vector<double> signature(frame.W, frame.W + 3);
  signature.insert(signature.end(), { double(resolution), double(slices) });
  for (vtkActor* actor : receivers)
  {
    this->Mesh(actor);
    const auto& s = this->Meshes[actor].Signature;
    signature.insert(signature.end(), s.begin(), s.end());
  }
  if (signature == this->ReceiverSignature)
  {
    return true;
  }
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  std::vector<double> points;
  std::vector<unsigned int> triangles;
  for (vtkActor* actor : receivers)
  {
    const WorldMesh& mesh = this->Mesh(actor);
    const auto base = static_cast<unsigned int>(points.size() / 3);
    points.insert(points.end(), mesh.Points.begin(), mesh.Points.end());
    for (vtkIdType i : mesh.Triangles)
    {
      triangles.push_back(base + static_cast<unsigned int>(i));
    }
  }
  AddLightBounds(frame, points, bounds);
  this->Receivers.Fit(bounds, resolution, slices);
  const std::vector<float> column = this->Receivers.ColumnPoints(frame, points);
  this->Voxelizer->SetRenderWindow(win);
  ReceiverMap& map = this->Receivers;
  const bool done = this->Voxelizer->Voxelize(column.data(), points.size() / 3, triangles.data(),
    triangles.size() / 3, map.Width, map.Height, map.Slices, vtkSlicemapGPUVoxelizer::CONSERVATIVE,
    map.Planes.data());
  this->ReceiverSignature = done ? signature : std::vector<double>();
  return done;
}

// One caster's volume appended to Vertices, culled or clamped as the pass
// says; false when the caster is not closed (nothing appended).
bool vtkSlicemapShadowVolumePass::Internals::CastVolume(
  vtkSlicemapShadowVolumePass& pass, vtkActor* caster, const LightFrame& frame)
{
  const WorldMesh& mesh = this->Mesh(caster);
  if (!mesh.Closed)
  {
    vtkErrorWithObjectMacro(&pass,
      "Caster " << caster << " is not a closed, consistently oriented "
                << "surface (edge between its points " << mesh.OpenEdge[0] << " and "
                << mesh.OpenEdge[1] << "): it casts no shadow.");
    return false;
  }
  ++pass.NumberOfCasters;
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  AddLightBounds(frame, mesh.Points, bounds);
  // every mode cuts the volume where the receivers under it begin and end
  // (see VolumeCuts): the culled, clamped image is then the plain one's
  VolumeCuts cuts;
  const bool receives = this->Receivers.DepthRange(bounds, bounds[4], cuts.Near, cuts.Far);
  if (!receives && pass.Culling)
  {
    ++pass.NumberOfCulledCasters;
    return true;
  }
  cuts.CutNear = receives && cuts.Near > bounds[5];
  cuts.CutFar = receives;
  cuts.Far = std::max(cuts.Far, bounds[5]);
  // no receiver behind a caster that is not culled: nothing to clamp to
  const bool clamped = pass.Clamping && receives;
  pass.NumberOfNearClampedCasters += clamped && cuts.CutNear ? 1 : 0;
  pass.NumberOfShadowVolumeTriangles +=
    AppendShadowVolume(mesh, frame, cuts, clamped, this->Center, this->Vertices);
  return true;
}

void vtkSlicemapShadowVolumePass::Internals::BuildVolumes(
  vtkSlicemapShadowVolumePass& pass, const std::vector<vtkActor*>& casters, const LightFrame& frame)
{
  this->Vertices.assign(ViewportQuad, ViewportQuad + 24);
  for (vtkActor* caster : casters)
  {
    this->CastVolume(pass, caster, frame);
  }
}

void vtkSlicemapShadowVolumePass::Internals::Upload(vtkShaderProgram* program)
{
  if (!this->VAO)
  {
    glGenVertexArrays(1, &this->VAO);
    glGenBuffers(1, &this->VBO);
    glGenQueries(2, this->Queries);
  }
  glBindVertexArray(this->VAO);
  glBindBuffer(GL_ARRAY_BUFFER, this->VBO);
  glBufferData(
    GL_ARRAY_BUFFER, this->Vertices.size() * sizeof(float), this->Vertices.data(), GL_STREAM_DRAW);
  const GLint location = glGetAttribLocation(program->GetHandle(), "vertex");
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
}

// Bit ReceiverBit of the stencil set where a receiver is the visible
// surface: the receivers drawn again at the depths they left, writing only
// the stencil.
void vtkSlicemapShadowVolumePass::Internals::MarkReceivers(
  vtkOpenGLRenderWindow* win, vtkRenderer* ren, const std::vector<vtkActor*>& receivers)
{
  vtkOpenGLState* state = win->GetState();
  state->vtkglStencilMask(0xFF);
  glClearStencil(0);
  state->vtkglClear(GL_STENCIL_BUFFER_BIT);
  state->vtkglStencilFunc(GL_ALWAYS, ReceiverBit, 0xFF);
  state->vtkglStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  state->vtkglStencilMask(ReceiverBit);
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  state->vtkglDepthFunc(GL_LEQUAL);
  for (vtkActor* actor : receivers)
  {
    actor->RenderOpaqueGeometry(ren);
  }
  state->vtkglDepthMask(GL_FALSE);
}

// The volumes' counts in the stencil's other bits (z-pass), with the queries.
void vtkSlicemapShadowVolumePass::Internals::CountVolumes(vtkOpenGLRenderWindow* win,
  vtkShaderProgram* program, vtkRenderer* ren, vtkSlicemapShadowVolumePass& pass)
{
  vtkOpenGLState* state = win->GetState();
  vtkCamera* camera = ren->GetActiveCamera();
  double worldToClip[16], shift[16];
  vtkMatrix4x4::DeepCopy(
    worldToClip, camera->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
  vtkMatrix4x4::Identity(shift);
  for (int c = 0; c < 3; ++c)
  {
    shift[4 * c + 3] = this->Center[c];
  }
  vtkMatrix4x4::Multiply4x4(worldToClip, shift, worldToClip);
  float m[16];
  vtkSlicemapRendering::ToGL(worldToClip, m);
  program->SetUniformMatrix4x4("worldToClip", m);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDepthFunc(GL_LESS);
  state->vtkglStencilMask(~ReceiverBit & 0xFF);
  state->vtkglStencilFunc(GL_ALWAYS, 0, 0xFF);
  state->vtkglStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
  state->vtkglStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
  const bool statistics = this->PipelineStatistics == 1;
  glBeginQuery(GL_SAMPLES_PASSED, this->Queries[0]);
  if (statistics)
  {
    glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, this->Queries[1]);
  }
  glDrawArrays(GL_TRIANGLES, 6, static_cast<GLsizei>(this->Vertices.size() / 4 - 6));
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint64 samples = 0, fragments = 0;
  glGetQueryObjectui64v(this->Queries[0], GL_QUERY_RESULT, &samples);
  if (statistics)
  {
    glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
    glGetQueryObjectui64v(this->Queries[1], GL_QUERY_RESULT, &fragments);
  }
  pass.ShadowVolumeSamples = static_cast<vtkTypeInt64>(samples);
  pass.ShadowVolumeFragments = statistics ? static_cast<vtkTypeInt64>(fragments) : -1;
}

// Receiver pixels (bit ReceiverBit) with a nonzero count, times the factor.
void vtkSlicemapShadowVolumePass::Internals::Darken(
  vtkOpenGLRenderWindow* win, vtkShaderProgram* program, double factor)
{
  vtkOpenGLState* state = win->GetState();
  float identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  program->SetUniformMatrix4x4("worldToClip", identity);
  program->SetUniformf("shadowFactor", static_cast<float>(factor));
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglStencilFunc(GL_LESS, ReceiverBit, 0xFF); // passes where the stencil > ReceiverBit
  state->vtkglStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFunc(GL_ZERO, GL_SRC_COLOR);
  glDrawArrays(GL_TRIANGLES, 0, 6);
}

void vtkSlicemapShadowVolumePass::Internals::Release(vtkWindow* w)
{
  this->Voxelizer->ReleaseGraphicsResources(w);
  this->Scene.Release(w);
  if (this->VAO)
  {
    glDeleteVertexArrays(1, &this->VAO);
    glDeleteBuffers(1, &this->VBO);
    glDeleteQueries(2, this->Queries);
  }
  this->Forget();
}

// The GL objects' names dropped without GL calls (their context is gone).
void vtkSlicemapShadowVolumePass::Internals::Forget()
{
  this->VAO = this->VBO = 0;
  this->Queries[0] = this->Queries[1] = 0;
  this->PipelineStatistics = -1;
  this->ReceiverSignature.clear();
  this->Scene.Forget();
}

// The phases after the delegate: the receivers' slicemap, the volumes
// (CPU), then the stencil: receivers marked, volumes counted, shadows darkened.
void vtkSlicemapShadowVolumePass::Internals::DrawShadows(vtkSlicemapShadowVolumePass& pass,
  vtkOpenGLRenderWindow* win, vtkRenderer* ren, vtkLight* light,
  const std::vector<vtkActor*>& casters, const std::vector<vtkActor*>& receivers)
{
  double direction[3];
  const double* to = light->GetTransformedFocalPoint();
  const double* from = light->GetTransformedPosition();
  for (int c = 0; c < 3; ++c)
  {
    direction[c] = to[c] - from[c];
  }
  const LightFrame frame = MakeLightFrame(direction);
  if (!this->UpdateReceivers(win, receivers, frame, pass.ReceiverResolution, pass.NumberOfSlices))
  {
    vtkErrorWithObjectMacro(&pass, "Cannot voxelize the receivers: no shadows drawn.");
    return;
  }
  double bounds[6];
  ren->ComputeVisiblePropBounds(bounds);
  for (int c = 0; c < 3; ++c)
  {
    this->Center[c] = 0.5 * (bounds[2 * c] + bounds[2 * c + 1]);
  }
  this->BuildVolumes(pass, casters, frame);
  std::string error;
  vtkShaderProgram* program = vtkSlicemapRendering::ReadyProgram(
    win, vtkSlicemapShadowVolumeVS, "", vtkSlicemapShadowVolumeFS, ProgramFiles, error);
  if (!program)
  {
    vtkErrorWithObjectMacro(&pass, << error);
    return;
  }
  if (this->PipelineStatistics < 0)
  {
    this->PipelineStatistics = HasExtension("GL_ARB_pipeline_statistics_query") ? 1 : 0;
  }
  vtkOpenGLState* state = win->GetState();
  vtkOpenGLState::ScopedglEnableDisable stencilSaver(state, GL_STENCIL_TEST);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(state);
  state->vtkglEnable(GL_STENCIL_TEST);
  state->vtkglEnable(GL_DEPTH_TEST);
  this->MarkReceivers(win, ren, receivers);
  win->GetShaderCache()->ReadyShaderProgram(program);
  this->Upload(program);
  this->CountVolumes(win, program, ren, pass);
  this->Darken(win, program, pass.ShadowFactor);
  glBindVertexArray(0);
  state->vtkglStencilMask(0xFF);
  state->vtkglDepthMask(GL_TRUE);
}

// The delegate's scene and the shadows into the pass's framebuffer, then
// onto the window.
void vtkSlicemapShadowVolumePass::Internals::RenderShadowed(vtkSlicemapShadowVolumePass& pass,
  vtkOpenGLRenderWindow* win, const vtkRenderState* s, vtkLight* light,
  const std::vector<vtkActor*>& casters, const std::vector<vtkActor*>& receivers)
{
  vtkRenderer* ren = s->GetRenderer();
  this->Scene.FitViewport(ren);
  pass.NumberOfRenderedProps =
    this->Scene.Render(win, ren, pass.DelegatePass, s->GetPropArray(), s->GetPropArrayCount());
  this->DrawShadows(pass, win, ren, light, casters, receivers);
  this->Scene.Unbind(win);
  if (!this->CopyToWindow(win))
  {
    vtkErrorWithObjectMacro(&pass,
      "Could not build the copy program ("
        << "glsl/vtkSlicemapShadowVolumeCopyFS.glsl; the log above names the failing line).");
  }
}

// Color and depth of the pass's framebuffer onto the renderer's viewport.
bool vtkSlicemapShadowVolumePass::Internals::CopyToWindow(vtkOpenGLRenderWindow* win)
{
  vtkShaderProgram* program = this->Scene.ReadyQuad(win, vtkSlicemapShadowVolumeCopyFS);
  if (!program)
  {
    return false;
  }
  this->Scene.ActivateTextures(program, "svColor", "svDepth");
  this->Scene.DrawOverViewport(win);
  this->Scene.DeactivateTextures();
  return true;
}

vtkStandardNewMacro(vtkSlicemapShadowVolumePass);
vtkInformationKeyMacro(vtkSlicemapShadowVolumePass, CASTER, Integer);
vtkInformationKeyMacro(vtkSlicemapShadowVolumePass, RECEIVER, Integer);
vtkCxxSetObjectMacro(vtkSlicemapShadowVolumePass, DelegatePass, vtkRenderPass);

vtkSlicemapShadowVolumePass::vtkSlicemapShadowVolumePass()
  : Internal(new Internals)
{
  vtkNew<vtkRenderStepsPass> steps;
  this->SetDelegatePass(steps);
}

vtkSlicemapShadowVolumePass::~vtkSlicemapShadowVolumePass()
{
  if (this->Internal->Window)
  {
    this->ReleaseGraphicsResources(this->Internal->Window);
  }
  this->SetDelegatePass(nullptr);
}

void vtkSlicemapShadowVolumePass::Render(const vtkRenderState* s)
{
  Internals& in = *this->Internal;
  this->NumberOfRenderedProps = 0;
  this->NumberOfCasters = this->NumberOfCulledCasters = this->NumberOfNearClampedCasters = 0;
  this->NumberOfShadowVolumeTriangles = 0;
  this->ShadowVolumeSamples = 0;
  vtkOpenGLRenderWindow* win =
    vtkSlicemapRendering::StartRender(this, this->DelegatePass, s, in.Window, [&] { in.Forget(); });
  if (!win)
  {
    return;
  }
  vtkRenderer* ren = s->GetRenderer();
  bool positional = false;
  vtkLight* light = ShadowLight(ren, positional);
  const std::vector<vtkActor*> casters = ActorsWithKey(ren, vtkSlicemapShadowVolumePass::CASTER());
  const std::vector<vtkActor*> receivers =
    ActorsWithKey(ren, vtkSlicemapShadowVolumePass::RECEIVER());
  in.KeepMeshes(casters, receivers);
  const bool gl33 =
    vtkSlicemapRendering::CheckOpenGL33(this, win, "Shadow volumes need", "no shadows drawn");
  if (gl33 && !light && positional)
  {
    vtkWarningMacro("Only directional lights cast shadow volumes: no shadows drawn.");
  }
  if (!gl33 || !light || casters.empty() || receivers.empty())
  {
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }
  in.RenderShadowed(*this, win, s, light, casters, receivers);
}

void vtkSlicemapShadowVolumePass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  vtkSlicemapRendering::ReleaseInWindow(
    w, this->Internal->Window, [&] { this->Internal->Release(w); });
}

void vtkSlicemapShadowVolumePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DelegatePass: " << this->DelegatePass << "\n";
  os << indent << "Culling: " << this->Culling << "\n";
  os << indent << "Clamping: " << this->Clamping << "\n";
  os << indent << "ReceiverResolution: " << this->ReceiverResolution << "\n";
  os << indent << "NumberOfSlices: " << this->NumberOfSlices << "\n";
  os << indent << "ShadowFactor: " << this->ShadowFactor << "\n";
  os << indent << "NumberOfCasters: " << this->NumberOfCasters << "\n";
  os << indent << "NumberOfCulledCasters: " << this->NumberOfCulledCasters << "\n";
  os << indent << "NumberOfNearClampedCasters: " << this->NumberOfNearClampedCasters << "\n";
  os << indent << "NumberOfShadowVolumeTriangles: " << this->NumberOfShadowVolumeTriangles << "\n";
  os << indent << "ShadowVolumeSamples: " << this->ShadowVolumeSamples << "\n";
  os << indent << "ShadowVolumeFragments: " << this->ShadowVolumeFragments << "\n";
}
