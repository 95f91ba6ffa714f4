// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Image baseline: bunny00 voxelized solid at 96^3 on the GPU, its occupancy
// contoured and rendered, compared with Testing/Data/Baseline.
#include "SlicemapRenderTestWindow.h"
#include "SlicemapTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFlyingEdges3D.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSlicemapVoxelizer.h"

int TestSlicemapVolumeImage(int argc, char* argv[])
{
  const auto bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  vtkSmartPointer<vtkRenderWindow> window = SlicemapRenderTest::MakeWindow(400, 400);
  if (!window)
  {
    return EXIT_FAILURE;
  }

  // voxelize in the window that renders the result: the shared-window path
  vtkNew<vtkSlicemapVoxelizer> voxelizer;
  voxelizer->SetFillRuleToParity();
  voxelizer->SetRenderWindow(window);
  voxelizer->SetInputData(bunny);
  voxelizer->SetDimensions(96, 96, 96);
  voxelizer->SetModeToSolid();

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputConnection(voxelizer->GetOutputPort());
  contour->SetValue(0, 0.5);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(contour->GetOutputPort());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.86, 0.62, 0.32);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.15, 0.17, 0.2);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCamera();
  window->Render();

  return SlicemapRenderTest::CompareWithBaseline(argc, argv, window);
}
