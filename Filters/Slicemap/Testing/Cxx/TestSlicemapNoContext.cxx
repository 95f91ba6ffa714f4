// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// No display and no GL context: the GPU filter fails with an error naming
// what is missing and how to get it; nothing crashes, and the exact reference
// still works in the same process. The test hides EGL from libglvnd before the
// first GL call of its process (ctest runs it alone in one).
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkSlicemapEGLRenderWindow.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"

#include <cstdio>
#include <cstdlib>
#include <string>

int TestSlicemapNoContext(int, char*[])
{
  unsetenv("DISPLAY");
  setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json", 1);
  int failures = 0;
  auto expect = [&](bool condition, const std::string& what)
  {
    if (!condition)
    {
      std::printf("FAILED: %s\n", what.c_str());
      ++failures;
    }
  };
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkSlicemapVoxelizer> gpu;
  gpu->SetModeToSurface();
  gpu->SetFillRuleToParity();
  gpu->SetInputConnection(sphere->GetOutputPort());
  gpu->SetDimensions(16, 16, 16);
  vtkNew<vtkTest::ErrorObserver> observer;
  gpu->AddObserver(vtkCommand::ErrorEvent, observer);
  gpu->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  for (int attempt = 0; attempt < 2; ++attempt) // and again: no state left half-made
  {
    observer->Clear();
    gpu->Modified();
    gpu->Update();
    const std::string error = observer->GetErrorMessage();
    expect(error.find("no OpenGL context") != std::string::npos &&
        error.find("xvfb-run") != std::string::npos,
      "the GPU filter names the missing context and the fix: '" + error + "'");
    expect(gpu->GetNumberOfOccupiedVoxels() == 0, "no voxels without a context");
  }
  vtkNew<vtkSlicemapEGLRenderWindow> window;
  window->Initialize();
  expect(!window->IsInitialized() &&
      std::string(window->GetLastError()).find("EGL") != std::string::npos,
    std::string("the EGL window reports why: '") + window->GetLastError() + "'");
  vtkNew<vtkTest::ErrorObserver> windowErrors;
  window->AddObserver(vtkCommand::ErrorEvent, windowErrors);
  window->Render();
  expect(windowErrors->GetError(), "rendering without a context is an error, not a crash");

  vtkNew<vtkSlicemapExactVoxelizer> exact;
  exact->SetModeToSurface();
  exact->SetFillRuleToParity();
  exact->SetInputConnection(sphere->GetOutputPort());
  exact->SetDimensions(16, 16, 16);
  exact->Update();
  expect(exact->GetNumberOfOccupiedVoxels() > 0, "the exact reference needs no context");
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
