// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapEGLRenderWindow
 * @brief   A render window with its own surfaceless EGL context, for servers without a display.
 *
 * Debian's VTK 9.1 builds X (GLX) windows only. This subclass of
 * vtkGenericOpenGLRenderWindow creates an EGL context itself — a hardware EGL
 * device first (EGL_EXT_platform_device: headless NVIDIA, no X server), then
 * Mesa's surfaceless platform, then Mesa's software device, then the default
 * display — and hands it to VTK. It renders into VTK's own framebuffer
 * objects; there is no on-screen surface. The environment variable
 * SLICEMAP_EGL_PLATFORM (surfaceless, device or default) restricts the
 * choice to one platform.
 *
 * VTK 9.1 initializes GL entry points with GLEW, whose glewInit() reports
 * GLEW_ERROR_NO_GLX_DISPLAY under EGL after it has loaded every GL entry point;
 * OpenGLInitContext() accepts that one error.
 *
 * @warning Linux only. Initialize() fails with an error naming what was
 * missing when no EGL display or OpenGL context can be had.
 *
 * @sa vtkSlicemapOffscreenWindow
 */
#ifndef vtkSlicemapEGLRenderWindow_h
#define vtkSlicemapEGLRenderWindow_h

#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkRenderingSlicemapCoreModule.h" // for export macro

#include <string> // for std::string

class VTKRENDERINGSLICEMAPCORE_EXPORT vtkSlicemapEGLRenderWindow
  : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkSlicemapEGLRenderWindow* New();
  vtkTypeMacro(vtkSlicemapEGLRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Create the EGL context and initialize VTK's GL state on it. Safe to call
   * again. On failure GetInitialized() stays false and GetLastError() says why.
   */
  void Initialize() override;
  void Finalize() override;

  /**
   * Initialize on first use, as X windows do; refuse to render without a context.
   */
  void Start() override;
  void Render() override;
  void MakeCurrent() override;
  /**
   * Make no context current in the calling thread (if this one is), so that
   * another thread may make it current.
   */
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  int SupportsOpenGL() override;
  vtkTypeBool IsDirect() override { return 1; }

  /**
   * Whether Initialize() gave a context VTK can render with.
   */
  bool IsInitialized() { return this->Initialized; }

  /**
   * Why the last Initialize() failed, empty when it did not.
   */
  const char* GetLastError() { return this->LastError.c_str(); }

  /**
   * The EGL platform the context came from ("surfaceless", "device", "default").
   */
  const char* GetPlatform() { return this->Platform.c_str(); }

protected:
  vtkSlicemapEGLRenderWindow();
  ~vtkSlicemapEGLRenderWindow() override;

  void OpenGLInitContext() override;
  bool CreateContext();

  void* DisplayHandle = nullptr; // EGLDisplay
  void* ContextHandle = nullptr; // EGLContext
  std::string LastError;
  std::string Platform;

private:
  vtkSlicemapEGLRenderWindow(const vtkSlicemapEGLRenderWindow&) = delete;
  void operator=(const vtkSlicemapEGLRenderWindow&) = delete;
};

#endif
