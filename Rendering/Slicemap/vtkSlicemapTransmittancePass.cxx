// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapTransmittancePass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLState.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkShaderProgram.h"
#include "vtkSlicemapCount.h"
#include "vtkSlicemapRenderTarget.h"
#include "vtkSlicemapRenderingInternals.h"
#include "vtkSlicemapTransmittanceDec.h"
#include "vtkSlicemapTransmittanceImpl.h"
#include "vtkSlicemapTransmittanceQuery.h"
#include "vtkSmartPointer.h"
#include "vtkTextureUnitManager.h"
#include "vtkTimerLog.h"
#include "vtkWeakPointer.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace
{
using namespace vtkSlicemapRendering;
using Pass = vtkSlicemapTransmittancePass;

/// Delete the map's textures (context current).
void DeleteTextures(LightMap& map)
{
  if (!map.Textures.empty())
  {
    glDeleteTextures(static_cast<GLsizei>(map.Textures.size()), map.Textures.data());
  }
  map.Textures.clear();
  if (map.Ranges)
  {
    glDeleteTextures(1, &map.Ranges);
  }
  map.Ranges = 0;
}

// ---- casters --------------------------------------------------------------

/// Whether the information (may be null) carries the key.
bool Carries(vtkInformation* info, vtkInformationIntegerKey* key)
{
  return info && info->Has(key);
}

/**
 * Every visible actor with polydata that blocks light (the renderer's list,
 * not the culled one: props out of view still cast into it), those carrying
 * CASTER() only if some do, and its opacity in 1/64 steps.
 */
void CollectCasters(vtkRenderer* ren, int mode, double blockerOpacity,
  std::vector<vtkActor*>& casters, std::vector<double>& opacities)
{
  std::vector<vtkActor*> candidates;
  bool keyed = false;
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator pit;
  props->InitTraversal(pit);
  while (vtkProp* prop = props->GetNextProp(pit))
  {
    auto* actor = vtkActor::SafeDownCast(prop);
    if (!CasterInputs(actor).empty())
    {
      candidates.push_back(actor);
      keyed = keyed || Carries(actor->GetPropertyKeys(), Pass::CASTER());
    }
  }
  for (vtkActor* actor : candidates)
  {
    const bool casts = !keyed || Carries(actor->GetPropertyKeys(), Pass::CASTER());
    const double opacity = !casts ? 0.0
      : mode == Pass::EXTINCTION  ? 1.0
      : blockerOpacity >= 0       ? blockerOpacity
                                  : actor->GetProperty()->GetOpacity();
    if (casts && opacity > 0)
    {
      casters.push_back(actor);
      opacities.push_back(std::round(opacity * 64.0) / 64.0);
    }
  }
}

using OpacityGroups = std::vector<std::pair<double, double>>; // opacity, weight

/// Merge the two groups of closest opacities (weighted by their cells).
void MergeClosestGroups(OpacityGroups& groups, std::vector<int>& groupOf)
{
  size_t best = 0, other = 1;
  for (size_t a = 0; a < groups.size(); ++a)
  {
    for (size_t b = a + 1; b < groups.size(); ++b)
    {
      if (std::abs(groups[a].first - groups[b].first) <
        std::abs(groups[best].first - groups[other].first))
      {
        best = a;
        other = b;
      }
    }
  }
  const double w = groups[best].second, v = groups[other].second;
  groups[best].first = (groups[best].first * w + groups[other].first * v) / (w + v);
  groups[best].second += v;
  groups.erase(groups.begin() + other);
  for (int& g : groupOf)
  {
    g = g == static_cast<int>(other) ? static_cast<int>(best)
                                     : (g > static_cast<int>(other) ? g - 1 : g);
  }
}

/**
 * The casters' groups of equal opacity (1/64 steps), at most
 * MaximumNumberOfOpacityGroups: the closest neighbours merged, weighted by
 * cells. groupOf[c] is caster c's group, groupOpacity[g] group g's opacity.
 */
void GroupByOpacity(const std::vector<vtkActor*>& casters, const std::vector<double>& opacities,
  std::vector<int>& groupOf, std::vector<double>& groupOpacity)
{
  OpacityGroups groups;
  for (size_t c = 0; c < casters.size(); ++c)
  {
    auto it = std::find_if(groups.begin(), groups.end(),
      [&](const std::pair<double, double>& g) { return g.first == opacities[c]; });
    if (it == groups.end())
    {
      groups.emplace_back(opacities[c], 0.0);
      it = groups.end() - 1;
    }
    for (vtkPolyData* pd : CasterInputs(casters[c]))
    {
      it->second += static_cast<double>(pd->GetNumberOfCells());
    }
    it->second += 1;
    groupOf.push_back(static_cast<int>(it - groups.begin()));
  }
  while (groups.size() > static_cast<size_t>(Pass::MaximumNumberOfOpacityGroups))
  {
    MergeClosestGroups(groups, groupOf);
  }
  for (const auto& g : groups)
  {
    groupOpacity.push_back(g.first);
  }
}
}

struct vtkSlicemapTransmittancePass::Internals
{
  explicit Internals(vtkSlicemapTransmittancePass* self)
    : Self(self)
  {
  }

  vtkSlicemapTransmittancePass* Self; // for its settings and messages
  // The window the GL objects below live in. Weak: it owns the renderer that
  // owns this pass (see UseRenderWindow).
  vtkWeakPointer<vtkOpenGLRenderWindow> Window;
  GeometryBuffer Geometry;
  // slicemaps
  std::vector<LightMap> Lights;
  int TextureResolution = 0, TextureLayers = 0;
  BlockerQuery Query; // ComputeBlockerCounts
  // shading
  std::string FragmentDeclaration, FragmentImplementation, ShaderKey;
  std::string LightCalls; // the smT<i> lines in FragmentImplementation
  vtkTimeStamp ShaderTime;
  std::vector<int> ShadowOfLight; // a switched-on light's slicemap index, or -1
  double ViewToColumn[MaximumNumberOfShadowingLights][16];
  double LightPositionVC[MaximumNumberOfShadowingLights][3];

  // Render's phases, in order
  void UploadCasters(vtkRenderer* ren, vtkOpenGLRenderWindow* win);
  std::vector<LightMap> FitLights(vtkRenderer* ren, bool haveCasters);
  void BakeLights(vtkOpenGLRenderWindow* win, std::vector<LightMap>& lights);
  void BuildShaderCode();
  void SetViewTransforms(vtkCamera* camera);
  void BindSlicemaps(vtkOpenGLRenderWindow* win);
  void UnbindSlicemaps(vtkOpenGLRenderWindow* win);

  void KeepTextures(std::vector<LightMap>& lights);
  std::string LightDeclarations(size_t j) const;
  void ReleaseTextures();
  void Release();
  void Forget();
};

void vtkSlicemapTransmittancePass::Internals::ReleaseTextures()
{
  for (auto& light : this->Lights)
  {
    DeleteTextures(light);
  }
}

void vtkSlicemapTransmittancePass::Internals::Release()
{
  this->ReleaseTextures();
  this->Geometry.Release();
  this->Query.Release();
  this->Forget();
}

// The GL objects' names dropped without GL calls (their context is gone).
void vtkSlicemapTransmittancePass::Internals::Forget()
{
  this->Lights.clear();
  this->TextureResolution = this->TextureLayers = 0;
  this->Geometry.Forget();
  this->Query.Forget();
}

// 1. Casters, grouped by opacity, uploaded (when they changed).
void vtkSlicemapTransmittancePass::Internals::UploadCasters(
  vtkRenderer* ren, vtkOpenGLRenderWindow* win)
{
  std::vector<vtkActor*> casters;
  std::vector<double> opacities;
  CollectCasters(ren, this->Self->AttenuationMode, this->Self->BlockerOpacity, casters, opacities);
  std::vector<int> groupOf;
  std::vector<double> groupOpacity;
  GroupByOpacity(casters, opacities, groupOf, groupOpacity);
  win->MakeCurrent();
  this->Geometry.Update(casters, groupOf, groupOpacity, this->Self->LineWidth);
  this->Self->NumberOfCasterTriangles = this->Geometry.NumberOfTriangles;
}

// 2. Each shadowing light's column space, fitted to the casters, for
// BakeLights; ShadowOfLight gets each switched-on light's index among them, or -1.
std::vector<LightMap> vtkSlicemapTransmittancePass::Internals::FitLights(
  vtkRenderer* ren, bool haveCasters)
{
  std::vector<LightMap> lights;
  std::vector<int>& shadowOfLight = this->ShadowOfLight;
  shadowOfLight.clear();
  vtkLightCollection* lightList = ren->GetLights();
  vtkCollectionSimpleIterator lit;
  bool keyed = false;
  lightList->InitTraversal(lit);
  while (vtkLight* light = lightList->GetNextLight(lit))
  {
    keyed = keyed || (light->GetSwitch() && Carries(light->GetInformation(), SHADOWING_LIGHT()));
  }
  lightList->InitTraversal(lit);
  int lightIndex = 0;
  while (vtkLight* light = lightList->GetNextLight(lit))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    const int index = lightIndex++;
    shadowOfLight.push_back(-1);
    const bool casts =
      keyed ? Carries(light->GetInformation(), SHADOWING_LIGHT()) : !light->LightTypeIsHeadlight();
    if (!haveCasters || !casts ||
      lights.size() >= static_cast<size_t>(MaximumNumberOfShadowingLights))
    {
      continue;
    }
    LightMap map;
    map.Light = light;
    map.LightIndex = index;
    double position[3], focalPoint[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focalPoint);
    const LightFit fit =
      FitLightSpace(position, focalPoint, light->GetPositional() != 0, light->GetConeAngle(),
        this->Geometry.Bounds, this->Self->Resolution, this->Self->NumberOfSlices, map);
    if (fit == LightFit::Degenerate)
    {
      vtkWarningWithObjectMacro(
        this->Self, "A light's position and focal point coincide: it casts no shadow.");
    }
    else if (fit == LightFit::TooWide)
    {
      vtkWarningWithObjectMacro(this->Self,
        "A positional light sees its casters over more than 160 degrees (is it "
        "among them?): it casts no transmittance shadow. Use a spot light "
        "(cone angle below 90) or move it away.");
    }
    else if (fit == LightFit::Fitted)
    {
      shadowOfLight.back() = static_cast<int>(lights.size());
      lights.push_back(map);
    }
  }
  return lights;
}

// The new lights take the old ones' textures (while their size holds), and
// become this->Lights.
void vtkSlicemapTransmittancePass::Internals::KeepTextures(std::vector<LightMap>& lights)
{
  const int layers = (this->Self->NumberOfSlices + SlicesPerTarget - 1) / SlicesPerTarget;
  if (this->TextureResolution != this->Self->Resolution || this->TextureLayers != layers)
  {
    this->ReleaseTextures();
    this->TextureResolution = this->Self->Resolution;
    this->TextureLayers = layers;
  }
  for (size_t j = 0; j < lights.size() && j < this->Lights.size(); ++j)
  {
    lights[j].Textures.swap(this->Lights[j].Textures);
    std::swap(lights[j].Ranges, this->Lights[j].Ranges);
  }
  for (size_t j = lights.size(); j < this->Lights.size(); ++j)
  {
    DeleteTextures(this->Lights[j]);
  }
  this->Lights.swap(lights);
}

// 3. Bake: one slicemap a light and opacity group, into 2D-array textures.
void vtkSlicemapTransmittancePass::Internals::BakeLights(
  vtkOpenGLRenderWindow* win, std::vector<LightMap>& lights)
{
  if (!lights.empty())
  {
    win->MakeCurrent();
  }
  this->KeepTextures(lights);
  const Pass& self = *this->Self;
  const size_t numberOfGroups = this->Geometry.Groups.size();
  for (auto& map : this->Lights)
  {
    while (map.Textures.size() > numberOfGroups)
    {
      glDeleteTextures(1, &map.Textures.back());
      map.Textures.pop_back();
    }
    while (map.Textures.size() < numberOfGroups)
    {
      map.Textures.push_back(
        CreateSlicemapTexture(self.Resolution, self.Resolution, self.NumberOfSlices));
    }
    if (self.AdaptiveSlices && !map.Ranges)
    {
      map.Ranges = CreateRangeTexture(self.Resolution, self.Resolution);
    }
  }
  for (auto& map : this->Lights)
  {
    std::string error;
    this->Geometry.FaceRibbons(map.Position, map.Direction, map.Perspective);
    const GLuint ranges = self.AdaptiveSlices ? map.Ranges : 0;
    map.Fitted = ranges != 0;
    if ((ranges &&
          !BakeRanges(win, this->Geometry, map.WorldToColumn, self.Resolution, self.Resolution,
            ranges, error)) ||
      !Bake(win, this->Geometry, map.WorldToColumn, self.Resolution, self.Resolution,
        self.NumberOfSlices, self.AttenuationMode == EXTINCTION, map.Textures, error, ranges))
    {
      vtkErrorWithObjectMacro(
        this->Self, "Cannot build the transmittance slicemaps: " << error << ".");
      this->ReleaseTextures();
      this->Lights.clear();
      std::fill(this->ShadowOfLight.begin(), this->ShadowOfLight.end(), -1);
      break;
    }
  }
}

// Light j's uniforms and smLight<j>(vc) (per-light code, as vtkShadowMapPass
// generates it; the rest is glsl/vtkSlicemapTransmittanceDec.glsl).
std::string vtkSlicemapTransmittancePass::Internals::LightDeclarations(size_t j) const
{
  const std::string n = std::to_string(j);
  const size_t groups = this->Geometry.Groups.size();
  std::ostringstream dec;
  dec << "uniform mat4 smTransform" << n << ";\n"
      << "uniform float smSliceLength" << n << ";\n"
      << "uniform float smInvNear" << n << ";\n"
      << "uniform float smInvStep" << n << ";\n"
      << "uniform vec3 smLightPositionVC" << n << ";\n";
  std::string maps; // smTransmittance's 4 maps: the groups', then map 0 again; ranges
  for (size_t g = 0; g < static_cast<size_t>(MaximumNumberOfOpacityGroups); ++g)
  {
    if (g < groups)
    {
      dec << "uniform usampler2DArray smMap" << n << "_" << g << ";\n";
    }
    maps += ", smMap" + n + "_" + std::to_string(g < groups ? g : 0);
  }
  if (this->Self->AdaptiveSlices)
  {
    dec << "uniform sampler2D smRanges" << n << ";\n";
    maps += ", smRanges" + n;
  }
  dec << "float smLight" << n << "(vec4 vc)\n{\n"
      << "  return smTransmittance(vc, smLightMap(smTransform" << n << ", "
      << (this->Lights[j].Perspective ? "true" : "false") << ", smSliceLength" << n << ", smInvNear"
      << n << ", smInvStep" << n << ", smLightPositionVC" << n << ")" << maps << ");\n}\n";
  return dec.str();
}

// 4. The code for VTK's polydata fragment shaders (rebuilt when the shading's
// variant changes): the glsl/ files with the variant's #defines and, per
// light, its declarations and transmittance.
void vtkSlicemapTransmittancePass::Internals::BuildShaderCode()
{
  const Pass& self = *this->Self;
  std::ostringstream key;
  key << self.AttenuationMode << " " << self.FilterRadius << " " << this->Geometry.Groups.size()
      << " " << self.AdaptiveSlices << " |";
  for (int j : this->ShadowOfLight)
  {
    key << " " << j << (j >= 0 && this->Lights[j].Perspective ? "p" : "");
  }
  if (key.str() == this->ShaderKey)
  {
    return;
  }
  this->ShaderKey = key.str();
  this->ShaderTime.Modified();
  this->FragmentDeclaration.clear();
  this->FragmentImplementation.clear();
  if (this->Lights.empty())
  {
    return; // nothing is substituted
  }
  std::ostringstream defines;
  defines << "#define SM_FILTER_RADIUS " << self.FilterRadius << "\n"
          << "#define SM_OPACITY_GROUPS " << this->Geometry.Groups.size() << "\n"
          << "#define SM_EXTINCTION " << (self.AttenuationMode == EXTINCTION ? 1 : 0) << "\n"
          << "#define SM_ADAPTIVE " << (self.AdaptiveSlices ? 1 : 0) << "\n";
  // no #line: the snippets go into the middle of VTK's shaders
  std::string dec = vtkSlicemapTransmittanceDec;
  vtkShaderProgram::Substitute(
    dec, "//VTK::Slicemap::Dec", defines.str() + vtkSlicemapCount, false);
  for (size_t j = 0; j < this->Lights.size(); ++j)
  {
    dec += this->LightDeclarations(j);
  }
  std::ostringstream calls;
  for (size_t i = 0; i < this->ShadowOfLight.size(); ++i)
  {
    if (this->ShadowOfLight[i] >= 0)
    {
      calls << "  float smT" << i << " = smLight" << this->ShadowOfLight[i] << "(vertexVC);\n";
    }
  }
  this->LightCalls = calls.str();
  std::string impl = vtkSlicemapTransmittanceImpl;
  vtkShaderProgram::Substitute(impl, "//VTK::Slicemap::Impl", this->LightCalls, false);
  this->FragmentDeclaration = dec;
  this->FragmentImplementation = impl;
}

// 5. Per-frame uniforms: view coordinates to each light's column space.
void vtkSlicemapTransmittancePass::Internals::SetViewTransforms(vtkCamera* camera)
{
  vtkMatrix4x4* worldToView = camera->GetModelViewTransformMatrix();
  vtkNew<vtkMatrix4x4> viewToWorld;
  vtkMatrix4x4::Invert(worldToView, viewToWorld);
  for (size_t j = 0; j < this->Lights.size(); ++j)
  {
    const LightMap& map = this->Lights[j];
    vtkMatrix4x4::Multiply4x4(
      map.WorldToColumn, &viewToWorld->Element[0][0], this->ViewToColumn[j]);
    double p[4] = { map.Position[0], map.Position[1], map.Position[2], 1 };
    double q[4];
    worldToView->MultiplyPoint(p, q);
    for (int k = 0; k < 3; ++k)
    {
      this->LightPositionVC[j][k] = q[k] / q[3];
    }
  }
}

// 6. The slicemaps on texture units for the delegate's draws, and back.
void vtkSlicemapTransmittancePass::Internals::BindSlicemaps(vtkOpenGLRenderWindow* win)
{
  vtkOpenGLState* state = win->GetState();
  vtkTextureUnitManager* units = win->GetTextureUnitManager();
  for (auto& map : this->Lights)
  {
    map.Units.clear();
    for (GLuint texture : map.Textures)
    {
      const int unit = units->Allocate();
      if (unit < 0)
      {
        vtkErrorWithObjectMacro(this->Self, "No texture unit is free for a slicemap.");
        break;
      }
      state->vtkglActiveTexture(GL_TEXTURE0 + unit);
      glBindTexture(GL_TEXTURE_2D_ARRAY, texture);
      map.Units.push_back(unit);
    }
    map.RangeUnit = this->Self->AdaptiveSlices ? units->Allocate() : -1;
    if (map.RangeUnit >= 0)
    {
      state->vtkglActiveTexture(GL_TEXTURE0 + map.RangeUnit);
      glBindTexture(GL_TEXTURE_2D, map.Ranges);
    }
  }
}

void vtkSlicemapTransmittancePass::Internals::UnbindSlicemaps(vtkOpenGLRenderWindow* win)
{
  vtkOpenGLState* state = win->GetState();
  vtkTextureUnitManager* units = win->GetTextureUnitManager();
  for (auto& map : this->Lights)
  {
    for (int unit : map.Units)
    {
      state->vtkglActiveTexture(GL_TEXTURE0 + unit);
      glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
      units->Free(unit);
    }
    map.Units.clear();
    if (map.RangeUnit >= 0)
    {
      state->vtkglActiveTexture(GL_TEXTURE0 + map.RangeUnit);
      glBindTexture(GL_TEXTURE_2D, 0);
      units->Free(map.RangeUnit);
    }
    map.RangeUnit = -1;
  }
}

vtkStandardNewMacro(vtkSlicemapTransmittancePass);
vtkInformationKeyMacro(vtkSlicemapTransmittancePass, CASTER, Integer);
vtkInformationKeyMacro(vtkSlicemapTransmittancePass, SHADOWING_LIGHT, Integer);

vtkSlicemapTransmittancePass::vtkSlicemapTransmittancePass()
  : Internal(new Internals(this))
{
  vtkNew<vtkRenderStepsPass> steps;
  this->SetDelegatePass(steps);
}

vtkSlicemapTransmittancePass::~vtkSlicemapTransmittancePass()
{
  if (this->Internal->Window)
  {
    this->ReleaseGraphicsResources(this->Internal->Window);
  }
  this->SetDelegatePass(nullptr);
}

vtkCxxSetObjectMacro(vtkSlicemapTransmittancePass, DelegatePass, vtkRenderPass);

int vtkSlicemapTransmittancePass::GetNumberOfShadowingLights()
{
  return static_cast<int>(this->Internal->Lights.size());
}

vtkLight* vtkSlicemapTransmittancePass::GetShadowingLight(int index)
{
  if (index < 0 || index >= this->GetNumberOfShadowingLights())
  {
    return nullptr;
  }
  return this->Internal->Lights[index].Light;
}

bool vtkSlicemapTransmittancePass::GetWorldToColumnMatrix(int index, vtkMatrix4x4* matrix)
{
  if (!matrix || index < 0 || index >= this->GetNumberOfShadowingLights())
  {
    return false;
  }
  matrix->DeepCopy(this->Internal->Lights[index].WorldToColumn);
  return true;
}

int vtkSlicemapTransmittancePass::GetNumberOfOpacityGroups()
{
  return static_cast<int>(this->Internal->Geometry.Groups.size());
}

double vtkSlicemapTransmittancePass::GetOpacityGroupOpacity(int group)
{
  if (group < 0 || group >= this->GetNumberOfOpacityGroups())
  {
    return 0;
  }
  return this->Internal->Geometry.Groups[group].Opacity;
}

void vtkSlicemapTransmittancePass::Render(const vtkRenderState* s)
{
  Internals& in = *this->Internal;
  this->NumberOfRenderedProps = 0;
  this->UploadSeconds = this->BakeSeconds = this->ShadeSeconds = 0;
  vtkOpenGLRenderWindow* win =
    StartRender(this, this->DelegatePass, s, in.Window, [&] { in.Forget(); });
  if (!win)
  {
    return;
  }
  auto* ren = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  vtkOpenGLClearErrorMacro();
  const bool ok = CheckOpenGL33(this, win, "Transmittance shadows need", "rendering without them");
  const double t0 = vtkTimerLog::GetUniversalTime();
  if (ok)
  {
    in.UploadCasters(ren, win);
  }
  const double t1 = vtkTimerLog::GetUniversalTime();
  this->UploadSeconds = t1 - t0;
  std::vector<LightMap> lights = in.FitLights(ren, ok && !in.Geometry.Groups.empty());
  in.BakeLights(win, lights);
  if (this->SynchronizeTimings && !in.Lights.empty())
  {
    glFinish();
  }
  const double t2 = vtkTimerLog::GetUniversalTime();
  this->BakeSeconds = t2 - t1;

  // Shade: the delegate renders; the mappers take our code and uniforms.
  in.BuildShaderCode();
  in.SetViewTransforms(ren->GetActiveCamera());
  in.BindSlicemaps(win);
  this->PreRender(s);
  this->DelegatePass->Render(s);
  this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
  this->PostRender(s);
  in.UnbindSlicemaps(win);
  if (this->SynchronizeTimings)
  {
    glFinish();
  }
  this->ShadeSeconds = vtkTimerLog::GetUniversalTime() - t2;
  vtkOpenGLCheckErrorMacro("failed after vtkSlicemapTransmittancePass::Render");
}

bool vtkSlicemapTransmittancePass::PreReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper*, vtkProp*)
{
  if (this->Internal->Lights.empty())
  {
    return true;
  }
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::Light::Dec", this->Internal->FragmentDeclaration, false);
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::Light::Impl", this->Internal->FragmentImplementation, false);
  return true;
}

bool vtkSlicemapTransmittancePass::PostReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper*, vtkProp*)
{
  // VTK's light code for light i, before and after "lightColor<i>": the
  // light's color scaled by its transmittance smT<i> (per-light code, as
  // vtkShadowMapPass substitutes it)
  static const char* const uses[][2] = { { "diffuse += (df * ", ");" },
    { "specular += (sf * ", ");" }, { "radiance = ", ";" } };
  const auto& shadowOf = this->Internal->ShadowOfLight;
  if (!this->Internal->Lights.empty() && fragmentShader.find("vertexVC =") == std::string::npos)
  {
    // unlit (VTK lights lines and points only with normals): no light to
    // scale, and no vertexVC for the calls
    vtkShaderProgram::Substitute(fragmentShader, this->Internal->LightCalls, "", false);
    return true;
  }
  for (size_t i = 0; i < shadowOf.size() && !this->Internal->Lights.empty(); ++i)
  {
    if (shadowOf[i] < 0)
    {
      continue;
    }
    const std::string color = "lightColor" + std::to_string(i);
    for (const auto& use : uses)
    {
      vtkShaderProgram::Substitute(fragmentShader, use[0] + color + use[1],
        use[0] + ("smT" + std::to_string(i) + " * ") + color + use[1], false);
    }
  }
  return true;
}

bool vtkSlicemapTransmittancePass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper*, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  Internals& in = *this->Internal;
  if (in.Lights.empty() || !program->IsUniformUsed("smSlices"))
  {
    return true;
  }
  program->SetUniformi("smSlices", this->NumberOfSlices);
  program->SetUniformi("smResolution", this->Resolution);
  program->SetUniformf("smBias", static_cast<float>(this->Bias));
  program->SetUniformf("smSigma", static_cast<float>(this->ExtinctionCoefficient));
  for (size_t g = 0; g < in.Geometry.Groups.size(); ++g)
  {
    const std::string name = "smAlpha" + std::to_string(g);
    program->SetUniformf(name.c_str(), static_cast<float>(in.Geometry.Groups[g].Opacity));
  }
  for (size_t j = 0; j < in.Lights.size(); ++j)
  {
    const std::string n = std::to_string(j);
    float m[16];
    ToGL(in.ViewToColumn[j], m);
    program->SetUniformMatrix4x4(("smTransform" + n).c_str(), m);
    program->SetUniformf(
      ("smSliceLength" + n).c_str(), static_cast<float>(in.Lights[j].SliceLength));
    program->SetUniformf(("smInvNear" + n).c_str(), static_cast<float>(in.Lights[j].InvNear));
    program->SetUniformf(("smInvStep" + n).c_str(), static_cast<float>(in.Lights[j].InvStep));
    program->SetUniform3f(("smLightPositionVC" + n).c_str(), in.LightPositionVC[j]);
    for (size_t g = 0; g < in.Lights[j].Units.size(); ++g)
    {
      program->SetUniformi(("smMap" + n + "_" + std::to_string(g)).c_str(), in.Lights[j].Units[g]);
    }
    if (in.Lights[j].RangeUnit >= 0)
    {
      program->SetUniformi(("smRanges" + n).c_str(), in.Lights[j].RangeUnit);
    }
  }
  return true;
}

vtkMTimeType vtkSlicemapTransmittancePass::GetShaderStageMTime()
{
  return this->Internal->ShaderTime.GetMTime();
}

bool vtkSlicemapTransmittancePass::ComputeBlockerCounts(
  vtkRenderWindow* window, int index, vtkPoints* points, vtkIntArray* counts)
{
  Internals& in = *this->Internal;
  if (!points || !counts)
  {
    vtkErrorMacro("ComputeBlockerCounts needs points and a count array.");
    return false;
  }
  if (!window || window != in.Window.Get())
  {
    vtkErrorMacro("ComputeBlockerCounts needs the render window this pass rendered in.");
    return false;
  }
  if (index < 0 || index >= this->GetNumberOfShadowingLights())
  {
    vtkErrorMacro("No slicemap " << index << ": the last Render() made "
                                 << this->GetNumberOfShadowingLights() << ".");
    return false;
  }
  const vtkIdType n = points->GetNumberOfPoints();
  counts->SetNumberOfComponents(1);
  counts->SetNumberOfTuples(n);
  if (n == 0)
  {
    return true;
  }
  vtkOpenGLRenderWindow* win = in.Window;
  win->MakeCurrent();
  while (glGetError() != GL_NO_ERROR)
  {
    // errors of earlier GL work are not ours to report
  }
  std::vector<int> total;
  std::string error;
  const BlockerQuerySettings settings = { this->NumberOfSlices, this->Resolution, this->Bias,
    in.Geometry.Center };
  bool ok = in.Query.Count(win, in.Lights[index], settings, points, total, error) &&
    RenderTarget::CheckError("counting blockers", error);
  if (!ok)
  {
    vtkErrorMacro("Cannot count the blockers: " << error << ".");
  }
  for (size_t i = 0; i < total.size(); ++i)
  {
    counts->SetValue(static_cast<vtkIdType>(i), total[i]);
  }
  return ok;
}

void vtkSlicemapTransmittancePass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  vtkSlicemapRendering::ReleaseInWindow(
    w, this->Internal->Window, [&] { this->Internal->Release(); });
}

void vtkSlicemapTransmittancePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DelegatePass: " << this->DelegatePass << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "NumberOfSlices: " << this->NumberOfSlices << "\n";
  os << indent
     << "AttenuationMode: " << (this->AttenuationMode == OPACITY ? "OPACITY" : "EXTINCTION")
     << "\n";
  os << indent << "BlockerOpacity: " << this->BlockerOpacity << "\n";
  os << indent << "ExtinctionCoefficient: " << this->ExtinctionCoefficient << "\n";
  os << indent << "Bias: " << this->Bias << "\n";
  os << indent << "LineWidth: " << this->LineWidth << "\n";
  os << indent << "AdaptiveSlices: " << this->AdaptiveSlices << "\n";
  os << indent << "FilterRadius: " << this->FilterRadius << "\n";
  os << indent << "SynchronizeTimings: " << this->SynchronizeTimings << "\n";
  os << indent << "UploadSeconds: " << this->UploadSeconds << "\n";
  os << indent << "BakeSeconds: " << this->BakeSeconds << "\n";
  os << indent << "ShadeSeconds: " << this->ShadeSeconds << "\n";
  os << indent << "NumberOfCasterTriangles: " << this->NumberOfCasterTriangles << "\n";
  os << indent << "NumberOfShadowingLights: " << this->Internal->Lights.size() << "\n";
}
