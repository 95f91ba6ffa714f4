#include "vtkSlicemapTransmittancePass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkShaderProgram.h"
#include "vtkSlicemapCount.h"
#include "vtkSlicemapRenderingInternals.h"
#include "vtkSmartPointer.h"
#include "vtkTextureUnitManager.h"
#include "vtkTimerLog.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

namespace
{
using namespace vtkSlicemapRendering;

const char* QueryVertexShader = R"(#version 330 core
in vec3 position;
uniform mat4 worldToColumn;
uniform int width;
uniform int height;
flat out vec3 column;
void main()
{
  vec4 h = worldToColumn * vec4(position, 1.0);
  column = h.w > 0.0 ? h.xyz / h.w : vec3(-1.0e6);
  vec2 pixel = vec2(float(gl_VertexID % width), float(gl_VertexID / width)) + 0.5;
  gl_Position = vec4(pixel / vec2(float(width), float(height)) * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* QueryFragmentShaderBody = R"(
flat in vec3 column;
uniform usampler2DArray map;
uniform int smSlices;
uniform int smResolution;
uniform float smBias;
out vec4 result;
void main()
{
  ivec2 col = ivec2(floor(column.xy));
  if (any(lessThan(col, ivec2(0))) || any(greaterThanEqual(col, ivec2(smResolution))))
  {
    result = vec4(-1.0, -1.0, -1.0, -1.0);
    return;
  }
  int slice = int(clamp(floor(column.z - smBias), 0.0, float(smSlices)));
  result = vec4(float(smCount(map, col, slice)), float(col.x), float(col.y), float(slice));
}
)";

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
}

struct vtkSlicemapTransmittancePass::Internals
{
  struct LightMap
  {
    vtkSmartPointer<vtkLight> Light;
    int LightIndex = -1;       // among the renderer's switched-on lights (the shader's)
    double WorldToColumn[16];  // row-major, world coordinates
    bool Perspective = false;
    double SliceLength = 0;    // orthographic: world length of one slice
    double InvNear = 0, InvStep = 0; // perspective depth of slice coordinates
    double Position[3] = { 0, 0, 0 };
    std::vector<GLuint> Textures; // one 2D array a group
    std::vector<int> Units;
  };

  vtkSmartPointer<vtkOpenGLRenderWindow> Window;
  GeometryBuffer Geometry;
  // slicemaps
  std::vector<LightMap> Lights;
  int TextureResolution = 0, TextureLayers = 0;
  // queries
  GLuint QueryVAO = 0, QueryVBO = 0, QueryFBO = 0, QueryTexture = 0;
  int QuerySize[2] = { 0, 0 };
  // shading
  std::string FragmentDeclaration, FragmentImplementation, ShaderKey;
  vtkTimeStamp ShaderTime;
  std::vector<int> ShadowOfLight; // a switched-on light's slicemap index, or -1
  double ViewToColumn[MaximumNumberOfShadowingLights][16];
  double LightPositionVC[MaximumNumberOfShadowingLights][3];

  void ReleaseTextures()
  {
    for (auto& light : this->Lights)
    {
      if (!light.Textures.empty())
      {
        glDeleteTextures(static_cast<GLsizei>(light.Textures.size()), light.Textures.data());
      }
      light.Textures.clear();
    }
  }

  void Release()
  {
    this->ReleaseTextures();
    this->Lights.clear();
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
    this->QueryVAO = this->QueryVBO = this->QueryFBO = this->QueryTexture = 0;
    this->QuerySize[0] = this->QuerySize[1] = 0;
  }
};

vtkStandardNewMacro(vtkSlicemapTransmittancePass);

vtkSlicemapTransmittancePass::vtkSlicemapTransmittancePass()
  : Internal(new Internals)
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
  vtkOpenGLClearErrorMacro();
  int major = 0, minor = 0;
  win->GetOpenGLVersion(major, minor);
  bool ok = major * 10 + minor >= 33;
  if (!ok)
  {
    vtkErrorMacro("Transmittance shadows need OpenGL 3.3; this context offers "
      << major << "." << minor << ": rendering without them.");
  }

  // 1. Casters: every visible actor with polydata (the renderer's list, not
  // the culled one: props out of view still cast into it), grouped by opacity.
  double t0 = vtkTimerLog::GetUniversalTime();
  std::vector<vtkActor*> casters;
  std::vector<double> opacities;
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator pit;
  props->InitTraversal(pit);
  while (vtkProp* prop = props->GetNextProp(pit))
  {
    auto* actor = vtkActor::SafeDownCast(prop);
    vtkPolyData* pd = ok ? CasterInput(actor) : nullptr;
    const double opacity = !pd ? 0.0
      : this->AttenuationMode == EXTINCTION ? 1.0
      : this->BlockerOpacity >= 0 ? this->BlockerOpacity
      : actor->GetProperty()->GetOpacity();
    if (pd && opacity > 0)
    {
      casters.push_back(actor);
      opacities.push_back(std::round(opacity * 64.0) / 64.0);
    }
  }
  // groups of equal opacity (1/64 steps), at most MaximumNumberOfOpacityGroups:
  // the closest neighbours merged, weighted by cells
  std::vector<std::pair<double, double>> groups; // opacity, weight
  std::vector<int> groupOf;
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
  while (groups.size() > static_cast<size_t>(MaximumNumberOfOpacityGroups))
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
  std::vector<double> groupOpacity;
  for (const auto& g : groups)
  {
    groupOpacity.push_back(g.first);
  }
  if (ok)
  {
    win->MakeCurrent();
    in.Geometry.Update(casters, groupOf, groupOpacity);
    this->NumberOfCasterTriangles = in.Geometry.NumberOfTriangles;
  }
  const double t1 = vtkTimerLog::GetUniversalTime();
  this->UploadSeconds = t1 - t0;

  // 2. Each light's column space, fitted to the casters.
  std::vector<Internals::LightMap> lights;
  std::vector<int> shadowOfLight;
  const bool haveCasters = ok && !in.Geometry.Groups.empty();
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
    Internals::LightMap map;
    map.Light = light;
    map.LightIndex = index;
    double e[3], f[3], d[3];
    light->GetTransformedPosition(e);
    light->GetTransformedFocalPoint(f);
    for (int k = 0; k < 3; ++k)
    {
      d[k] = f[k] - e[k];
    }
    if (!Normalize(d))
    {
      vtkWarningMacro("A light's position and focal point coincide: it casts no shadow.");
      continue;
    }
    double up[3] = { 0, 0, 1 };
    if (std::abs(d[2]) > 0.9)
    {
      up[0] = 1;
      up[2] = 0;
    }
    double r[3], u[3];
    Cross(d, up, r);
    Normalize(r);
    Cross(r, d, u);
    // casters' corners in the light's frame (relative to e)
    std::array<std::array<double, 3>, 8> corners;
    for (int c = 0; c < 8; ++c)
    {
      const double p[3] = { in.Geometry.Bounds[(c & 1) ? 1 : 0] - e[0], in.Geometry.Bounds[(c & 2) ? 3 : 2] - e[1],
        in.Geometry.Bounds[(c & 4) ? 5 : 4] - e[2] };
      corners[c] = { Dot(r, p), Dot(u, p), Dot(d, p) };
    }
    const int res = this->Resolution, ns = this->NumberOfSlices;
    double rows[4][4] = {}; // applied to (p - e, 1)
    if (!light->GetPositional())
    {
      double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
      double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
      for (const auto& c : corners)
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
        rows[0][k] = scale * r[k];
        rows[1][k] = scale * u[k];
        rows[2][k] = ns / (z1 - z0) * d[k];
      }
      rows[0][3] = res / 2.0 - scale * 0.5 * (lo[0] + hi[0]);
      rows[1][3] = res / 2.0 - scale * 0.5 * (lo[1] + hi[1]);
      rows[2][3] = -ns / (z1 - z0) * z0;
      rows[3][3] = 1;
      map.SliceLength = (z1 - z0) / ns;
    }
    else
    {
      const double cone = light->GetConeAngle();
      const bool spot = cone < 90.0;
      double zmin = VTK_DOUBLE_MAX, zmax = -VTK_DOUBLE_MAX;
      for (const auto& c : corners)
      {
        zmin = std::min(zmin, c[2]);
        zmax = std::max(zmax, c[2]);
      }
      if (!(zmax > 0))
      {
        continue; // every caster behind the light
      }
      double lo[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX }, hi[2] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
      const bool allInFront = zmin > 1e-6 * zmax;
      if (allInFront)
      {
        for (const auto& c : corners)
        {
          for (int k = 0; k < 2; ++k)
          {
            lo[k] = std::min(lo[k], c[k] / c[2]);
            hi[k] = std::max(hi[k], c[k] / c[2]);
          }
        }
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
      if (!spot &&
        (!allInFront ||
          std::max({ -lo[0], -lo[1], hi[0], hi[1] }) > maxTangent))
      {
        vtkWarningMacro("A positional light sees its casters over more than 160 degrees (is it "
                        "among them?): it casts no transmittance shadow. Use a spot light "
                        "(cone angle below 90) or move it away.");
        continue;
      }
      if (!(hi[0] > lo[0]) || !(hi[1] > lo[1]))
      {
        continue; // the cone misses the casters
      }
      const double n = allInFront ? 0.999 * zmin : 1e-3 * zmax, f = 1.001 * zmax;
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
    }
    // world = (p - e): fold the translation in
    for (int row = 0; row < 4; ++row)
    {
      for (int k = 0; k < 3; ++k)
      {
        map.WorldToColumn[row * 4 + k] = rows[row][k];
      }
      map.WorldToColumn[row * 4 + 3] = rows[row][3] - Dot(rows[row], e);
    }
    std::copy(e, e + 3, map.Position);
    shadowOfLight.back() = static_cast<int>(lights.size());
    lights.push_back(map);
  }

  // 3. Bake: one slicemap a light and opacity group, into 2D-array textures
  // (kept while their size holds).
  const int layers = (this->NumberOfSlices + SlicesPerTarget - 1) / SlicesPerTarget;
  vtkOpenGLState* state = win->GetState();
  if (!lights.empty())
  {
    win->MakeCurrent();
  }
  if (in.TextureResolution != this->Resolution || in.TextureLayers != layers)
  {
    in.ReleaseTextures();
    in.TextureResolution = this->Resolution;
    in.TextureLayers = layers;
  }
  for (size_t j = 0; j < lights.size() && j < in.Lights.size(); ++j)
  {
    lights[j].Textures.swap(in.Lights[j].Textures);
  }
  for (size_t j = lights.size(); j < in.Lights.size(); ++j)
  {
    if (!in.Lights[j].Textures.empty())
    {
      glDeleteTextures(
        static_cast<GLsizei>(in.Lights[j].Textures.size()), in.Lights[j].Textures.data());
    }
  }
  in.Lights.swap(lights);
  in.ShadowOfLight = shadowOfLight;
  const size_t numberOfGroups = in.Geometry.Groups.size();
  for (auto& map : in.Lights)
  {
    while (map.Textures.size() > numberOfGroups)
    {
      glDeleteTextures(1, &map.Textures.back());
      map.Textures.pop_back();
    }
    while (map.Textures.size() < numberOfGroups)
    {
      map.Textures.push_back(
        CreateSlicemapTexture(this->Resolution, this->Resolution, this->NumberOfSlices));
    }
  }
  for (size_t j = 0; j < in.Lights.size(); ++j)
  {
    std::string error;
    if (!Bake(win, in.Geometry, in.Lights[j].WorldToColumn, this->Resolution, this->Resolution,
          this->NumberOfSlices, this->AttenuationMode == EXTINCTION, in.Lights[j].Textures, error))
    {
      vtkErrorMacro("Cannot build the transmittance slicemaps: " << error << ".");
      in.ReleaseTextures();
      in.Lights.clear();
      std::fill(in.ShadowOfLight.begin(), in.ShadowOfLight.end(), -1);
      break;
    }
  }
  if (this->SynchronizeTimings && !in.Lights.empty())
  {
    glFinish();
  }
  const double t2 = vtkTimerLog::GetUniversalTime();
  this->BakeSeconds = t2 - t1;

  // 4. Shade: the delegate renders; the mappers take our code and uniforms.
  std::ostringstream key;
  key << this->AttenuationMode << " " << this->FilterRadius << " " << in.Geometry.Groups.size() << " |";
  for (int j : in.ShadowOfLight)
  {
    key << " " << j << (j >= 0 && in.Lights[j].Perspective ? "p" : "");
  }
  if (key.str() != in.ShaderKey)
  {
    in.ShaderKey = key.str();
    in.ShaderTime.Modified();
    std::ostringstream dec, impl;
    dec << "//VTK::Light::Dec\n";
    if (!in.Lights.empty())
    {
      dec << vtkSlicemapCount
          << "uniform int smSlices;\nuniform int smResolution;\nuniform float smBias;\n"
             "uniform float smSigma;\n"
             "float smAttenuate(float alpha, uint n)\n"
             "{\n  return n == 0u ? 1.0 : pow(max(1.0 - alpha, 0.0), float(n));\n}\n";
      for (size_t g = 0; g < in.Geometry.Groups.size(); ++g)
      {
        dec << "uniform float smAlpha" << g << ";\n";
      }
      const int R = this->FilterRadius;
      for (size_t j = 0; j < in.Lights.size(); ++j)
      {
        const bool perspective = in.Lights[j].Perspective;
        dec << "uniform mat4 smTransform" << j << ";\n"
            << "uniform float smSliceLength" << j << ";\n"
            << "uniform float smInvNear" << j << ";\n"
            << "uniform float smInvStep" << j << ";\n"
            << "uniform vec3 smLightPositionVC" << j << ";\n";
        for (size_t g = 0; g < in.Geometry.Groups.size(); ++g)
        {
          dec << "uniform usampler2DArray smMap" << j << "_" << g << ";\n";
        }
        dec << "float smLight" << j << "(vec4 vc)\n{\n"
            << "  vec4 h = smTransform" << j << " * vc;\n"
            << "  if (h.w <= 0.0) return 1.0;\n"
            << "  vec3 c = h.xyz / h.w;\n"
            << "  int slice = int(clamp(floor(c.z - smBias), 0.0, float(smSlices)));\n"
            << "  float sum = 0.0;\n";
        if (R == 0)
        {
          dec << "  ivec2 base = ivec2(floor(c.xy));\n"
              << "  {\n    ivec2 col = base;\n    float weight = 1.0;\n";
        }
        else
        {
          // a box of 2R - 1 columns moved smoothly with the fragment: the
          // end columns weighted by the fragment's fraction (bilinear for R = 1)
          dec << "  vec2 q = c.xy - 0.5;\n"
              << "  ivec2 base = ivec2(floor(q));\n"
              << "  vec2 fr = q - floor(q);\n"
              << "  for (int dy = " << 1 - R << "; dy <= " << R << "; ++dy)\n"
              << "  for (int dx = " << 1 - R << "; dx <= " << R << "; ++dx)\n  {\n"
              << "    ivec2 col = base + ivec2(dx, dy);\n"
              << "    float wx = dx == " << 1 - R << " ? 1.0 - fr.x : (dx == " << R
              << " ? fr.x : 1.0);\n"
              << "    float wy = dy == " << 1 - R << " ? 1.0 - fr.y : (dy == " << R
              << " ? fr.y : 1.0);\n"
              << "    float weight = wx * wy;\n";
        }
        dec << "    float t = 1.0;\n"
            << "    if (all(greaterThanEqual(col, ivec2(0))) && all(lessThan(col, ivec2(smResolution))))\n"
            << "    {\n";
        if (this->AttenuationMode == OPACITY)
        {
          for (size_t g = 0; g < in.Geometry.Groups.size(); ++g)
          {
            dec << "      t *= smAttenuate(smAlpha" << g << ", smCount(smMap" << j << "_" << g
                << ", col, slice));\n";
          }
        }
        else if (perspective)
        {
          dec << "      float len = smFilledDepth(smMap" << j << "_0, col, slice, smInvNear" << j
              << ", smInvStep" << j << ") * length(vc.xyz - smLightPositionVC" << j
              << ") / h.w;\n"
              << "      t = exp(-smSigma * len);\n";
        }
        else
        {
          dec << "      t = exp(-smSigma * float(smCount(smMap" << j << "_0, col, slice)) * "
              << "smSliceLength" << j << ");\n";
        }
        const int width = R == 0 ? 1 : 2 * R - 1;
        dec << "    }\n    sum += weight * t;\n  }\n"
            << "  return sum / " << width * width << ".0;\n}\n";
      }
      for (size_t i = 0; i < in.ShadowOfLight.size(); ++i)
      {
        if (in.ShadowOfLight[i] >= 0)
        {
          impl << "  float smT" << i << " = smLight" << in.ShadowOfLight[i] << "(vertexVC);\n";
        }
      }
    }
    impl << "//VTK::Light::Impl\n";
    in.FragmentDeclaration = dec.str();
    in.FragmentImplementation = impl.str();
  }

  // per-frame uniforms: view to each light's column space
  vtkMatrix4x4* worldToView = ren->GetActiveCamera()->GetModelViewTransformMatrix();
  vtkNew<vtkMatrix4x4> viewToWorld;
  vtkMatrix4x4::Invert(worldToView, viewToWorld);
  for (size_t j = 0; j < in.Lights.size(); ++j)
  {
    vtkMatrix4x4::Multiply4x4(in.Lights[j].WorldToColumn, &viewToWorld->Element[0][0], in.ViewToColumn[j]);
    double p[4] = { in.Lights[j].Position[0], in.Lights[j].Position[1], in.Lights[j].Position[2], 1 };
    double q[4];
    worldToView->MultiplyPoint(p, q);
    for (int k = 0; k < 3; ++k)
    {
      in.LightPositionVC[j][k] = q[k] / q[3];
    }
  }
  vtkTextureUnitManager* units = win->GetTextureUnitManager();
  for (auto& map : in.Lights)
  {
    map.Units.clear();
    for (GLuint texture : map.Textures)
    {
      const int unit = units->Allocate();
      if (unit < 0)
      {
        vtkErrorMacro("No texture unit is free for a slicemap.");
        break;
      }
      state->vtkglActiveTexture(GL_TEXTURE0 + unit);
      glBindTexture(GL_TEXTURE_2D_ARRAY, texture);
      map.Units.push_back(unit);
    }
  }
  this->PreRender(s);
  this->DelegatePass->Render(s);
  this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
  this->PostRender(s);
  for (auto& map : in.Lights)
  {
    for (int unit : map.Units)
    {
      state->vtkglActiveTexture(GL_TEXTURE0 + unit);
      glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
      units->Free(unit);
    }
    map.Units.clear();
  }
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
  const auto& shadowOf = this->Internal->ShadowOfLight;
  for (size_t i = 0; i < shadowOf.size() && !this->Internal->Lights.empty(); ++i)
  {
    if (shadowOf[i] < 0)
    {
      continue;
    }
    std::ostringstream from, to;
    from << "diffuse += (df * lightColor" << i << ");";
    to << "diffuse += (df * smT" << i << " * lightColor" << i << ");";
    vtkShaderProgram::Substitute(fragmentShader, from.str(), to.str(), false);
    from.str("");
    to.str("");
    from << "specular += (sf * lightColor" << i << ");";
    to << "specular += (sf * smT" << i << " * lightColor" << i << ");";
    vtkShaderProgram::Substitute(fragmentShader, from.str(), to.str(), false);
    from.str("");
    to.str("");
    from << "radiance = lightColor" << i << ";";
    to << "radiance = smT" << i << " * lightColor" << i << ";";
    vtkShaderProgram::Substitute(fragmentShader, from.str(), to.str(), false);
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
    program->SetUniformf(("smSliceLength" + n).c_str(), static_cast<float>(in.Lights[j].SliceLength));
    program->SetUniformf(("smInvNear" + n).c_str(), static_cast<float>(in.Lights[j].InvNear));
    program->SetUniformf(("smInvStep" + n).c_str(), static_cast<float>(in.Lights[j].InvStep));
    program->SetUniform3f(("smLightPositionVC" + n).c_str(), in.LightPositionVC[j]);
    for (size_t g = 0; g < in.Lights[j].Units.size(); ++g)
    {
      program->SetUniformi(
        ("smMap" + n + "_" + std::to_string(g)).c_str(), in.Lights[j].Units[g]);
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
  std::string fragment = std::string("#version 330 core\n") + vtkSlicemapCount + QueryFragmentShaderBody;
  vtkShaderProgram* program =
    win->GetShaderCache()->ReadyShaderProgram(QueryVertexShader, fragment.c_str(), "");
  if (!program || !program->GetCompiled())
  {
    vtkErrorMacro("Could not build the blocker count program.");
    return false;
  }
  const int width = static_cast<int>(std::min<vtkIdType>(n, 1024));
  const int height = static_cast<int>((n + width - 1) / width);
  if (!in.QueryVAO)
  {
    glGenVertexArrays(1, &in.QueryVAO);
    glGenBuffers(1, &in.QueryVBO);
    glGenFramebuffers(1, &in.QueryFBO);
  }
  if (in.QuerySize[0] != width || in.QuerySize[1] != height)
  {
    if (in.QueryTexture)
    {
      glDeleteTextures(1, &in.QueryTexture);
    }
    glGenTextures(1, &in.QueryTexture);
    glBindTexture(GL_TEXTURE_2D, in.QueryTexture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    glBindTexture(GL_TEXTURE_2D, 0);
    in.QuerySize[0] = width;
    in.QuerySize[1] = height;
  }
  std::vector<float> xyz(3 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    for (int k = 0; k < 3; ++k)
    {
      xyz[3 * i + k] = static_cast<float>(p[k] - in.Geometry.Center[k]);
    }
  }
  glBindVertexArray(in.QueryVAO);
  glBindBuffer(GL_ARRAY_BUFFER, in.QueryVBO);
  glBufferData(GL_ARRAY_BUFFER, xyz.size() * sizeof(float), xyz.data(), GL_STREAM_DRAW);
  const GLint location = glGetAttribLocation(program->GetHandle(), "position");
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);

  const Internals::LightMap& map = in.Lights[index];
  double centered[16];
  std::copy(map.WorldToColumn, map.WorldToColumn + 16, centered);
  for (int row = 0; row < 4; ++row)
  {
    centered[row * 4 + 3] += Dot(&map.WorldToColumn[row * 4], in.Geometry.Center);
  }
  float m[16];
  ToGL(centered, m);
  program->SetUniformMatrix4x4("worldToColumn", m);
  program->SetUniformi("width", width);
  program->SetUniformi("height", height);
  program->SetUniformi("smSlices", this->NumberOfSlices);
  program->SetUniformi("smResolution", this->Resolution);
  program->SetUniformf("smBias", static_cast<float>(this->Bias));

  vtkOpenGLState* state = win->GetState();
  vtkTextureUnitManager* units = win->GetTextureUnitManager();
  const int unit = units->Allocate();
  if (unit < 0)
  {
    vtkErrorMacro("No texture unit is free for the blocker count.");
    glBindVertexArray(0);
    return false;
  }
  program->SetUniformi("map", unit);
  std::vector<float> result(static_cast<size_t>(width) * height * 4);
  std::vector<int> total(n, 0);
  bool ok = true;
  state->PushFramebufferBindings();
  {
    vtkOpenGLState::ScopedglViewport viewportSaver(state);
    vtkOpenGLState::ScopedglEnableDisable scissorSaver(state, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND);
    state->vtkglBindFramebuffer(GL_FRAMEBUFFER, in.QueryFBO);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, in.QueryTexture, 0);
    GLenum buffer = GL_COLOR_ATTACHMENT0;
    state->vtkglDrawBuffers(1, &buffer);
    state->vtkglReadBuffer(GL_COLOR_ATTACHMENT0);
    state->vtkglViewport(0, 0, width, height);
    state->vtkglPointSize(1.0f);
    state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
    for (size_t g = 0; g < map.Textures.size() && ok; ++g)
    {
      state->vtkglActiveTexture(GL_TEXTURE0 + unit);
      glBindTexture(GL_TEXTURE_2D_ARRAY, map.Textures[g]);
      const float clear[4] = { -2, -2, -2, -2 };
      glClearBufferfv(GL_COLOR, 0, clear);
      glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
      glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, result.data());
      for (vtkIdType i = 0; i < n; ++i)
      {
        const float c = result[4 * i];
        if (c < -1.5f)
        {
          vtkErrorMacro("The blocker count of point " << i << " was not rendered.");
          ok = false;
          break;
        }
        total[i] = (c < 0 || total[i] < 0) ? -1 : total[i] + static_cast<int>(c);
      }
    }
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  }
  state->PopFramebufferBindings();
  units->Free(unit);
  glBindVertexArray(0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    counts->SetValue(i, total[i]);
  }
  const GLenum glError = glGetError();
  if (glError != GL_NO_ERROR)
  {
    vtkErrorMacro("OpenGL error " << glError << " while counting blockers.");
    ok = false;
  }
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
  os << indent << "FilterRadius: " << this->FilterRadius << "\n";
  os << indent << "SynchronizeTimings: " << this->SynchronizeTimings << "\n";
  os << indent << "UploadSeconds: " << this->UploadSeconds << "\n";
  os << indent << "BakeSeconds: " << this->BakeSeconds << "\n";
  os << indent << "ShadeSeconds: " << this->ShadeSeconds << "\n";
  os << indent << "NumberOfCasterTriangles: " << this->NumberOfCasterTriangles << "\n";
  os << indent << "NumberOfShadowingLights: " << this->Internal->Lights.size() << "\n";
}
