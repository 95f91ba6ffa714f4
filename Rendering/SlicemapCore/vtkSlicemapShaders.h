// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to RenderingSlicemapCore (not installed): shader sources from the
// glsl/ files and their programs, for the GPU core and the render passes
// that bake with the core's shaders.
#ifndef vtkSlicemapShaders_h
#define vtkSlicemapShaders_h

#include <string>

class vtkOpenGLRenderWindow;
class vtkShaderProgram;

namespace vtkSlicemapRendering
{
/**
 * A shader file's source (glsl/NAME.glsl, a C string since the build) with
 * its //%VTK::Slicemap::Dec line replaced by `defines` (`#define` lines) and a
 * `#line` directive, so that compile errors give the file's own line numbers.
 */
std::string ShaderSource(const char* glsl, const std::string& defines = std::string());

/**
 * The window's program of these shader sources (geometry may be empty), or
 * nullptr with `error` naming `files` (the glsl/ files they come from) when
 * it does not compile or link; VTK logs the numbered source and GL's log.
 */
vtkShaderProgram* ReadyProgram(vtkOpenGLRenderWindow* window, const std::string& vertex,
  const std::string& geometry, const std::string& fragment, const std::string& files,
  std::string& error);

/**
 * A texture unit of the window's, held for a scope while a pass reads a 2D
 * texture (the columns' depth ranges) from it; none (Unit -1) without a
 * window. The destructor unbinds GL_TEXTURE_2D from the active unit (the
 * caller leaves this one active) and frees the unit.
 */
struct ScopedTextureUnit
{
  explicit ScopedTextureUnit(vtkOpenGLRenderWindow* window);
  ~ScopedTextureUnit();
  ScopedTextureUnit(const ScopedTextureUnit&) = delete;
  ScopedTextureUnit& operator=(const ScopedTextureUnit&) = delete;
  vtkOpenGLRenderWindow* Window;
  int Unit;
};

/// The columns' (near, -far) `texture` bound on texture unit `unit` (left
/// active) as the fitted fragment shader's columnRanges, of `slices` slices.
void BindColumnRangeTexture(vtkOpenGLRenderWindow* window, vtkShaderProgram* program, int unit,
  unsigned int texture, int slices);
}

#endif
