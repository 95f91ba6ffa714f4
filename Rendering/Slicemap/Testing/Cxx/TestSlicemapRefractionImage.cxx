// Refraction and absorption of CGAL's bunny (closed) in front of colored bars:
// the volume the pass estimates from its solid slicemap along the view agrees
// with vtkMassProperties (parallel camera: within the discretization bound
// area * voxel diagonal / 2, as TestSlicemapMassProperties; perspective: 0.5%),
// and the picture matches its baseline.
#include "SlicemapTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSlicemapOffscreenWindow.h"
#include "vtkSlicemapRefractionPass.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

int TestSlicemapRefractionImage(int argc, char* argv[])
{
  auto bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  if (bunny->GetNumberOfCells() == 0)
  {
    return EXIT_FAILURE;
  }
  std::string error;
  vtkSmartPointer<vtkRenderWindow> window = vtkSlicemapOffscreenWindow::Create(error);
  if (!window)
  {
    std::cerr << error << "\n";
    return EXIT_FAILURE;
  }
  const int width = 400, height = 300;
  window->SetSize(width, height);
  window->SetMultiSamples(0);

  // the bunny, one unit across, centred at the origin
  double b[6];
  bunny->GetBounds(b);
  const double scale = 1.0 / std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  vtkNew<vtkTransform> place;
  place->Scale(scale, scale, scale);
  place->Translate(-0.5 * (b[0] + b[1]), -0.5 * (b[2] + b[3]), -0.5 * (b[4] + b[5]));
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(bunny);
  move->SetTransform(place);
  move->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(move->GetOutputPort());
  vtkNew<vtkActor> glass;
  glass->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(glass);
  // a background of colored vertical bars behind it, and one bar in front
  const double colors[4][3] = { { 0.9, 0.25, 0.2 }, { 0.95, 0.85, 0.3 }, { 0.2, 0.35, 0.8 },
    { 0.95, 0.95, 0.9 } };
  for (int i = 0; i < 13; ++i)
  {
    vtkNew<vtkPlaneSource> bar;
    const double x = -1.3 + 0.2 * i;
    bar->SetOrigin(x, -1.0, -0.8);
    bar->SetPoint1(x + 0.2, -1.0, -0.8);
    bar->SetPoint2(x, 1.0, -0.8);
    vtkNew<vtkPolyDataMapper> barMapper;
    barMapper->SetInputConnection(bar->GetOutputPort());
    vtkNew<vtkActor> barActor;
    barActor->SetMapper(barMapper);
    barActor->GetProperty()->SetColor(colors[i % 4][0], colors[i % 4][1], colors[i % 4][2]);
    barActor->GetProperty()->SetAmbient(0.5);
    renderer->AddActor(barActor);
  }
  vtkNew<vtkPlaneSource> front;
  front->SetOrigin(-0.05, -0.6, 0.6);
  front->SetPoint1(0.05, -0.6, 0.6);
  front->SetPoint2(-0.05, -0.1, 0.6);
  vtkNew<vtkPolyDataMapper> frontMapper;
  frontMapper->SetInputConnection(front->GetOutputPort());
  vtkNew<vtkActor> frontActor;
  frontActor->SetMapper(frontMapper);
  frontActor->GetProperty()->SetColor(0.1, 0.6, 0.2);
  renderer->AddActor(frontActor);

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

  vtkNew<vtkMassProperties> mass;
  mass->SetInputConnection(move->GetOutputPort());
  mass->Update();
  const double exact = mass->GetVolume(), area = mass->GetSurfaceArea();
  int failures = 0;

  // parallel camera: voxels are boxes of one size
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.6);
  renderer->ResetCameraClippingRange();
  window->Render();
  {
    const double pixel = 2 * 0.6 / height; // square pixels
    // the slices span the bunny's depth range (at most its diagonal)
    const double slice = std::sqrt(3.0) / pass->GetNumberOfSlices();
    const double bound = area * std::sqrt(2 * pixel * pixel + slice * slice) / 2;
    const double v = pass->GetVolume();
    std::printf("parallel:    volume %.6f, vtkMassProperties %.6f, error %.2e (bound %.2e)\n", v,
      exact, std::abs(v - exact), bound);
    failures += !(std::abs(v - exact) <= bound);
  }
  // perspective camera: voxels are frusta
  camera->ParallelProjectionOff();
  renderer->ResetCameraClippingRange();
  window->Render();
  {
    const double v = pass->GetVolume();
    std::printf("perspective: volume %.6f, vtkMassProperties %.6f, relative error %.2e\n", v, exact,
      std::abs(v - exact) / exact);
    failures += !(std::abs(v - exact) <= 0.005 * exact);
  }
  if (pass->GetNumberOfRefractiveTriangles() != bunny->GetNumberOfCells())
  {
    std::cerr << "The pass voxelized " << pass->GetNumberOfRefractiveTriangles()
              << " triangles, not the bunny's " << bunny->GetNumberOfCells() << "\n";
    ++failures;
  }
  if (failures)
  {
    std::cerr << "FAILED: the refraction slicemap's volume\n";
    return EXIT_FAILURE;
  }
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
