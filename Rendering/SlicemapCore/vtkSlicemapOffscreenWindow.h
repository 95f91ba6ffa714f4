// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapOffscreenWindow
 * @brief   Makes a hidden render window wherever an OpenGL context can be had.
 *
 * With a display that opens, VTK's own offscreen window (GLX under X or
 * Xvfb); without one, a vtkSlicemapEGLRenderWindow. Filters that own their
 * window call this, so scripts run on servers without a screen. The X
 * connection it probes stays open for the process (see the .cxx).
 */
#ifndef vtkSlicemapOffscreenWindow_h
#define vtkSlicemapOffscreenWindow_h

#include "vtkObject.h"
#include "vtkRenderingSlicemapCoreModule.h" // for export macro
#include "vtkSmartPointer.h"                // for return type
#include "vtkWrappingHints.h"               // for VTK_NEWINSTANCE

#include <string> // for std::string

class vtkRenderWindow;

class VTKRENDERINGSLICEMAPCORE_EXPORT vtkSlicemapOffscreenWindow : public vtkObject
{
public:
  static vtkSlicemapOffscreenWindow* New();
  vtkTypeMacro(vtkSlicemapOffscreenWindow, vtkObject);

#ifndef __VTK_WRAP__
  /**
   * An initialized, hidden render window, or nullptr with `error` saying
   * what is missing.
   */
  static vtkSmartPointer<vtkRenderWindow> Create(std::string& error);
#endif

  /**
   * The same for Python: a new window, or nullptr after an error naming what
   * is missing.
   */
  VTK_NEWINSTANCE static vtkRenderWindow* NewRenderWindow();

  /**
   * True when $DISPLAY names an X server that accepts a connection.
   */
  static bool HasUsableDisplay();

protected:
  vtkSlicemapOffscreenWindow() = default;
  ~vtkSlicemapOffscreenWindow() override = default;

private:
  vtkSlicemapOffscreenWindow(const vtkSlicemapOffscreenWindow&) = delete;
  void operator=(const vtkSlicemapOffscreenWindow&) = delete;
};

#endif
