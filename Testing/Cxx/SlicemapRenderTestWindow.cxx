// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlicemapRenderTestWindow.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkSlicemapOffscreenWindow.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace SlicemapRenderTest
{
vtkSmartPointer<vtkRenderWindow> MakeWindow(int width, int height)
{
  std::string error;
  vtkSmartPointer<vtkRenderWindow> window = vtkSlicemapOffscreenWindow::Create(error);
  if (!window)
  {
    std::cerr << "No render window: " << error << "\n";
    return nullptr;
  }
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  return window;
}

int CompareWithBaseline(int argc, char* argv[], vtkRenderWindow* window)
{
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}

vtkSmartPointer<vtkUnsignedCharArray> Pixels(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ShouldRerenderOff();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto* pixels =
    vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  vtkSmartPointer<vtkUnsignedCharArray> copy = vtkSmartPointer<vtkUnsignedCharArray>::New();
  copy->DeepCopy(pixels);
  return copy;
}

int CountDifferences(vtkUnsignedCharArray* a, vtkUnsignedCharArray* b)
{
  int count = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); i += 3)
  {
    count += a->GetValue(i) != b->GetValue(i) || a->GetValue(i + 1) != b->GetValue(i + 1) ||
      a->GetValue(i + 2) != b->GetValue(i + 2);
  }
  return count;
}
}
