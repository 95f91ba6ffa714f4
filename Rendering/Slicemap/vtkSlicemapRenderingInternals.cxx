// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapRenderingInternals.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLState.h"
#include "vtkRenderPass.h"
#include "vtkRenderState.h"
#include "vtkShaderProgram.h"
#include "vtkSlicemapBakeVS.h"
#include "vtkSlicemapGPUVoxelizer.h"

#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <string>

namespace vtkSlicemapRendering
{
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
void SetWorldToColumn(
  vtkShaderProgram* program, const GeometryBuffer& geometry, const double worldToColumn[16])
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
    return "a " + size +
      " slicemap is wider than this GL context's largest texture and viewport (" +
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
      if (!target.AttachLayers(textures[g], pass.FirstSlice / SlicesPerTarget, pass.Targets, error))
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
  vtkShaderProgram* bake =
    ReadyProgram(win, vertex, vtkSlicemapGPUVoxelizer::GetGeometryShaderSource(),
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
  return BakeGroups(target, bake, geometry, textures, SlicePasses(slices, limits.TargetsPerPass),
    width, height, error);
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
  if (s->GetRenderer()->GetSelector())
  {
    delegate->Render(s);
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
