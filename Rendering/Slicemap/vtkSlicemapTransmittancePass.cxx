#include "vtkSlicemapTransmittancePass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLState.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkShaderProgram.h"
#include "vtkSlicemapCount.h"
#include "vtkSlicemapRenderTarget.h"
#include "vtkSlicemapRenderingInternals.h"
#include "vtkSlicemapTransmittanceDec.h"
#include "vtkSlicemapTransmittanceImpl.h"
#include "vtkSlicemapTransmittanceQueryFS.h"
#include "vtkSlicemapTransmittanceQueryVS.h"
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
#include <array>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace
{
using namespace vtkSlicemapRendering;
using Pass = vtkSlicemapTransmittancePass;

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void Cross(const double a[3], const double b[3], double out[3])
{
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

bool Normalize(double v[3])
{
  const double n = std::sqrt(Dot(v, v));
  if (!(n > 0))
  {
    return false;
  }
  v[0] /= n;
  v[1] /= n;
  v[2] /= n;
  return true;
}

/// One shadowing light's slicemaps.
struct LightMap;
void DeleteTextures(LightMap& map);

/// One shadowing light's slicemaps.
struct LightMap
{
  vtkSmartPointer<vtkLight> Light;
  int LightIndex = -1;       // among the renderer's switched-on lights (the shader's)
  double WorldToColumn[16];  // row-major, world coordinates
  bool Perspective = false;
  double SliceLength = 0;    // orthographic: world length of one slice
  double InvNear = 0, InvStep = 0; // perspective depth of slice coordinates
  double Position[3] = { 0, 0, 0 };
  double Direction[3] = { 0, 0, 1 }; // unit, from the light
  std::vector<GLuint> Textures; // one 2D array a group
  std::vector<int> Units;
  GLuint Ranges = 0;  // AdaptiveSlices: each column's (near, -far)
  bool Fitted = false; // baked with the ranges (the last Render()'s AdaptiveSlices)
  int RangeUnit = -1;
};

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

/**
 * Every visible actor with polydata that blocks light (the renderer's list,
 * not the culled one: props out of view still cast into it), and its opacity
 * in 1/64 steps.
 */
void CollectCasters(vtkRenderer* ren, int mode, double blockerOpacity,
  std::vector<vtkActor*>& casters, std::vector<double>& opacities)
{
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator pit;
  props->InitTraversal(pit);
  while (vtkProp* prop = props->GetNextProp(pit))
  {
    auto* actor = vtkActor::SafeDownCast(prop);
    vtkPolyData* pd = CasterInput(actor);
    const double opacity = !pd ? 0.0
      : mode == Pass::EXTINCTION ? 1.0
      : blockerOpacity >= 0 ? blockerOpacity
      : actor->GetProperty()->GetOpacity();
    if (pd && opacity > 0)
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
    it->second += static_cast<double>(CasterInput(casters[c])->GetNumberOfCells()) + 1;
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

// ---- fitting a light's map to the casters ---------------------------------

enum class Fit
{
  Fitted,
  Missed,    // no caster in front of the light or within its cone
  TooWide,   // a positional light sees the casters over more than 2 x 80 degrees
  Degenerate // the light's position and focal point coincide
};

/// A light's frame (eye, unit right, up, direction) and the casters' bounding
/// box corners in it, relative to the eye.
struct LightFrame
{
  double Eye[3], Right[3], Up[3], Direction[3];
  std::array<std::array<double, 3>, 8> Corners;
};

/// False when the light has no direction.
bool MakeLightFrame(vtkLight* light, const double bounds[6], LightFrame& frame)
{
  double* e = frame.Eye;
  double* d = frame.Direction;
  double f[3];
  light->GetTransformedPosition(e);
  light->GetTransformedFocalPoint(f);
  for (int k = 0; k < 3; ++k)
  {
    d[k] = f[k] - e[k];
  }
  if (!Normalize(d))
  {
    return false;
  }
  double up[3] = { 0, 0, 1 };
  if (std::abs(d[2]) > 0.9)
  {
    up[0] = 1;
    up[2] = 0;
  }
  Cross(d, up, frame.Right);
  Normalize(frame.Right);
  Cross(frame.Right, d, frame.Up);
  for (int c = 0; c < 8; ++c)
  {
    const double p[3] = { bounds[(c & 1) ? 1 : 0] - e[0], bounds[(c & 2) ? 3 : 2] - e[1],
      bounds[(c & 4) ? 5 : 4] - e[2] };
    frame.Corners[c] = { Dot(frame.Right, p), Dot(frame.Up, p), Dot(d, p) };
  }
  return true;
}

/// An orthographic map (a directional light) around the casters' box: rows
/// applied to (p - eye, 1).
void FitOrthographic(const LightFrame& frame, int res, int ns, double rows[4][4], LightMap& map)
{
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (const auto& c : frame.Corners)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], c[k]);
      hi[k] = std::max(hi[k], c[k]);
    }
  }
  const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
    (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  const double pad = 1e-3 * diag + 1e-12;
  const double extent = (std::max(hi[0] - lo[0], hi[1] - lo[1]) + 2 * pad) * (1.0 + 2.0 / res);
  const double z0 = lo[2] - pad, z1 = hi[2] + pad;
  const double scale = res / extent;
  for (int k = 0; k < 3; ++k)
  {
    rows[0][k] = scale * frame.Right[k];
    rows[1][k] = scale * frame.Up[k];
    rows[2][k] = ns / (z1 - z0) * frame.Direction[k];
  }
  rows[0][3] = res / 2.0 - scale * 0.5 * (lo[0] + hi[0]);
  rows[1][3] = res / 2.0 - scale * 0.5 * (lo[1] + hi[1]);
  rows[2][3] = -ns / (z1 - z0) * z0;
  rows[3][3] = 1;
  map.SliceLength = (z1 - z0) / ns;
}

/// The casters' corners' tangents across the light's right and up axes.
void TangentBounds(const LightFrame& frame, double lo[2], double hi[2])
{
  for (const auto& c : frame.Corners)
  {
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], c[k] / c[2]);
      hi[k] = std::max(hi[k], c[k] / c[2]);
    }
  }
}

/**
 * A perspective map's window on the casters (tangents lo .. hi across the
 * light's right and up axes, bounded by a spot light's cone) and its depth
 * range zNear .. zFar along the light's direction.
 */
Fit PerspectiveWindow(
  const LightFrame& frame, double cone, double lo[2], double hi[2], double& zNear, double& zFar)
{
  const bool spot = cone < 90.0;
  double zmin = VTK_DOUBLE_MAX, zmax = -VTK_DOUBLE_MAX;
  for (const auto& c : frame.Corners)
  {
    zmin = std::min(zmin, c[2]);
    zmax = std::max(zmax, c[2]);
  }
  if (!(zmax > 0))
  {
    return Fit::Missed; // every caster behind the light
  }
  lo[0] = lo[1] = VTK_DOUBLE_MAX;
  hi[0] = hi[1] = -VTK_DOUBLE_MAX;
  const bool allInFront = zmin > 1e-6 * zmax;
  if (allInFront)
  {
    TangentBounds(frame, lo, hi);
  }
  const double maxTangent = std::tan(vtkMath::RadiansFromDegrees(80.0));
  if (spot)
  {
    const double t = std::tan(vtkMath::RadiansFromDegrees(std::max(cone, 0.5)));
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = allInFront ? std::max(lo[k], -t) : -t;
      hi[k] = allInFront ? std::min(hi[k], t) : t;
    }
  }
  if (!spot && (!allInFront || std::max({ -lo[0], -lo[1], hi[0], hi[1] }) > maxTangent))
  {
    return Fit::TooWide;
  }
  if (!(hi[0] > lo[0]) || !(hi[1] > lo[1]))
  {
    return Fit::Missed; // the cone misses the casters
  }
  zNear = allInFront ? 0.999 * zmin : 1e-3 * zmax;
  zFar = 1.001 * zmax;
  return Fit::Fitted;
}

/// A perspective map (a positional or spot light): rows applied to (p - eye, 1).
Fit FitPerspective(
  const LightFrame& frame, double cone, int res, int ns, double rows[4][4], LightMap& map)
{
  double lo[2], hi[2], n = 0, f = 0;
  const Fit fit = PerspectiveWindow(frame, cone, lo, hi, n, f);
  if (fit != Fit::Fitted)
  {
    return fit;
  }
  const double* r = frame.Right;
  const double* u = frame.Up;
  const double* d = frame.Direction;
  const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]) * (1.0 + 2.0 / res);
  const double scale = res / extent;
  const double ca = 0.5 * (lo[0] + hi[0]), cb = 0.5 * (lo[1] + hi[1]);
  const double K = ns / (1.0 / n - 1.0 / f);
  for (int k = 0; k < 3; ++k)
  {
    rows[0][k] = scale * (r[k] - ca * d[k]) + res / 2.0 * d[k];
    rows[1][k] = scale * (u[k] - cb * d[k]) + res / 2.0 * d[k];
    rows[2][k] = K / n * d[k];
    rows[3][k] = d[k];
  }
  rows[2][3] = -K;
  map.Perspective = true;
  map.InvNear = 1.0 / n;
  map.InvStep = (1.0 / n - 1.0 / f) / ns;
  return Fit::Fitted;
}

/// The light's world-to-column map (res x res columns, ns slices) fitted to
/// the casters' bounds.
Fit FitLightMap(vtkLight* light, const double bounds[6], int res, int ns, LightMap& map)
{
  LightFrame frame;
  if (!MakeLightFrame(light, bounds, frame))
  {
    return Fit::Degenerate;
  }
  double rows[4][4] = {}; // applied to (p - e, 1)
  if (!light->GetPositional())
  {
    FitOrthographic(frame, res, ns, rows, map);
  }
  else
  {
    const Fit fit = FitPerspective(frame, light->GetConeAngle(), res, ns, rows, map);
    if (fit != Fit::Fitted)
    {
      return fit;
    }
  }
  // world = (p - e): fold the translation in
  for (int row = 0; row < 4; ++row)
  {
    for (int k = 0; k < 3; ++k)
    {
      map.WorldToColumn[row * 4 + k] = rows[row][k];
    }
    map.WorldToColumn[row * 4 + 3] = rows[row][3] - Dot(rows[row], frame.Eye);
  }
  std::copy(frame.Eye, frame.Eye + 3, map.Position);
  std::copy(frame.Direction, frame.Direction + 3, map.Direction);
  return Fit::Fitted;
}

// ---- blocker counts -------------------------------------------------------

/// Add one slicemap's counts (the query target's first channel, a point a
/// pixel) to `total`, -1 for points off the map; false when a point was not drawn.
bool AddCounts(const std::vector<float>& result, std::vector<int>& total, std::string& error)
{
  for (size_t i = 0; i < total.size(); ++i)
  {
    const float c = result[4 * i];
    if (c < -1.5f)
    {
      error = "the blocker count of point " + std::to_string(i) + " was not rendered";
      return false;
    }
    total[i] = (c < 0 || total[i] < 0) ? -1 : total[i] + static_cast<int>(c);
  }
  return true;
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
  // queries
  GLuint QueryVAO = 0, QueryVBO = 0, QueryFBO = 0, QueryTexture = 0;
  int QuerySize[2] = { 0, 0 };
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

  // ComputeBlockerCounts' steps
  bool CountBlockers(vtkOpenGLRenderWindow* win, const LightMap& map, vtkPoints* points,
    std::vector<int>& total, std::string& error);
  void PrepareQuery(int width, int height);
  void UploadQueryPoints(vtkShaderProgram* program, vtkPoints* points);
  void SetQueryUniforms(vtkShaderProgram* program, const LightMap& map, int width, int height);
  bool DrawQueries(vtkOpenGLRenderWindow* win, const LightMap& map, int unit, int width,
    int height, std::vector<int>& total, std::string& error);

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
  if (this->QueryVAO)
  {
    glDeleteBuffers(1, &this->QueryVBO);
    glDeleteVertexArrays(1, &this->QueryVAO);
    glDeleteFramebuffers(1, &this->QueryFBO);
  }
  if (this->QueryTexture)
  {
    glDeleteTextures(1, &this->QueryTexture);
  }
  this->Forget();
}

// The GL objects' names dropped without GL calls (their context is gone).
void vtkSlicemapTransmittancePass::Internals::Forget()
{
  this->Lights.clear();
  this->TextureResolution = this->TextureLayers = 0;
  this->Geometry.Forget();
  this->QueryVAO = this->QueryVBO = this->QueryFBO = this->QueryTexture = 0;
  this->QuerySize[0] = this->QuerySize[1] = 0;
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
    if (!haveCasters || light->LightTypeIsHeadlight() ||
      lights.size() >= static_cast<size_t>(MaximumNumberOfShadowingLights))
    {
      continue;
    }
    LightMap map;
    map.Light = light;
    map.LightIndex = index;
    const Fit fit = FitLightMap(
      light, this->Geometry.Bounds, this->Self->Resolution, this->Self->NumberOfSlices, map);
    if (fit == Fit::Degenerate)
    {
      vtkWarningWithObjectMacro(
        this->Self, "A light's position and focal point coincide: it casts no shadow.");
    }
    else if (fit == Fit::TooWide)
    {
      vtkWarningWithObjectMacro(this->Self,
        "A positional light sees its casters over more than 160 degrees (is it "
        "among them?): it casts no transmittance shadow. Use a spot light "
        "(cone angle below 90) or move it away.");
    }
    else if (fit == Fit::Fitted)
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
      << (this->Lights[j].Perspective ? "true" : "false") << ", smSliceLength" << n
      << ", smInvNear" << n << ", smInvStep" << n << ", smLightPositionVC" << n << ")" << maps
      << ");\n}\n";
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
      program->SetUniformi(
        ("smMap" + n + "_" + std::to_string(g)).c_str(), in.Lights[j].Units[g]);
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
  bool ok = in.CountBlockers(win, in.Lights[index], points, total, error) &&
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

// The counts of each point (`total`, summed over the light's groups): the
// query program draws a point a pixel, once a group.
bool vtkSlicemapTransmittancePass::Internals::CountBlockers(vtkOpenGLRenderWindow* win,
  const LightMap& map, vtkPoints* points, std::vector<int>& total, std::string& error)
{
  vtkShaderProgram* program = ReadyProgram(win, ShaderSource(vtkSlicemapTransmittanceQueryVS),
    std::string(), ShaderSource(vtkSlicemapTransmittanceQueryFS, vtkSlicemapCount),
    "glsl/vtkSlicemapTransmittanceQueryVS.glsl, vtkSlicemapTransmittanceQueryFS.glsl", error);
  if (!program)
  {
    return false;
  }
  const vtkIdType n = points->GetNumberOfPoints();
  const int width = static_cast<int>(std::min<vtkIdType>(n, 1024));
  const int height = static_cast<int>((n + width - 1) / width);
  this->PrepareQuery(width, height);
  this->UploadQueryPoints(program, points);
  this->SetQueryUniforms(program, map, width, height);
  vtkTextureUnitManager* units = win->GetTextureUnitManager();
  const int unit = units->Allocate();
  if (unit < 0)
  {
    error = "no texture unit is free for the blocker count";
    glBindVertexArray(0);
    return false;
  }
  program->SetUniformi("map", unit);
  // the ranges on a unit of their own, even unfitted (samplers of two types
  // must not share one)
  ScopedTextureUnit rangeUnit(win);
  if (rangeUnit.Unit < 0)
  {
    error = "no texture unit is free for the columns' depth ranges";
    units->Free(unit);
    glBindVertexArray(0);
    return false;
  }
  win->GetState()->vtkglActiveTexture(GL_TEXTURE0 + rangeUnit.Unit);
  glBindTexture(GL_TEXTURE_2D, map.Fitted ? map.Ranges : 0);
  program->SetUniformi("ranges", rangeUnit.Unit);
  program->SetUniformi("fitted", map.Fitted ? 1 : 0);
  total.assign(static_cast<size_t>(n), 0);
  const bool ok = this->DrawQueries(win, map, unit, width, height, total, error);
  units->Free(unit);
  win->GetState()->vtkglActiveTexture(GL_TEXTURE0 + rangeUnit.Unit);
  return ok;
}

// The query's GL objects, and its float target of width x height pixels.
void vtkSlicemapTransmittancePass::Internals::PrepareQuery(int width, int height)
{
  if (!this->QueryVAO)
  {
    glGenVertexArrays(1, &this->QueryVAO);
    glGenBuffers(1, &this->QueryVBO);
    glGenFramebuffers(1, &this->QueryFBO);
  }
  if (this->QuerySize[0] == width && this->QuerySize[1] == height)
  {
    return;
  }
  if (this->QueryTexture)
  {
    glDeleteTextures(1, &this->QueryTexture);
  }
  glGenTextures(1, &this->QueryTexture);
  glBindTexture(GL_TEXTURE_2D, this->QueryTexture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
  glBindTexture(GL_TEXTURE_2D, 0);
  this->QuerySize[0] = width;
  this->QuerySize[1] = height;
}

// The points relative to the casters' center, as float, bound to the
// program's `position` (the query's vertex array stays bound).
void vtkSlicemapTransmittancePass::Internals::UploadQueryPoints(
  vtkShaderProgram* program, vtkPoints* points)
{
  const vtkIdType n = points->GetNumberOfPoints();
  std::vector<float> xyz(3 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    for (int k = 0; k < 3; ++k)
    {
      xyz[3 * i + k] = static_cast<float>(p[k] - this->Geometry.Center[k]);
    }
  }
  glBindVertexArray(this->QueryVAO);
  glBindBuffer(GL_ARRAY_BUFFER, this->QueryVBO);
  glBufferData(GL_ARRAY_BUFFER, xyz.size() * sizeof(float), xyz.data(), GL_STREAM_DRAW);
  const GLint location = glGetAttribLocation(program->GetHandle(), "position");
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
}

void vtkSlicemapTransmittancePass::Internals::SetQueryUniforms(
  vtkShaderProgram* program, const LightMap& map, int width, int height)
{
  double centered[16];
  std::copy(map.WorldToColumn, map.WorldToColumn + 16, centered);
  for (int row = 0; row < 4; ++row)
  {
    centered[row * 4 + 3] += Dot(&map.WorldToColumn[row * 4], this->Geometry.Center);
  }
  float m[16];
  ToGL(centered, m);
  program->SetUniformMatrix4x4("worldToColumn", m);
  program->SetUniformi("width", width);
  program->SetUniformi("height", height);
  program->SetUniformi("smSlices", this->Self->NumberOfSlices);
  program->SetUniformi("smResolution", this->Self->Resolution);
  program->SetUniformf("smBias", static_cast<float>(this->Self->Bias));
}

// Draw and read back the points' counts in each of the light's maps.
bool vtkSlicemapTransmittancePass::Internals::DrawQueries(vtkOpenGLRenderWindow* win,
  const LightMap& map, int unit, int width, int height, std::vector<int>& total,
  std::string& error)
{
  RenderTarget target(win, this->QueryFBO, Combine::Replace);
  if (!target.Attach(&this->QueryTexture, 1, error))
  {
    return false;
  }
  vtkOpenGLState* state = win->GetState();
  std::vector<float> result(static_cast<size_t>(width) * height * 4);
  bool ok = true;
  for (size_t g = 0; g < map.Textures.size() && ok; ++g)
  {
    state->vtkglActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, map.Textures[g]);
    const float clear[4] = { -2, -2, -2, -2 };
    target.Clear(clear);
    target.DrawPoints(width, height, static_cast<vtkIdType>(total.size()));
    target.Read(0, 0, 0, width, height, GL_RGBA, GL_FLOAT, result.data());
    ok = AddCounts(result, total, error);
  }
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  return ok;
}

void vtkSlicemapTransmittancePass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  vtkSlicemapRendering::ReleaseInWindow(w, this->Internal->Window, [&] { this->Internal->Release(); });
}

void vtkSlicemapTransmittancePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DelegatePass: " << this->DelegatePass << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "NumberOfSlices: " << this->NumberOfSlices << "\n";
  os << indent << "AttenuationMode: "
     << (this->AttenuationMode == OPACITY ? "OPACITY" : "EXTINCTION") << "\n";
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
