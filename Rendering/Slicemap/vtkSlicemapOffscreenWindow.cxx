#include "vtkSlicemapOffscreenWindow.h"

#include "vtkAutoInit.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSlicemapEGLRenderWindow.h"

#include <X11/Xlib.h>

#include <cstdlib>

// vtkRenderWindow::New() must give the OpenGL2 implementation.
VTK_MODULE_INIT(vtkRenderingOpenGL2);

bool vtkSlicemapOffscreenWindow::HasUsableDisplay()
{
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name)
  {
    return false;
  }
  // VTK's X window aborts the process when the server is unreachable: ask first.
  Display* display = XOpenDisplay(nullptr);
  if (!display)
  {
    return false;
  }
  XCloseDisplay(display);
  return true;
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
  error += std::string("no OpenGL context: no usable X display ($DISPLAY) and ") + egl->GetLastError() +
    ". Run under xvfb-run, or install Mesa's EGL (libegl1, libgl1-mesa-dri).";
  return nullptr;
}
