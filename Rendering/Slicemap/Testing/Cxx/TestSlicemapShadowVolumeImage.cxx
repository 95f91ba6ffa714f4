// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Shadow volumes, culled and clamped with the receivers' slicemap, against
// the same pass without culling and clamping: the two images must be equal
// to the bit, from two cameras (the kept triangles are the plain volumes'
// own, see vtkSlicemapShadowVolumes::VolumeCuts), the culled casters exactly those whose shadow
// misses every receiver (two balloons far off the ground, found from the light's direction here),
// and the culled, clamped volumes must rasterize fewer fragments. Then the image against its
// baseline. Scene: 3 x 3 cones (casting and receiving) on a ground patch (receiving), four balloons
// (casting only), a directional sun.
#include "SlicemapRenderTestWindow.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkConeSource.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSlicemapShadowVolumePass.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <iostream>

namespace
{
const double Sun[3] = { -2.0, -1.0, 2.5 }; // position; the focal point is the origin
const double GroundHalf = 3.0;
const double BalloonRadius = 0.4;
const double Balloons[4][3] = { { 0.4, -0.9, 2.6 }, { -1.0, 1.2, 3.2 }, { -9.0, 0.0, 2.0 },
  { 7.0, 8.0, 2.5 } };

void AddActor(vtkRenderer* renderer, vtkAlgorithm* source, const double color[3],
  const double position[3], bool cast, bool receive)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(triangles->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetPosition(position[0], position[1], position[2]);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->SetAmbient(0.2);
  vtkNew<vtkInformation> keys;
  if (cast)
  {
    keys->Set(vtkSlicemapShadowVolumePass::CASTER(), 1);
  }
  if (receive)
  {
    keys->Set(vtkSlicemapShadowVolumePass::RECEIVER(), 1);
  }
  actor->SetPropertyKeys(keys);
  renderer->AddActor(actor);
}

// Where the light puts a point's shadow on the ground plane z = 0.
void GroundShadow(const double p[3], double out[2])
{
  const double t = p[2] / Sun[2]; // the light travels along -Sun
  out[0] = p[0] - t * Sun[0];
  out[1] = p[1] - t * Sun[1];
}

// Balloons whose shadow (a disc of their radius, padded) misses the ground.
int ExpectedCulled(const double balloons[][3], int n, double radius)
{
  int culled = 0;
  for (int i = 0; i < n; ++i)
  {
    double s[2];
    GroundShadow(balloons[i], s);
    const double reach = GroundHalf + 3 * radius; // the shadow is an ellipse, stretched
    culled += (std::abs(s[0]) > reach || std::abs(s[1]) > reach) ? 1 : 0;
  }
  return culled;
}
}

// The ground, the cones, the balloons (at Balloons) and the sun.
void AddScene(vtkRenderer* renderer)
{
  vtkNew<vtkPlaneSource> ground;
  ground->SetOrigin(-GroundHalf, -GroundHalf, 0);
  ground->SetPoint1(GroundHalf, -GroundHalf, 0);
  ground->SetPoint2(-GroundHalf, GroundHalf, 0);
  const double sand[3] = { 0.85, 0.8, 0.65 }, green[3] = { 0.25, 0.6, 0.25 },
               red[3] = { 0.85, 0.3, 0.2 }, origin[3] = { 0, 0, 0 };
  AddActor(renderer, ground, sand, origin, false, true);
  vtkNew<vtkConeSource> cone;
  cone->SetResolution(12);
  cone->SetHeight(1.4);
  cone->SetRadius(0.45);
  cone->SetDirection(0, 0, 1);
  cone->SetCenter(0, 0, 0.7);
  for (int i = 0; i < 9; ++i)
  {
    const double at[3] = { -1.8 + 1.8 * (i % 3), -1.8 + 1.8 * (i / 3), 0.0 };
    AddActor(renderer, cone, green, at, true, true);
  }
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(BalloonRadius);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(10);
  for (const auto& at : Balloons)
  {
    AddActor(renderer, sphere, red, at, true, false);
  }
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPositional(false);
  sun->SetPosition(Sun[0], Sun[1], Sun[2]);
  sun->SetFocalPoint(0, 0, 0);
  renderer->AddLight(sun);
}

namespace
{
// The GL counts of the volumes' faces in the last frame.
struct VolumeCounts
{
  vtkTypeInt64 Samples = 0;
  vtkTypeInt64 Fragments = 0;
};

VolumeCounts Counts(vtkSlicemapShadowVolumePass* pass)
{
  return { pass->GetShadowVolumeSamples(), pass->GetShadowVolumeFragments() };
}

// From the camera at `eye`: the pixels where the culled, clamped image
// differs from the plain one, with both modes' counts; -1 when the culled
// casters are not the `expected` balloons (or plain mode culls).
int CompareModes(vtkRenderWindow* window, vtkRenderer* renderer, vtkSlicemapShadowVolumePass* pass,
  const double eye[3], int expected, VolumeCounts& cc, VolumeCounts& plain)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(eye[0], eye[1], eye[2]);
  camera->SetFocalPoint(0, 0, 0.5);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();
  pass->CullingOn();
  pass->ClampingOn();
  window->Render();
  vtkSmartPointer<vtkUnsignedCharArray> culledClamped = SlicemapRenderTest::Pixels(window);
  cc = Counts(pass);
  const bool culled =
    pass->GetNumberOfCasters() == 13 && pass->GetNumberOfCulledCasters() == expected;
  if (!culled)
  {
    std::cerr << "Expected 13 casters, " << expected << " of them culled, got "
              << pass->GetNumberOfCasters() << " and " << pass->GetNumberOfCulledCasters() << "\n";
  }
  pass->CullingOff();
  pass->ClampingOff();
  window->Render();
  plain = Counts(pass);
  const int differing =
    SlicemapRenderTest::CountDifferences(SlicemapRenderTest::Pixels(window), culledClamped);
  return culled && pass->GetNumberOfCulledCasters() == 0 ? differing : -1;
}
}

int TestSlicemapShadowVolumeImage(int argc, char* argv[])
{
  vtkSmartPointer<vtkRenderWindow> window = SlicemapRenderTest::MakeWindow(400, 300);
  if (!window)
  {
    return EXIT_FAILURE;
  }

  vtkNew<vtkRenderer> renderer;
  AddScene(renderer);
  vtkNew<vtkSlicemapShadowVolumePass> pass;
  renderer->SetPass(pass);
  window->AddRenderer(renderer);
  const int expected = ExpectedCulled(Balloons, 4, BalloonRadius);
  if (expected != 2)
  {
    std::cerr << "The scene should have 2 balloons to cull, the independent count says " << expected
              << "\n";
    return EXIT_FAILURE;
  }
  // the baseline's camera last; a low one across the shadows' edges first
  const double eyes[2][3] = { { -6.5, 4.0, 2.2 }, { 1.5, -8, 5.5 } };
  for (const auto& eye : eyes)
  {
    VolumeCounts cc, plain;
    const int differing = CompareModes(window, renderer, pass, eye, expected, cc, plain);
    std::cout << "camera at " << eye[0] << ", " << eye[1] << ", " << eye[2]
              << ": volume samples passed " << cc.Samples << " (culled, clamped) vs "
              << plain.Samples << " (plain); fragment shader invocations " << cc.Fragments << " vs "
              << plain.Fragments << "; " << differing << " pixels differ\n";
    if (differing != 0)
    {
      std::cerr << "The culled, clamped volumes' image is not the plain volumes' one\n";
      return EXIT_FAILURE;
    }
    if (cc.Fragments >= 0 ? cc.Fragments >= plain.Fragments : cc.Samples >= plain.Samples)
    {
      std::cerr << "Culling and clamping did not reduce the volumes' fragments\n";
      return EXIT_FAILURE;
    }
  }

  pass->CullingOn();
  pass->ClampingOn();
  window->Render();
  return SlicemapRenderTest::CompareWithBaseline(argc, argv, window);
}
