// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Image baseline: transmittance shadows in an ordinary vtkRenderer scene. An
// opaque sphere and three stacked half-transparent sheets over a ground plane,
// lit by a directional light (orthographic slicemap) and a spot light
// (perspective slicemap): the sphere's shadow is black, the sheets' shadows
// darken by half for every sheet the light crosses.
#include "SlicemapRenderTestWindow.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSlicemapTransmittancePass.h"
#include "vtkSphereSource.h"

#include <iostream>

namespace
{
void AddActor(
  vtkRenderer* renderer, vtkAlgorithm* source, double r, double g, double b, double opacity)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->SetAmbient(0.15);
  renderer->AddActor(actor);
}
}

int TestSlicemapTransmittanceImage(int argc, char* argv[])
{
  vtkSmartPointer<vtkRenderWindow> window = SlicemapRenderTest::MakeWindow(400, 300);
  if (!window)
  {
    return EXIT_FAILURE;
  }

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPlaneSource> ground;
  ground->SetOrigin(-3, -3, 0);
  ground->SetPoint1(3, -3, 0);
  ground->SetPoint2(-3, 3, 0);
  AddActor(renderer, ground, 0.9, 0.9, 0.9, 1.0);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(-1, 0, 1.2);
  sphere->SetRadius(0.6);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  AddActor(renderer, sphere, 0.8, 0.3, 0.2, 1.0);
  vtkNew<vtkPlaneSource> sheets[3];
  for (int i = 0; i < 3; ++i)
  {
    const double y = -1 + 0.3 * i, z = 0.8 + 0.5 * i;
    sheets[i]->SetOrigin(0.5, y, z);
    sheets[i]->SetPoint1(2.0, y, z);
    sheets[i]->SetPoint2(0.5, y + 1.5, z);
    AddActor(renderer, sheets[i], 0.2, 0.6, 0.3, 0.5);
  }
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPositional(false);
  sun->SetPosition(1, 0.5, 3);
  sun->SetFocalPoint(0, 0, 0);
  sun->SetIntensity(0.7);
  renderer->AddLight(sun);
  vtkNew<vtkLight> spot;
  spot->SetLightTypeToSceneLight();
  spot->SetPositional(true);
  spot->SetPosition(-2, -2, 5);
  spot->SetFocalPoint(0, 0, 0);
  spot->SetConeAngle(35);
  spot->SetIntensity(0.5);
  renderer->AddLight(spot);

  vtkNew<vtkSlicemapTransmittancePass> pass;
  pass->SetResolution(512);
  pass->SetNumberOfSlices(128);
  renderer->SetPass(pass);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(2, -7, 5);
  camera->SetFocalPoint(0, 0, 0.5);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();
  window->Render();
  if (pass->GetNumberOfShadowingLights() != 2 || pass->GetNumberOfOpacityGroups() != 2)
  {
    std::cerr << "Expected 2 shadowing lights and 2 opacity groups (1 and 0.5), got "
              << pass->GetNumberOfShadowingLights() << " and " << pass->GetNumberOfOpacityGroups()
              << "\n";
    return EXIT_FAILURE;
  }

  return SlicemapRenderTest::CompareWithBaseline(argc, argv, window);
}
