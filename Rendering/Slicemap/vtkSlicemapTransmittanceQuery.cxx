// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapTransmittanceQuery.h"

#include "vtkMath.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPoints.h"
#include "vtkShaderProgram.h"
#include "vtkSlicemapCount.h"
#include "vtkSlicemapRenderTarget.h"
#include "vtkSlicemapRenderingInternals.h"
#include "vtkSlicemapTransmittanceQueryFS.h"
#include "vtkSlicemapTransmittanceQueryVS.h"
#include "vtkTextureUnitManager.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <string>
#include <vector>

namespace vtkSlicemapRendering
{
namespace
{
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

// The query program draws a point a pixel, once a group.
bool BlockerQuery::Count(vtkOpenGLRenderWindow* win, const LightMap& map,
  const BlockerQuerySettings& settings, vtkPoints* points, std::vector<int>& total,
  std::string& error)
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
  this->Prepare(width, height);
  this->UploadPoints(program, points, settings.Center);
  this->SetUniforms(program, map, settings, width, height);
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
  const bool ok = this->Draw(win, map, unit, width, height, total, error);
  units->Free(unit);
  win->GetState()->vtkglActiveTexture(GL_TEXTURE0 + rangeUnit.Unit);
  return ok;
}

// The query's GL objects, and its float target of width x height pixels.
void BlockerQuery::Prepare(int width, int height)
{
  if (!this->VAO)
  {
    glGenVertexArrays(1, &this->VAO);
    glGenBuffers(1, &this->VBO);
    glGenFramebuffers(1, &this->FBO);
  }
  if (this->Size[0] == width && this->Size[1] == height)
  {
    return;
  }
  if (this->Texture)
  {
    glDeleteTextures(1, &this->Texture);
  }
  glGenTextures(1, &this->Texture);
  glBindTexture(GL_TEXTURE_2D, this->Texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
  glBindTexture(GL_TEXTURE_2D, 0);
  this->Size[0] = width;
  this->Size[1] = height;
}

// The points relative to the casters' center, as float, bound to the
// program's `position` (the query's vertex array stays bound).
void BlockerQuery::UploadPoints(
  vtkShaderProgram* program, vtkPoints* points, const double center[3])
{
  const vtkIdType n = points->GetNumberOfPoints();
  std::vector<float> xyz(3 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    for (int k = 0; k < 3; ++k)
    {
      xyz[3 * i + k] = static_cast<float>(p[k] - center[k]);
    }
  }
  glBindVertexArray(this->VAO);
  glBindBuffer(GL_ARRAY_BUFFER, this->VBO);
  glBufferData(GL_ARRAY_BUFFER, xyz.size() * sizeof(float), xyz.data(), GL_STREAM_DRAW);
  const GLint location = glGetAttribLocation(program->GetHandle(), "position");
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
}

void BlockerQuery::SetUniforms(vtkShaderProgram* program, const LightMap& map,
  const BlockerQuerySettings& settings, int width, int height)
{
  double centered[16];
  std::copy(map.WorldToColumn, map.WorldToColumn + 16, centered);
  for (int row = 0; row < 4; ++row)
  {
    centered[row * 4 + 3] += vtkMath::Dot(&map.WorldToColumn[row * 4], settings.Center);
  }
  float m[16];
  ToGL(centered, m);
  program->SetUniformMatrix4x4("worldToColumn", m);
  program->SetUniformi("width", width);
  program->SetUniformi("height", height);
  program->SetUniformi("smSlices", settings.Slices);
  program->SetUniformi("smResolution", settings.Resolution);
  program->SetUniformf("smBias", static_cast<float>(settings.Bias));
}

// Draw and read back the points' counts in each of the light's maps.
bool BlockerQuery::Draw(vtkOpenGLRenderWindow* win, const LightMap& map, int unit, int width,
  int height, std::vector<int>& total, std::string& error)
{
  RenderTarget target(win, this->FBO, Combine::Replace);
  if (!target.Attach(&this->Texture, 1, error))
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

void BlockerQuery::Release()
{
  if (this->VAO)
  {
    glDeleteBuffers(1, &this->VBO);
    glDeleteVertexArrays(1, &this->VAO);
    glDeleteFramebuffers(1, &this->FBO);
  }
  if (this->Texture)
  {
    glDeleteTextures(1, &this->Texture);
  }
  this->Forget();
}

void BlockerQuery::Forget()
{
  this->VAO = this->VBO = this->FBO = this->Texture = 0;
  this->Size[0] = this->Size[1] = 0;
}
}
