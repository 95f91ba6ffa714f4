// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Refraction and absorption of CGAL's bunny (closed) in front of colored bars:
// the volume the pass estimates from its solid slicemap along the view agrees
// with vtkMassProperties (parallel camera: within the discretization bound
// area * voxel diagonal / 2, as TestSlicemapMassProperties; perspective: 0.5%),
// the first frame in a fresh window is the second's, and the picture
// matches its baseline.
#include "SlicemapRenderTestWindow.h"
#include "SlicemapTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSlicemapRefractionPass.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <iostream>

namespace
{
// A rectangle (origin and two corners) of one color in the renderer.
void AddPlane(vtkRenderer* renderer, const double origin[3], const double p1[3], const double p2[3],
  const double color[3], double ambient)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(origin[0], origin[1], origin[2]);
  plane->SetPoint1(p1[0], p1[1], p1[2]);
  plane->SetPoint2(p2[0], p2[1], p2[2]);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->SetAmbient(ambient);
  renderer->AddActor(actor);
}

// A background of colored vertical bars behind the bunny, and one bar in front.
void AddBars(vtkRenderer* renderer)
{
  const double colors[4][3] = { { 0.9, 0.25, 0.2 }, { 0.95, 0.85, 0.3 }, { 0.2, 0.35, 0.8 },
    { 0.95, 0.95, 0.9 } };
  for (int i = 0; i < 13; ++i)
  {
    const double x = -1.3 + 0.2 * i;
    const double o[3] = { x, -1.0, -0.8 }, p1[3] = { x + 0.2, -1.0, -0.8 },
                 p2[3] = { x, 1.0, -0.8 };
    AddPlane(renderer, o, p1, p2, colors[i % 4], 0.5);
  }
  const double o[3] = { -0.05, -0.6, 0.6 }, p1[3] = { 0.05, -0.6, 0.6 },
               p2[3] = { -0.05, -0.1, 0.6 }, green[3] = { 0.1, 0.6, 0.2 };
  AddPlane(renderer, o, p1, p2, green, 0.0);
}

// The mesh scaled to one unit across and centred at the origin.
vtkSmartPointer<vtkPolyData> Centered(vtkPolyData* mesh)
{
  double b[6];
  mesh->GetBounds(b);
  const double scale = 1.0 / std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  vtkNew<vtkTransform> place;
  place->Scale(scale, scale, scale);
  place->Translate(-0.5 * (b[0] + b[1]), -0.5 * (b[2] + b[3]), -0.5 * (b[4] + b[5]));
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(mesh);
  move->SetTransform(place);
  move->Update();
  return move->GetOutput();
}

// The pass's volumes against vtkMassProperties, with a parallel camera
// (twice: the window's first frame, then the second, which must show the
// same picture) and a perspective one; the number of failed checks.
int CheckVolumes(vtkRenderWindow* window, vtkRenderer* renderer, vtkSlicemapRefractionPass* pass,
  vtkPolyData* mesh)
{
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(mesh);
  mass->Update();
  const double exact = mass->GetVolume(), area = mass->GetSurfaceArea();
  int failures = 0;
  vtkCamera* camera = renderer->GetActiveCamera();
  // parallel camera: voxels are boxes of one size
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.6);
  renderer->ResetCameraClippingRange();
  window->Render();
  // the window's first frame, where VTK 9.1's camera pass leaves the
  // viewport it found after the delegate rendered into the pass's framebuffer
  vtkSmartPointer<vtkUnsignedCharArray> first = SlicemapRenderTest::Pixels(window);
  {
    const double pixel = 2 * 0.6 / window->GetSize()[1]; // square pixels
    // the slices span the bunny's depth range (at most its diagonal)
    const double slice = std::sqrt(3.0) / pass->GetNumberOfSlices();
    const double bound = area * std::sqrt(2 * pixel * pixel + slice * slice) / 2;
    const double v = pass->GetVolume();
    std::printf("parallel:    volume %.6f, vtkMassProperties %.6f, error %.2e (bound %.2e)\n", v,
      exact, std::abs(v - exact), bound);
    failures += !(std::abs(v - exact) <= bound);
  }
  window->Render();
  const int changed =
    SlicemapRenderTest::CountDifferences(first, SlicemapRenderTest::Pixels(window));
  std::printf("first frame: %d pixels differ from the second\n", changed);
  failures += changed != 0;
  // perspective camera: voxels are frusta
  camera->ParallelProjectionOff();
  renderer->ResetCameraClippingRange();
  window->Render();
  const double v = pass->GetVolume();
  std::printf("perspective: volume %.6f, vtkMassProperties %.6f, relative error %.2e\n", v, exact,
    std::abs(v - exact) / exact);
  return failures + !(std::abs(v - exact) <= 0.005 * exact);
}
}

int TestSlicemapRefractionImage(int argc, char* argv[])
{
  auto bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  if (bunny->GetNumberOfCells() == 0)
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkRenderWindow> window = SlicemapRenderTest::MakeWindow(400, 300);
  if (!window)
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkPolyData> centered = Centered(bunny);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(centered);
  vtkNew<vtkActor> glass;
  glass->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(glass);
  AddBars(renderer);

  vtkNew<vtkSlicemapRefractionPass> pass;
  pass->AddActor(glass);
  pass->SetNumberOfSlices(400);
  pass->SetAbsorptionCoefficient(0.8, 2.0, 4.0);
  pass->SetIndexOfRefraction(1.4);
  pass->ComputeVolumeOn();
  renderer->SetPass(pass);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.4, 0.3, 2.8);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange();

  int failures = CheckVolumes(window, renderer, pass, centered);
  if (pass->GetNumberOfRefractiveTriangles() != bunny->GetNumberOfCells())
  {
    std::cerr << "The pass voxelized " << pass->GetNumberOfRefractiveTriangles()
              << " triangles, not the bunny's " << bunny->GetNumberOfCells() << "\n";
    ++failures;
  }
  if (failures)
  {
    std::cerr << "FAILED: the refraction slicemap's volume or the first frame\n";
    return EXIT_FAILURE;
  }
  return SlicemapRenderTest::CompareWithBaseline(argc, argv, window);
}
