// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapEGLRenderWindow.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLState.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

vtkStandardNewMacro(vtkSlicemapEGLRenderWindow);

vtkSlicemapEGLRenderWindow::vtkSlicemapEGLRenderWindow()
{
  this->SetOffScreenRendering(1);
  this->Size[0] = this->Size[1] = 1;
  this->ReadyForRendering = true;
}

vtkSlicemapEGLRenderWindow::~vtkSlicemapEGLRenderWindow()
{
  this->Finalize();
}

namespace
{
// EGL displays are per platform and process, not per window: eglTerminate
// destroys every context on the display. Count the windows using each display
// and terminate it only when the last one finalizes.
std::mutex DisplayUsersMutex;
std::map<EGLDisplay, int> DisplayUsers;

void AddDisplayUser(EGLDisplay display)
{
  std::lock_guard<std::mutex> lock(DisplayUsersMutex);
  ++DisplayUsers[display];
}

void RemoveDisplayUser(EGLDisplay display)
{
  std::lock_guard<std::mutex> lock(DisplayUsersMutex);
  auto it = DisplayUsers.find(display);
  if (it != DisplayUsers.end() && --it->second > 0)
  {
    return;
  }
  if (it != DisplayUsers.end())
  {
    DisplayUsers.erase(it);
  }
  eglTerminate(display);
}

bool TryInitialize(EGLDisplay display)
{
  EGLint major = 0, minor = 0;
  return display != EGL_NO_DISPLAY && eglInitialize(display, &major, &minor) == EGL_TRUE;
}

// Sort the EGL devices (EGL_EXT_device_enumeration) into hardware and software
// ones: Mesa lists a software device (EGL_MESA_device_software) beside any GPU,
// and a machine with NVIDIA's driver may have Mesa's vendor library too.
void QueryDevices(std::vector<EGLDeviceEXT>& hardware, std::vector<EGLDeviceEXT>& software)
{
  auto queryDevices =
    reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto queryDeviceString =
    reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  EGLint count = 0;
  if (!queryDevices || queryDevices(0, nullptr, &count) != EGL_TRUE || count <= 0)
  {
    return;
  }
  std::vector<EGLDeviceEXT> devices(count);
  if (queryDevices(count, devices.data(), &count) != EGL_TRUE)
  {
    return;
  }
  devices.resize(count);
  for (EGLDeviceEXT device : devices)
  {
    const char* extensions =
      queryDeviceString ? queryDeviceString(device, EGL_EXTENSIONS) : nullptr;
    if (extensions && std::strstr(extensions, "EGL_MESA_device_software"))
    {
      software.push_back(device);
    }
    else
    {
      hardware.push_back(device);
    }
  }
}

EGLDisplay OpenDevice(
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay, const std::vector<EGLDeviceEXT>& devices)
{
  for (EGLDeviceEXT device : devices)
  {
    EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    if (TryInitialize(display))
    {
      return display;
    }
  }
  return EGL_NO_DISPLAY;
}

// Hardware EGL devices first (headless NVIDIA: EGL_EXT_platform_device, no X
// server), then Mesa's surfaceless platform, then software devices, then the
// default display. SLICEMAP_EGL_PLATFORM (surfaceless, device or default)
// restricts the choice to one platform, e.g. to test the device path on Mesa.
EGLDisplay OpenDisplay(std::string& platform)
{
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
    eglGetProcAddress("eglGetPlatformDisplayEXT"));
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const std::string extensions = clientExtensions ? clientExtensions : "";
  const char* only = std::getenv("SLICEMAP_EGL_PLATFORM");
  const std::string wanted = only ? only : "";
  auto allowed = [&wanted](const char* name) { return wanted.empty() || wanted == name; };
  std::vector<EGLDeviceEXT> hardware;
  std::vector<EGLDeviceEXT> software;
  const bool devicePlatform =
    getPlatformDisplay && extensions.find("EGL_EXT_platform_device") != std::string::npos;
  if (devicePlatform && allowed("device"))
  {
    QueryDevices(hardware, software);
  }
  EGLDisplay display = OpenDevice(getPlatformDisplay, hardware);
  if (display != EGL_NO_DISPLAY)
  {
    platform = "device";
    return display;
  }
  if (getPlatformDisplay && allowed("surfaceless") &&
    extensions.find("EGL_MESA_platform_surfaceless") != std::string::npos)
  {
    display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (TryInitialize(display))
    {
      platform = "surfaceless";
      return display;
    }
  }
  display = OpenDevice(getPlatformDisplay, software);
  if (display != EGL_NO_DISPLAY)
  {
    platform = "device";
    return display;
  }
  display = allowed("default") ? eglGetDisplay(EGL_DEFAULT_DISPLAY) : EGL_NO_DISPLAY;
  if (TryInitialize(display))
  {
    platform = "default";
    return display;
  }
  return EGL_NO_DISPLAY;
}
}

bool vtkSlicemapEGLRenderWindow::CreateContext()
{
  EGLDisplay display = OpenDisplay(this->Platform);
  if (display == EGL_NO_DISPLAY)
  {
    const char* only = std::getenv("SLICEMAP_EGL_PLATFORM");
    this->LastError = only && *only
      ? std::string("no EGL display could be initialized on the platform SLICEMAP_EGL_PLATFORM=") +
        only
      : std::string("no EGL display could be initialized (tried EGL devices, Mesa surfaceless "
                    "and the default display)");
    return false;
  }
  AddDisplayUser(display);
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE)
  {
    this->LastError = "the EGL display does not offer desktop OpenGL";
    RemoveDisplayUser(display);
    return false;
  }
  const EGLint configAttributes[] = { EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8,
    EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE };
  // NVIDIA's device displays have no window configs (eglChooseConfig's default
  // surface type): ask for a pbuffer one there.
  const EGLint pbufferAttributes[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
    EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
    EGL_DEPTH_SIZE, 24, EGL_NONE };
  EGLConfig config = nullptr;
  EGLint numConfigs = 0;
  if ((eglChooseConfig(display, configAttributes, &config, 1, &numConfigs) != EGL_TRUE ||
        numConfigs < 1) &&
    (eglChooseConfig(display, pbufferAttributes, &config, 1, &numConfigs) != EGL_TRUE ||
      numConfigs < 1))
  {
    config = nullptr; // EGL_KHR_no_config_context: the surfaceless platform may need none
  }
  const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT)
  {
    this->LastError = "EGL could not create an OpenGL 3.3 core context";
    RemoveDisplayUser(display);
    return false;
  }
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE)
  {
    this->LastError = "EGL could not make a surfaceless context current";
    eglDestroyContext(display, context);
    RemoveDisplayUser(display);
    return false;
  }
  this->DisplayHandle = display;
  this->ContextHandle = context;
  return true;
}

void vtkSlicemapEGLRenderWindow::Initialize()
{
  if (this->Initialized)
  {
    return;
  }
  this->LastError.clear();
  if (!this->ContextHandle && !this->CreateContext())
  {
    return;
  }
  this->MakeCurrent();
  this->OwnContext = 1;
#ifndef GLEW_OK
  // VTK >= 9.3 loads GL through glad with a symbol loader (untested here: Debian 12 has 9.1)
  this->SetOpenGLSymbolLoader([](void*, const char* name)
    { return reinterpret_cast<VTKOpenGLAPIProc>(eglGetProcAddress(name)); },
    nullptr);
#endif
  this->OpenGLInit();
  if (!this->Initialized && this->LastError.empty())
  {
    this->LastError = "VTK could not initialize OpenGL on the EGL context";
  }
  if (this->Initialized)
  {
    this->CreateFramebuffers(this->Size[0], this->Size[1]);
  }
}

void vtkSlicemapEGLRenderWindow::Start()
{
  this->Initialize();
  if (this->Initialized)
  {
    this->Superclass::Start();
  }
}

void vtkSlicemapEGLRenderWindow::Render()
{
  this->Initialize();
  if (!this->Initialized)
  {
    vtkErrorMacro("Cannot render: " << this->LastError);
    return;
  }
  this->Superclass::Render();
}

void vtkSlicemapEGLRenderWindow::OpenGLInitContext()
{
#ifdef GLEW_OK
  if (!this->Initialized)
  {
    this->ContextCreationTime.Modified();
    GLenum result = glewInit();
    if (result != GLEW_OK && result != GLEW_ERROR_NO_GLX_DISPLAY)
    {
      this->LastError = std::string("GLEW could not load OpenGL: ") +
        reinterpret_cast<const char*>(glewGetErrorString(result));
      return;
    }
    if (!GLEW_VERSION_3_2)
    {
      this->LastError = "the EGL context offers less than OpenGL 3.2";
      return;
    }
    this->GlewInitValid = true;
    this->Initialized = true;
    this->MaximumHardwareLineWidth = 1.0;
  }
#else
  this->Superclass::OpenGLInitContext();
#endif
}

void vtkSlicemapEGLRenderWindow::Finalize()
{
  if (!this->ContextHandle)
  {
    return;
  }
  this->MakeCurrent();
  this->ReleaseGraphicsResources(this);
  auto display = static_cast<EGLDisplay>(this->DisplayHandle);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, static_cast<EGLContext>(this->ContextHandle));
  RemoveDisplayUser(display);
  this->ContextHandle = nullptr;
  this->DisplayHandle = nullptr;
  this->Initialized = false;
}

void vtkSlicemapEGLRenderWindow::MakeCurrent()
{
  if (this->ContextHandle && !this->IsCurrent())
  {
    eglMakeCurrent(static_cast<EGLDisplay>(this->DisplayHandle), EGL_NO_SURFACE, EGL_NO_SURFACE,
      static_cast<EGLContext>(this->ContextHandle));
  }
}

void vtkSlicemapEGLRenderWindow::ReleaseCurrent()
{
  if (this->IsCurrent())
  {
    eglMakeCurrent(
      static_cast<EGLDisplay>(this->DisplayHandle), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

bool vtkSlicemapEGLRenderWindow::IsCurrent()
{
  return this->ContextHandle && eglGetCurrentContext() == this->ContextHandle;
}

int vtkSlicemapEGLRenderWindow::SupportsOpenGL()
{
  return this->Initialized ? 1 : 0;
}

void vtkSlicemapEGLRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Platform: " << this->Platform << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
