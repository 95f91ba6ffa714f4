// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapHeadlessFactory.h"

#include "vtkSlicemapEGLRenderWindow.h"
#include "vtkSlicemapOffscreenWindow.h"
#include "vtkSmartPointer.h"
#include "vtkVersionMacros.h"

vtkStandardNewMacro(vtkSlicemapHeadlessFactory);

VTK_CREATE_CREATE_FUNCTION(vtkSlicemapEGLRenderWindow);

namespace
{
// The installed factory; the registry holds a reference too.
vtkSmartPointer<vtkSlicemapHeadlessFactory>& Installed()
{
  static vtkSmartPointer<vtkSlicemapHeadlessFactory> factory;
  return factory;
}
}

vtkSlicemapHeadlessFactory::vtkSlicemapHeadlessFactory()
{
  this->RegisterOverride("vtkRenderWindow", "vtkSlicemapEGLRenderWindow",
    "a surfaceless EGL window where there is no X display", 1,
    vtkObjectFactoryCreatevtkSlicemapEGLRenderWindow);
}

const char* vtkSlicemapHeadlessFactory::GetVTKSourceVersion()
{
  return VTK_SOURCE_VERSION;
}

const char* vtkSlicemapHeadlessFactory::GetDescription()
{
  return "Slicemap: vtkRenderWindow as vtkSlicemapEGLRenderWindow without a display";
}

bool vtkSlicemapHeadlessFactory::Install()
{
  if (!Installed())
  {
    // Ours is registered after VTK's OpenGL2 factory, and the first enabled
    // override wins: switch the others off first (ours is registered enabled).
    vtkObjectFactory::SetAllEnableFlags(0, "vtkRenderWindow");
    Installed() = vtkSmartPointer<vtkSlicemapHeadlessFactory>::New();
    vtkObjectFactory::RegisterFactory(Installed());
  }
  return true;
}

bool vtkSlicemapHeadlessFactory::InstallIfNoDisplay()
{
  return vtkSlicemapOffscreenWindow::HasUsableDisplay() ? IsInstalled() : Install();
}

void vtkSlicemapHeadlessFactory::Uninstall()
{
  if (Installed())
  {
    vtkObjectFactory::UnRegisterFactory(Installed());
    Installed() = nullptr;
    vtkObjectFactory::SetAllEnableFlags(1, "vtkRenderWindow");
  }
}

bool vtkSlicemapHeadlessFactory::IsInstalled()
{
  return Installed() != nullptr;
}
