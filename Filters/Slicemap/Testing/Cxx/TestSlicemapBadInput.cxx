// Bad input gets a clear error (or, for empty input, a warning and an empty
// volume) before any allocation; nothing crashes.
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

namespace
{
int failures = 0;

void Expect(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

// Update and return the error (or warning) text the filter reported.
std::string Run(vtkSlicemapVoxelizer* filter, bool warning = false)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  const unsigned long event = warning ? vtkCommand::WarningEvent : vtkCommand::ErrorEvent;
  filter->AddObserver(event, observer);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->Update();
  filter->RemoveObservers(event);
  filter->GetExecutive()->RemoveObservers(vtkCommand::ErrorEvent);
  return warning ? observer->GetWarningMessage() : observer->GetErrorMessage();
}

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}
}

int TestSlicemapBadInput(int, char*[])
{
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();

  {
    // empty input: a warning, an empty volume of the requested size
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkSlicemapVoxelizer> filter;
    filter->SetInputData(empty);
    filter->SetDimensions(8, 9, 10);
    const std::string warning = Run(filter, true);
    Expect(Contains(warning, "no polygons"), "empty input warns: '" + warning + "'");
    int dims[3];
    filter->GetOutput()->GetDimensions(dims);
    Expect(dims[0] == 8 && dims[1] == 9 && dims[2] == 10, "empty input gives 8x9x10");
    Expect(filter->GetNumberOfOccupiedVoxels() == 0, "empty input gives an empty volume");
  }
  for (double bad : { std::numeric_limits<double>::quiet_NaN(),
         std::numeric_limits<double>::infinity() })
  {
    vtkNew<vtkPolyData> mesh;
    mesh->DeepCopy(sphere->GetOutput());
    mesh->GetPoints()->SetPoint(3, 0.0, bad, 0.0);
    vtkNew<vtkSlicemapVoxelizer> filter;
    filter->SetInputData(mesh);
    const std::string error = Run(filter);
    Expect(Contains(error, "NaN or infinite"), "non-finite coordinates: '" + error + "'");
  }
  {
    vtkNew<vtkSlicemapVoxelizer> filter;
    filter->SetInputConnection(sphere->GetOutputPort());
    filter->SetDimensions(16, 0, 16);
    const std::string error = Run(filter);
    Expect(Contains(error, "must be positive"), "zero dims: '" + error + "'");
    filter->SetDimensions(16, 16, -3);
    Expect(Contains(Run(filter), "must be positive"), "negative dims");
  }
  {
    // 2^20 cubed voxels: refused before allocation, naming the memory
    vtkNew<vtkSlicemapVoxelizer> filter;
    filter->SetInputConnection(sphere->GetOutputPort());
    filter->SetDimensions(1 << 20, 1 << 20, 1 << 20);
    const std::string error = Run(filter);
    Expect(Contains(error, "MiB") || Contains(error, "too large"), "absurd dims: '" + error + "'");
  }
  {
    vtkNew<vtkSlicemapVoxelizer> filter;
    filter->SetInputConnection(sphere->GetOutputPort());
    filter->SetModelBounds(0, 1, 0, std::numeric_limits<double>::infinity(), 0, 1);
    Expect(Contains(Run(filter), "finite"), "infinite bounds");
  }
  {
    // lines and vertices only: a warning, an empty volume
    vtkNew<vtkPolyData> lines;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 1, 1);
    lines->SetPoints(points);
    lines->AllocateEstimate(1, 2);
    vtkIdType ids[2] = { 0, 1 };
    lines->InsertNextCell(VTK_LINE, 2, ids);
    vtkNew<vtkSlicemapVoxelizer> filter;
    filter->SetInputData(lines);
    const std::string warning = Run(filter, true);
    Expect(Contains(warning, "lines") || Contains(warning, "no polygons"),
      "lines only warns: '" + warning + "'");
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
