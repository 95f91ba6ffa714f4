#include "vtkSlicemapRenderingInternals.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderPass.h"
#include "vtkRenderState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureUnitManager.h"
#include "vtkSlicemapBakeVS.h"
#include "vtkSlicemapGPUVoxelizer.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace vtkSlicemapRendering
{
void AppendTriangles(vtkPolyData* pd, vtkIdType base, std::vector<unsigned int>& indices)
{
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      indices.push_back(static_cast<unsigned int>(base + ids[0]));
      indices.push_back(static_cast<unsigned int>(base + ids[k]));
      indices.push_back(static_cast<unsigned int>(base + ids[k + 1]));
    }
  }
  vtkCellArray* strips = pd->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      const bool even = (k % 2) == 0;
      indices.push_back(static_cast<unsigned int>(base + ids[k]));
      indices.push_back(static_cast<unsigned int>(base + ids[even ? k + 1 : k + 2]));
      indices.push_back(static_cast<unsigned int>(base + ids[even ? k + 2 : k + 1]));
    }
  }
}

std::string ShaderSource(const char* glsl, const std::string& defines)
{
  static const std::string tag = "//VTK::Slicemap::Dec";
  std::string source = glsl;
  const size_t at = source.find(tag);
  if (at != std::string::npos)
  {
    const auto tagLine = 1 + std::count(source.begin(), source.begin() + at, '\n');
    vtkShaderProgram::Substitute(
      source, tag, defines + "#line " + std::to_string(tagLine + 1), false);
  }
  return source;
}

vtkShaderProgram* ReadyProgram(vtkOpenGLRenderWindow* window, const std::string& vertex,
  const std::string& geometry, const std::string& fragment, const std::string& files,
  std::string& error)
{
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(
    vertex.c_str(), fragment.c_str(), geometry.c_str());
  if (!program || !program->GetCompiled())
  {
    error = "could not build the shader program of " + files +
      " (the log above names the failing shader and line)";
    return nullptr;
  }
  return program;
}

void ToGL(const double m[16], float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c * 4 + r] = static_cast<float>(m[r * 4 + c]);
    }
  }
}

vtkPolyData* CasterInput(vtkActor* actor)
{
  if (!actor || !actor->GetVisibility())
  {
    return nullptr;
  }
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  if (!mapper)
  {
    return nullptr;
  }
  mapper->Update();
  vtkPolyData* pd = mapper->GetInput();
  return pd && pd->GetNumberOfPoints() > 0 ? pd : nullptr;
}

namespace
{
// What Update() uploads, to skip an unchanged scene: each caster (actor,
// input time, group, matrix) and the groups' opacities.
std::vector<double> UploadSignature(const std::vector<vtkActor*>& actors,
  const std::vector<vtkPolyData*>& inputs, const std::vector<int>& groupOf,
  const std::vector<double>& groupOpacity, double lineWidth)
{
  std::vector<double> signature(1, lineWidth);
  for (size_t a = 0; a < actors.size(); ++a)
  {
    if (!inputs[a])
    {
      continue;
    }
    vtkMatrix4x4* m = actors[a]->GetMatrix();
    signature.push_back(static_cast<double>(reinterpret_cast<uintptr_t>(actors[a])));
    signature.push_back(static_cast<double>(inputs[a]->GetMTime()));
    signature.push_back(groupOf[a]);
    signature.insert(signature.end(), &m->Element[0][0], &m->Element[0][0] + 16);
  }
  signature.insert(signature.end(), groupOpacity.begin(), groupOpacity.end());
  return signature;
}

// The points of pd moved by the matrix m, appended to `world` (xyz); `bounds` grown.
void AppendWorldPoints(vtkPolyData* pd, vtkMatrix4x4* m, std::vector<double>& world, double bounds[6])
{
  const vtkIdType np = pd->GetNumberOfPoints();
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[4] = { 0, 0, 0, 1 };
    pd->GetPoint(i, p);
    double q[4];
    m->MultiplyPoint(p, q);
    for (int k = 0; k < 3; ++k)
    {
      world.push_back(q[k] / q[3]);
      bounds[2 * k] = std::min(bounds[2 * k], q[k] / q[3]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], q[k] / q[3]);
    }
  }
}
}

void GeometryBuffer::Update(const std::vector<vtkActor*>& actors, const std::vector<int>& groupOf,
  const std::vector<double>& groupOpacity, double lineWidth)
{
  std::vector<vtkPolyData*> inputs;
  for (vtkActor* actor : actors)
  {
    inputs.push_back(CasterInput(actor));
  }
  std::vector<double> signature =
    UploadSignature(actors, inputs, groupOf, groupOpacity, lineWidth);
  if (signature == this->Signature && this->VAO)
  {
    return;
  }
  this->Signature = signature;
  this->LineWidth = lineWidth;
  this->LinePoints.clear();
  this->LineStarts.assign(1, 0);
  std::vector<double> world;
  std::vector<std::vector<unsigned int>> indices(groupOpacity.size()), ribbons(indices);
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (size_t a = 0; a < actors.size(); ++a)
  {
    if (inputs[a])
    {
      const vtkIdType base = static_cast<vtkIdType>(world.size() / 3);
      AppendWorldPoints(inputs[a], actors[a]->GetMatrix(), world, bounds);
      AppendTriangles(inputs[a], base, indices[groupOf[a]]);
      this->AppendRibbons(inputs[a], base, world, ribbons[groupOf[a]]);
    }
  }
  // the ribbons' vertices after the meshes' points, placed by FaceRibbons
  this->FirstRibbonVertex = static_cast<vtkIdType>(world.size() / 3);
  for (size_t g = 0; g < ribbons.size(); ++g)
  {
    for (unsigned int i : ribbons[g])
    {
      indices[g].push_back(static_cast<unsigned int>(this->FirstRibbonVertex + i));
    }
  }
  world.resize(world.size() + 2 * this->LinePoints.size());
  const double pad = this->LinePoints.empty() ? 0.0 : 0.5 * lineWidth; // the ribbons' reach
  for (int k = 0; k < 6; ++k)
  {
    this->Bounds[k] = bounds[k] + (k % 2 ? pad : -pad);
  }
  for (int k = 0; k < 3; ++k)
  {
    this->Center[k] = world.empty() ? 0.0 : 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
  }
  const std::vector<unsigned int> sorted = this->SortByGroup(indices, groupOpacity);
  this->Upload(world, sorted);
  if (this->WithNormals)
  {
    this->UploadNormals(world, sorted);
  }
}

void GeometryBuffer::UploadNormals(
  const std::vector<double>& world, const std::vector<unsigned int>& indices)
{
  std::vector<double> sum(world.size(), 0.0);
  for (size_t t = 0; t + 2 < indices.size(); t += 3)
  {
    const double* a = &world[3 * indices[t]];
    const double* b = &world[3 * indices[t + 1]];
    const double* c = &world[3 * indices[t + 2]];
    const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double ac[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double n[3]; // twice the triangle's area along its normal
    vtkMath::Cross(ab, ac, n);
    for (int v = 0; v < 3; ++v)
    {
      for (int k = 0; k < 3; ++k)
      {
        sum[3 * indices[t + v] + k] += n[k];
      }
    }
  }
  std::vector<float> normals(sum.size());
  for (size_t i = 0; i + 2 < sum.size(); i += 3)
  {
    vtkMath::Normalize(&sum[i]);
    std::copy(&sum[i], &sum[i] + 3, normals.begin() + static_cast<std::ptrdiff_t>(i));
  }
  if (!this->NBO)
  {
    glGenBuffers(1, &this->NBO);
  }
  glBindBuffer(GL_ARRAY_BUFFER, this->NBO);
  glBufferData(GL_ARRAY_BUFFER, normals.size() * sizeof(float), normals.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GeometryBuffer::AppendRibbons(vtkPolyData* pd, vtkIdType base,
  const std::vector<double>& world, std::vector<unsigned int>& indices)
{
  vtkCellArray* lines = pd->GetLines();
  if (!(this->LineWidth > 0) || lines->GetNumberOfCells() == 0)
  {
    return;
  }
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (lines->InitTraversal(); lines->GetNextCell(n, ids);)
  {
    if (n < 2)
    {
      continue;
    }
    // vertex 2i: point i - width / 2 * s, 2i + 1: point i + width / 2 * s
    const auto first = static_cast<unsigned int>(2 * (this->LinePoints.size() / 3));
    for (vtkIdType k = 0; k < n; ++k)
    {
      const double* p = &world[3 * (base + ids[k])];
      this->LinePoints.insert(this->LinePoints.end(), p, p + 3);
    }
    for (unsigned int k = 0; k + 1 < static_cast<unsigned int>(n); ++k)
    {
      const unsigned int l0 = first + 2 * k, r0 = l0 + 1, l1 = l0 + 2, r1 = l0 + 3;
      indices.insert(indices.end(), { l0, r0, l1, r0, r1, l1 });
    }
    this->LineStarts.push_back(static_cast<vtkIdType>(this->LinePoints.size() / 3));
  }
}

namespace
{
// Unit normal of the plane through the tangent t and the direction to the
// light l; a tangent along l (the ribbon seen end on) takes any normal of t.
void RibbonSide(const double t[3], const double l[3], double side[3])
{
  vtkMath::Cross(t, l, side);
  if (vtkMath::Normalize(side) > 1e-12 * vtkMath::Norm(t) * vtkMath::Norm(l))
  {
    return;
  }
  const double axis[3] = { std::abs(t[0]) < 0.5 * vtkMath::Norm(t) ? 1.0 : 0.0,
    std::abs(t[0]) < 0.5 * vtkMath::Norm(t) ? 0.0 : 1.0, 0.0 };
  vtkMath::Cross(t, axis, side);
  vtkMath::Normalize(side);
}
}

void GeometryBuffer::FaceRibbons(const double eye[3], const double direction[3], bool positional)
{
  if (this->LinePoints.empty() || !this->VAO)
  {
    return;
  }
  const double h = 0.5 * this->LineWidth;
  const double* p = this->LinePoints.data();
  std::vector<float> vertices(2 * this->LinePoints.size());
  for (size_t line = 0; line + 1 < this->LineStarts.size(); ++line)
  {
    const vtkIdType first = this->LineStarts[line], last = this->LineStarts[line + 1] - 1;
    for (vtkIdType i = first; i <= last; ++i)
    {
      const double* next = p + 3 * std::min(i + 1, last);
      const double* prev = p + 3 * std::max(i - 1, first);
      const double* x = p + 3 * i;
      const double t[3] = { next[0] - prev[0], next[1] - prev[1], next[2] - prev[2] };
      const double l[3] = { positional ? eye[0] - x[0] : -direction[0],
        positional ? eye[1] - x[1] : -direction[1], positional ? eye[2] - x[2] : -direction[2] };
      double s[3];
      RibbonSide(t, l, s);
      for (int k = 0; k < 3; ++k)
      {
        vertices[6 * i + k] = static_cast<float>(x[k] - h * s[k] - this->Center[k]);
        vertices[6 * i + 3 + k] = static_cast<float>(x[k] + h * s[k] - this->Center[k]);
      }
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, this->VBO);
  glBufferSubData(GL_ARRAY_BUFFER, this->FirstRibbonVertex * 3 * sizeof(float),
    vertices.size() * sizeof(float), vertices.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

std::vector<unsigned int> GeometryBuffer::SortByGroup(
  const std::vector<std::vector<unsigned int>>& indices, const std::vector<double>& groupOpacity)
{
  std::vector<unsigned int> all;
  this->Groups.clear();
  for (size_t g = 0; g < indices.size(); ++g)
  {
    Group group;
    group.Opacity = groupOpacity[g];
    group.FirstTriangle = static_cast<vtkIdType>(all.size() / 3);
    group.NumberOfTriangles = static_cast<vtkIdType>(indices[g].size() / 3);
    all.insert(all.end(), indices[g].begin(), indices[g].end());
    if (group.NumberOfTriangles > 0)
    {
      this->Groups.push_back(group);
    }
  }
  this->NumberOfTriangles = static_cast<vtkIdType>(all.size() / 3);
  return all;
}

void GeometryBuffer::Upload(const std::vector<double>& world, const std::vector<unsigned int>& all)
{
  std::vector<float> points(world.size());
  for (size_t i = 0; i < world.size(); ++i)
  {
    points[i] = static_cast<float>(world[i] - this->Center[i % 3]);
  }
  if (!this->VAO)
  {
    glGenVertexArrays(1, &this->VAO);
    glGenBuffers(1, &this->VBO);
    glGenBuffers(1, &this->IBO);
    glGenFramebuffers(1, &this->FBO);
  }
  glBindVertexArray(this->VAO);
  glBindBuffer(GL_ARRAY_BUFFER, this->VBO);
  glBufferData(GL_ARRAY_BUFFER, points.size() * sizeof(float), points.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, this->IBO);
  glBufferData(
    GL_ELEMENT_ARRAY_BUFFER, all.size() * sizeof(unsigned int), all.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  this->AttributeBound = false;
}

void GeometryBuffer::Release()
{
  if (this->VAO)
  {
    GLuint buffers[] = { this->VBO, this->IBO };
    glDeleteBuffers(2, buffers);
    glDeleteVertexArrays(1, &this->VAO);
    glDeleteFramebuffers(1, &this->FBO);
  }
  if (this->NBO)
  {
    glDeleteBuffers(1, &this->NBO);
  }
  this->Forget();
}

void GeometryBuffer::Forget()
{
  this->VAO = this->VBO = this->IBO = this->FBO = this->NBO = 0;
  this->AttributeBound = false;
  this->Signature.clear();
  this->Groups.clear();
  this->NumberOfTriangles = 0;
  this->LinePoints.clear();
  this->LineStarts.clear();
  this->FirstRibbonVertex = 0;
}

unsigned int CreateSlicemapTexture(int width, int height, int slices)
{
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA32UI, width, height,
    (slices + SlicesPerTarget - 1) / SlicesPerTarget, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, nullptr);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  return texture;
}

namespace
{
// The shader's position attribute reads the geometry's vertex buffer.
void BindPositions(GeometryBuffer& geometry, vtkShaderProgram* program)
{
  glBindVertexArray(geometry.VAO);
  if (!geometry.AttributeBound)
  {
    glBindBuffer(GL_ARRAY_BUFFER, geometry.VBO);
    const GLint location = glGetAttribLocation(program->GetHandle(), "position");
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    geometry.AttributeBound = true;
  }
}

// The bake program's transform: world to column space, for triangles
// relative to the geometry's center.
void SetWorldToColumn(vtkShaderProgram* program, const GeometryBuffer& geometry,
  const double worldToColumn[16])
{
  double centered[16];
  std::copy(worldToColumn, worldToColumn + 16, centered);
  for (int row = 0; row < 4; ++row)
  {
    for (int k = 0; k < 3; ++k)
    {
      centered[row * 4 + 3] += worldToColumn[row * 4 + k] * geometry.Center[k];
    }
  }
  float m[16];
  ToGL(centered, m);
  program->SetUniformMatrix4x4("worldToColumn", m);
}

// Empty when GL can hold the maps, else why not.
std::string CheckBakeLimits(const TargetLimits& limits, int width, int height, int slices)
{
  const int layers = (slices + SlicesPerTarget - 1) / SlicesPerTarget;
  const std::string size =
    std::to_string(width) + " x " + std::to_string(height) + " x " + std::to_string(slices);
  if (std::max(width, height) > limits.MaximumTileSize)
  {
    return "a " + size + " slicemap is wider than this GL context's largest texture and viewport (" +
      std::to_string(limits.MaximumTileSize) + "): a pass samples each map as one texture";
  }
  if (layers > limits.MaximumLayers)
  {
    return "a " + size + " slicemap needs " + std::to_string(layers) +
      " texture layers; this GL context has " + std::to_string(limits.MaximumLayers);
  }
  if (limits.TargetsPerPass <= 0)
  {
    return "this GL context reports no usable render targets";
  }
  return std::string();
}

// Each group of the geometry drawn into its texture, pass by pass (the bake
// program ready, its uniforms but the pass's set).
bool BakeGroups(RenderTarget& target, vtkShaderProgram* bake, const GeometryBuffer& geometry,
  const std::vector<unsigned int>& textures, const std::vector<SlicePass>& passes, int width,
  int height, std::string& error)
{
  for (size_t g = 0; g < geometry.Groups.size(); ++g)
  {
    for (const SlicePass& pass : passes)
    {
      if (!target.AttachLayers(
            textures[g], pass.FirstSlice / SlicesPerTarget, pass.Targets, error))
      {
        return false;
      }
      target.Clear();
      bake->SetUniformf("sliceShift", static_cast<float>(pass.FirstSlice));
      bake->SetUniformi("passSlices", pass.Slices);
      target.DrawTriangles(width, height, geometry.Groups[g].FirstTriangle * 3,
        geometry.Groups[g].NumberOfTriangles * 3);
    }
  }
  return true;
}
}

ScopedTextureUnit::ScopedTextureUnit(vtkOpenGLRenderWindow* window)
  : Window(window)
  , Unit(window ? window->GetTextureUnitManager()->Allocate() : -1)
{
}

ScopedTextureUnit::~ScopedTextureUnit()
{
  if (this->Unit >= 0)
  {
    glBindTexture(GL_TEXTURE_2D, 0);
    this->Window->GetTextureUnitManager()->Free(this->Unit);
    this->Window->GetState()->vtkglActiveTexture(GL_TEXTURE0);
  }
}

unsigned int CreateRangeTexture(int width, int height)
{
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RG32F, width, height, 0, GL_RG, GL_FLOAT, nullptr);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

bool BakeRanges(vtkOpenGLRenderWindow* win, GeometryBuffer& geometry,
  const double worldToColumn[16], int width, int height, unsigned int ranges, std::string& error)
{
  static const std::string vertex = ShaderSource(vtkSlicemapBakeVS);
  vtkShaderProgram* program = ReadyProgram(win, vertex,
    vtkSlicemapGPUVoxelizer::GetGeometryShaderSource(),
    vtkSlicemapGPUVoxelizer::GetRangesFragmentShaderSource(),
    "glsl/vtkSlicemapBakeVS.glsl, vtkSlicemapVoxelizeGS.glsl, vtkSlicemapVoxelizeFS.glsl (RANGES)",
    error);
  if (!program || !geometry.VAO)
  {
    error = program ? "no geometry to bake" : error;
    return false;
  }
  RenderTarget target(win, geometry.FBO, Combine::Min);
  BindPositions(geometry, program);
  const float tileSize[2] = { static_cast<float>(width), static_cast<float>(height) };
  program->SetUniform2f("tileSize", tileSize);
  SetWorldToColumn(program, geometry, worldToColumn);
  if (!target.Attach(&ranges, 1, error))
  {
    return false;
  }
  const float none[4] = { 3.0e38f, 3.0e38f, 0.0f, 0.0f };
  target.Clear(none);
  target.DrawTriangles(width, height, 0, geometry.NumberOfTriangles * 3);
  return RenderTarget::CheckError("computing the columns' depth ranges", error);
}

void BindColumnRangeTexture(vtkOpenGLRenderWindow* window, vtkShaderProgram* program, int unit,
  unsigned int texture, int slices)
{
  window->GetState()->vtkglActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, texture);
  program->SetUniformi("columnRanges", unit);
  program->SetUniformf("totalSlices", static_cast<float>(slices));
}

bool Bake(vtkOpenGLRenderWindow* win, GeometryBuffer& geometry, const double worldToColumn[16],
  int width, int height, int slices, bool solid, const std::vector<unsigned int>& textures,
  std::string& error, unsigned int ranges)
{
  const TargetLimits limits = QueryTargetLimits();
  error = CheckBakeLimits(limits, width, height, slices);
  if (!error.empty())
  {
    return false;
  }
  if (textures.size() < geometry.Groups.size() || !geometry.VAO)
  {
    error = "no textures or no geometry to bake";
    return false;
  }
  static const std::string vertex = ShaderSource(vtkSlicemapBakeVS);
  vtkShaderProgram* bake = ReadyProgram(win, vertex,
    vtkSlicemapGPUVoxelizer::GetGeometryShaderSource(),
    ranges ? vtkSlicemapGPUVoxelizer::GetFittedFragmentShaderSource()
           : vtkSlicemapGPUVoxelizer::GetFragmentShaderSource(),
    "glsl/vtkSlicemapBakeVS.glsl, vtkSlicemapVoxelizeGS.glsl, vtkSlicemapVoxelizeFS.glsl", error);
  if (!bake)
  {
    return false;
  }
  RenderTarget target(win, geometry.FBO, solid ? Combine::Xor : Combine::Or);
  ScopedTextureUnit rangeUnit(ranges ? win : nullptr); // the fitted grid's columns
  if (ranges)
  {
    if (rangeUnit.Unit < 0)
    {
      error = "no texture unit is free for the columns' depth ranges";
      return false;
    }
    BindColumnRangeTexture(win, bake, rangeUnit.Unit, ranges, slices);
  }
  BindPositions(geometry, bake);
  const float tileSize[2] = { static_cast<float>(width), static_cast<float>(height) };
  bake->SetUniform2f("tileSize", tileSize);
  bake->SetUniformi("solid", solid ? 1 : 0);
  SetWorldToColumn(bake, geometry, worldToColumn);
  return BakeGroups(target, bake, geometry, textures,
    SlicePasses(slices, limits.TargetsPerPass), width, height, error);
}

vtkOpenGLRenderWindow* UseRenderWindow(vtkRenderPass* pass, vtkOpenGLRenderer* ren,
  vtkWeakPointer<vtkOpenGLRenderWindow>& current, const std::function<void()>& forget)
{
  auto* win = ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (!win || current == win)
  {
    return win;
  }
  if (current)
  {
    pass->ReleaseGraphicsResources(current); // clears current
  }
  forget(); // names left from a context that is gone, or could not be made current
  current = win;
  return win;
}

vtkOpenGLRenderWindow* StartRender(vtkRenderPass* pass, vtkRenderPass* delegate,
  const vtkRenderState* s, vtkWeakPointer<vtkOpenGLRenderWindow>& current,
  const std::function<void()>& forget)
{
  if (!delegate)
  {
    vtkWarningWithObjectMacro(pass, "No delegate pass: nothing is rendered.");
    return nullptr;
  }
  auto* ren = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  vtkOpenGLRenderWindow* win = UseRenderWindow(pass, ren, current, forget);
  if (!win)
  {
    vtkErrorWithObjectMacro(
      pass, "The renderer must be a vtkOpenGLRenderer in a vtkOpenGLRenderWindow.");
  }
  return win;
}

bool CheckOpenGL33(
  vtkRenderPass* pass, vtkOpenGLRenderWindow* win, const char* needs, const char* otherwise)
{
  int major = 0, minor = 0;
  win->GetOpenGLVersion(major, minor);
  if (major * 10 + minor >= 33)
  {
    return true;
  }
  vtkErrorWithObjectMacro(pass, << needs << " OpenGL 3.3; this context offers " << major << "."
                                << minor << ": " << otherwise << ".");
  return false;
}
}
