#include "vtkSlicemapRenderingInternals.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderPass.h"
#include "vtkShaderProgram.h"
#include "vtkSlicemapGPUVoxelizer.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <cstdint>

namespace vtkSlicemapRendering
{
namespace
{
// Column space from world coordinates relative to the geometry's center (the
// triangles are uploaded re-centred, in float). Then the core's geometry and
// fragment shaders voxelize as they do for the filters.
const char* BakeVertexShader = R"(#version 330 core
in vec3 position;
uniform mat4 worldToColumn;
out vec3 tilePosition;
void main()
{
  vec4 h = worldToColumn * vec4(position, 1.0);
  // behind a positional light: off the map, so its triangles are culled
  tilePosition = h.w > 0.0 ? h.xyz / h.w : vec3(-1.0e6, -1.0e6, -1.0e6);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
)";


// Triangles of one polydata (polygons fanned, strips split) appended to
// 'indices' (offset by 'base').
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

}

// Valid GLSL 1.50 (VTK's polydata shaders) and 3.30. Slice s of a column is
// bit s % 32 of channel (s / 32) % 4 of layer s / 128.
const char* CountGLSL = R"(
uint smPopCount(uint x)
{
  x = x - ((x >> 1u) & 0x55555555u);
  x = (x & 0x33333333u) + ((x >> 2u) & 0x33333333u);
  x = (x + (x >> 4u)) & 0x0F0F0F0Fu;
  return (x * 0x01010101u) >> 24u;
}
// set bits of the column 'col' in slices [0, slice)
uint smCount(usampler2DArray map, ivec2 col, int slice)
{
  uint n = 0u;
  for (int layer = 0; layer * 128 < slice; ++layer)
  {
    uvec4 t = texelFetch(map, ivec3(col, layer), 0);
    for (int c = 0; c < 4; ++c)
    {
      int lo = layer * 128 + c * 32;
      if (lo >= slice) break;
      uint w = t[c];
      if (slice - lo < 32) w &= (1u << uint(slice - lo)) - 1u;
      n += smPopCount(w);
    }
  }
  return n;
}
// depth (along the light's axis) of the set slices in [0, slice) of a
// perspective slicemap, whose slice coordinate s lies at depth
// 1 / (invNear - s * invStep)
float smFilledDepth(usampler2DArray map, ivec2 col, int slice, float invNear, float invStep)
{
  float depth = 0.0;
  for (int layer = 0; layer * 128 < slice; ++layer)
  {
    uvec4 t = texelFetch(map, ivec3(col, layer), 0);
    for (int c = 0; c < 4; ++c)
    {
      int lo = layer * 128 + c * 32;
      if (lo >= slice) break;
      uint w = t[c];
      if (slice - lo < 32) w &= (1u << uint(slice - lo)) - 1u;
      while (w != 0u)
      {
        float k = float(lo + int(smPopCount((w & (~w + 1u)) - 1u)));
        depth += 1.0 / (invNear - (k + 1.0) * invStep) - 1.0 / (invNear - k * invStep);
        w &= w - 1u;
      }
    }
  }
  return depth;
}
)";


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

void GeometryBuffer::Update(const std::vector<vtkActor*>& actors, const std::vector<int>& groupOf,
  const std::vector<double>& groupOpacity)
{
  std::vector<double> signature;
  std::vector<vtkPolyData*> inputs;
  for (size_t a = 0; a < actors.size(); ++a)
  {
    vtkPolyData* pd = CasterInput(actors[a]);
    inputs.push_back(pd);
    if (!pd)
    {
      continue;
    }
    vtkMatrix4x4* m = actors[a]->GetMatrix();
    signature.push_back(static_cast<double>(reinterpret_cast<uintptr_t>(actors[a])));
    signature.push_back(static_cast<double>(pd->GetMTime()));
    signature.push_back(groupOf[a]);
    signature.insert(signature.end(), &m->Element[0][0], &m->Element[0][0] + 16);
  }
  signature.insert(signature.end(), groupOpacity.begin(), groupOpacity.end());
  if (signature == this->Signature && this->VAO)
  {
    return;
  }
  this->Signature = signature;
  std::vector<double> world;
  std::vector<std::vector<unsigned int>> indices(groupOpacity.size());
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (size_t a = 0; a < actors.size(); ++a)
  {
    vtkPolyData* pd = inputs[a];
    if (!pd)
    {
      continue;
    }
    vtkMatrix4x4* m = actors[a]->GetMatrix();
    const vtkIdType base = static_cast<vtkIdType>(world.size() / 3);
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
    AppendTriangles(pd, base, indices[groupOf[a]]);
  }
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
  std::copy(bounds, bounds + 6, this->Bounds);
  for (int k = 0; k < 3; ++k)
  {
    this->Center[k] = world.empty() ? 0.0 : 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
  }
  std::vector<float> points(world.size());
  for (size_t i = 0; i < world.size(); ++i)
  {
    points[i] = static_cast<float>(world[i] - this->Center[i % 3]);
  }
  this->NumberOfTriangles = static_cast<vtkIdType>(all.size() / 3);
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
  this->VAO = this->VBO = this->IBO = this->FBO = 0;
  this->AttributeBound = false;
  this->Signature.clear();
  this->Groups.clear();
  this->NumberOfTriangles = 0;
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
    (slices + SlicesPerLayer - 1) / SlicesPerLayer, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, nullptr);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  return texture;
}

bool Bake(vtkOpenGLRenderWindow* win, GeometryBuffer& geometry, const double worldToColumn[16],
  int width, int height, int slices, bool solid, const std::vector<unsigned int>& textures,
  std::string& error)
{
  const int layers = (slices + SlicesPerLayer - 1) / SlicesPerLayer;
  GLint maxDrawBuffers = 0, maxAttachments = 0, maxTexture = 0;
  glGetIntegerv(GL_MAX_DRAW_BUFFERS, &maxDrawBuffers);
  glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &maxAttachments);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  if (std::min(maxDrawBuffers, maxAttachments) < layers || maxTexture < std::max(width, height) ||
    layers > 8)
  {
    error = "this GL context cannot hold a " + std::to_string(width) + " x " +
      std::to_string(height) + " slicemap of " + std::to_string(slices) + " slices";
    return false;
  }
  if (textures.size() < geometry.Groups.size() || !geometry.VAO)
  {
    error = "no textures or no geometry to bake";
    return false;
  }
  vtkShaderProgram* bake = win->GetShaderCache()->ReadyShaderProgram(BakeVertexShader,
    vtkSlicemapGPUVoxelizer::GetFragmentShaderSource(),
    vtkSlicemapGPUVoxelizer::GetGeometryShaderSource());
  if (!bake || !bake->GetCompiled())
  {
    error = "could not build the slicemap baking program";
    return false;
  }
  bool ok = true;
  vtkOpenGLState* state = win->GetState();
  state->PushFramebufferBindings();
  {
    ScopedDrawState stateSaver(state);
    state->vtkglDisable(GL_SCISSOR_TEST); // VTK may leave it on
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND);
    state->vtkglDisable(GL_CULL_FACE);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    state->vtkglBindFramebuffer(GL_FRAMEBUFFER, geometry.FBO);
    state->vtkglViewport(0, 0, width, height);
    glBindVertexArray(geometry.VAO);
    if (!geometry.AttributeBound)
    {
      glBindBuffer(GL_ARRAY_BUFFER, geometry.VBO);
      const GLint location = glGetAttribLocation(bake->GetHandle(), "position");
      glEnableVertexAttribArray(location);
      glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
      geometry.AttributeBound = true;
    }
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(solid ? GL_XOR : GL_OR);
    const float tileSize[2] = { static_cast<float>(width), static_cast<float>(height) };
    bake->SetUniform2f("tileSize", tileSize);
    bake->SetUniformf("sliceShift", 0.0f);
    bake->SetUniformi("solid", solid ? 1 : 0);
    bake->SetUniformi("passSlices", slices);
    // the triangles are relative to Center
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
    bake->SetUniformMatrix4x4("worldToColumn", m);
    GLenum buffers[8];
    for (int t = 0; t < layers; ++t)
    {
      buffers[t] = GL_COLOR_ATTACHMENT0 + t;
    }
    for (size_t g = 0; g < geometry.Groups.size() && ok; ++g)
    {
      for (int t = 0; t < layers; ++t)
      {
        glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + t, textures[g], 0, t);
      }
      state->vtkglDrawBuffers(layers, buffers);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      {
        error = "the integer slicemap framebuffer is incomplete on this GL implementation";
        ok = false;
        break;
      }
      const GLuint zero[4] = { 0, 0, 0, 0 };
      for (int t = 0; t < layers; ++t)
      {
        glClearBufferuiv(GL_COLOR, t, zero);
      }
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(geometry.Groups[g].NumberOfTriangles * 3),
        GL_UNSIGNED_INT,
        reinterpret_cast<const void*>(geometry.Groups[g].FirstTriangle * 3 * sizeof(unsigned int)));
    }
    glDisable(GL_COLOR_LOGIC_OP);
    glBindVertexArray(0);
  }
  state->PopFramebufferBindings();
  return ok;
}

ScopedDrawState::ScopedDrawState(vtkOpenGLState* state)
  : Viewport(state)
  , ColorMask(state)
  , Scissor(state, GL_SCISSOR_TEST)
  , Depth(state, GL_DEPTH_TEST)
  , Blend(state, GL_BLEND)
  , Cull(state, GL_CULL_FACE)
{
}

vtkOpenGLRenderWindow* UseRenderWindow(
  vtkRenderPass* pass, vtkOpenGLRenderer* ren, vtkSmartPointer<vtkOpenGLRenderWindow>& current)
{
  auto* win = ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (!win)
  {
    return nullptr;
  }
  if (current != win)
  {
    if (current)
    {
      pass->ReleaseGraphicsResources(current);
    }
    current = win;
  }
  return win;
}
}
