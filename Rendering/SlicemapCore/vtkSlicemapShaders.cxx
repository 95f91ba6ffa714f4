// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapShaders.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureUnitManager.h"

#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <string>

namespace vtkSlicemapRendering
{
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

void BindColumnRangeTexture(vtkOpenGLRenderWindow* window, vtkShaderProgram* program, int unit,
  unsigned int texture, int slices)
{
  window->GetState()->vtkglActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, texture);
  program->SetUniformi("columnRanges", unit);
  program->SetUniformf("totalSlices", static_cast<float>(slices));
}
}
