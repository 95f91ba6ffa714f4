// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapOffscreenWindow.h"

#include "vtkAutoInit.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSlicemapEGLRenderWindow.h"

#include <X11/Xlib.h>

#include <cstdlib>

// vtkRenderWindow::New() must give the OpenGL2 implementation.
VTK_MODULE_INIT(vtkRenderingOpenGL2);

vtkStandardNewMacro(vtkSlicemapOffscreenWindow);

namespace
{
// The X connection of this process, opened once and never closed: an X server
// resets when its last client disconnects and refuses connections meanwhile,
// so closing our probe would make VTK's own XOpenDisplay fail (and VTK 9.1
// aborts the process when it does).
Display* SharedDisplay()
{
  static Display* display = nullptr;
  static bool tried = false;
  if (!tried)
  {
    tried = true;
    const char* name = std::getenv("DISPLAY");
    if (name && *name)
    {
      display = XOpenDisplay(nullptr);
    }
  }
  return display;
}
}

bool vtkSlicemapOffscreenWindow::HasUsableDisplay()
{
  return SharedDisplay() != nullptr;
}

vtkSmartPointer<vtkRenderWindow> vtkSlicemapOffscreenWindow::Create(std::string& error)
{
  error.clear();
  if (HasUsableDisplay())
  {
    vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
    window->SetShowWindow(false);
    window->SetSize(1, 1);
    window->SetDisplayId(SharedDisplay());
    if (auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window))
    {
      glWindow->Initialize();
      glWindow->MakeCurrent();
      int major = 0, minor = 0;
      glWindow->GetOpenGLVersion(major, minor);
      if (glWindow->IsCurrent() && major >= 3)
      {
        return window;
      }
    }
    error = "the X display opened but gave no OpenGL context; ";
  }
  auto egl = vtkSmartPointer<vtkSlicemapEGLRenderWindow>::New();
  egl->Initialize();
  if (egl->IsInitialized())
  {
    error.clear();
    return egl;
  }
  error += std::string("no OpenGL context: no usable X display ($DISPLAY) and ") +
    egl->GetLastError() + ". Run under xvfb-run, or install Mesa's EGL (libegl1, libgl1-mesa-dri).";
  return nullptr;
}

vtkRenderWindow* vtkSlicemapOffscreenWindow::NewRenderWindow()
{
  std::string error;
  vtkSmartPointer<vtkRenderWindow> window = Create(error);
  if (!window)
  {
    vtkGenericWarningMacro("Cannot create a render window: " << error);
    return nullptr;
  }
  window->Register(nullptr);
  return window;
}
