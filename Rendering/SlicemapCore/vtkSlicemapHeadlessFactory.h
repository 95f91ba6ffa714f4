// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapHeadlessFactory
 * @brief   Makes vtkRenderWindow::New() give a vtkSlicemapEGLRenderWindow when there is no display.
 *
 * Debian's VTK 9.1 builds X (GLX) windows only: without a usable X display,
 * vtkRenderWindow::New() gives a vtkXOpenGLRenderWindow whose first Render()
 * aborts the process ("bad X server connection"). Install() registers this
 * object factory, which overrides vtkRenderWindow with
 * vtkSlicemapEGLRenderWindow (a surfaceless EGL context rendering offscreen)
 * and disables the other factories' vtkRenderWindow overrides, so ordinary
 * code — `vtkRenderWindow::New()`, Python's `vtk.vtkRenderWindow()` — gets a
 * working window. InstallIfNoDisplay() does so only when $DISPLAY names no X
 * server that accepts a connection; the `slicemap` Python package calls it on
 * import. C++ programs call it at the start of main().
 *
 * @warning Only vtkRenderWindow is overridden: an interactor
 * (vtkRenderWindowInteractor::Start()) still needs a display. Windows made
 * before Install() keep their class.
 *
 * @sa vtkSlicemapEGLRenderWindow vtkSlicemapOffscreenWindow
 */
#ifndef vtkSlicemapHeadlessFactory_h
#define vtkSlicemapHeadlessFactory_h

#include "vtkObjectFactory.h"
#include "vtkRenderingSlicemapCoreModule.h" // for export macro

class VTKRENDERINGSLICEMAPCORE_EXPORT vtkSlicemapHeadlessFactory : public vtkObjectFactory
{
public:
  static vtkSlicemapHeadlessFactory* New();
  vtkTypeMacro(vtkSlicemapHeadlessFactory, vtkObjectFactory);

  const char* GetVTKSourceVersion() override;
  const char* GetDescription() override;

  /**
   * Register the factory (once per process) and disable the other factories'
   * vtkRenderWindow overrides. Returns true when it is installed.
   */
  static bool Install();

  /**
   * Install() when no usable X display can be opened; returns whether the
   * factory is installed (false with a display).
   */
  static bool InstallIfNoDisplay();

  /**
   * Unregister the factory and enable the other factories' vtkRenderWindow
   * overrides again.
   */
  static void Uninstall();

  /**
   * Whether Install() put the factory in place (and Uninstall() did not remove it).
   */
  static bool IsInstalled();

protected:
  vtkSlicemapHeadlessFactory();
  ~vtkSlicemapHeadlessFactory() override = default;

private:
  vtkSlicemapHeadlessFactory(const vtkSlicemapHeadlessFactory&) = delete;
  void operator=(const vtkSlicemapHeadlessFactory&) = delete;
};

#endif
