// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Sharing and threads (see vtkSlicemapVoxelizer):
// - two filters sharing one render window interleave updates with results
//   bit-identical to a filter owning its window, and VTK renders the window
//   the same before and after they voxelize in it (GL state restored);
// - destroying one filter leaves the others' contexts working;
// - filters updated from several threads at once give the same results as
//   sequential updates, and a filter may be updated from one thread after
//   another; a shared window whose context is current in another thread is
//   refused with a clear error.
#include "vtkActor.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkSlicemapEGLRenderWindow.h"
#include "vtkSlicemapGPUVoxelizer.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace
{
int failures = 0;

void Expect(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::printf("FAILED: %s\n", what.c_str());
    ++failures;
  }
}

struct Job
{
  int Dims[3];
  int Axis;
  int Mode;
};

std::vector<Job> Jobs()
{
  std::vector<Job> jobs;
  for (int i = 0; i < 12; ++i)
  {
    jobs.push_back({ { 20 + 7 * i, 48 - 2 * i, 16 + 5 * i }, i % 3, i % 2 });
  }
  return jobs;
}

std::vector<unsigned int> Run(vtkSlicemapVoxelizer* filter, const Job& job)
{
  filter->SetDimensions(job.Dims[0], job.Dims[1], job.Dims[2]);
  filter->SetSlicingAxis(job.Axis);
  filter->SetMode(job.Mode);
  filter->GenerateOccupancyOff();
  filter->GeneratePackedSlicemapOn();
  filter->Update();
  auto* words =
    vtkUnsignedIntArray::SafeDownCast(filter->GetPackedOutput()->GetPointData()->GetScalars());
  if (!words || filter->GetNumberOfOccupiedVoxels() == 0)
  {
    return {};
  }
  return std::vector<unsigned int>(
    words->GetPointer(0), words->GetPointer(0) + words->GetNumberOfValues());
}

std::vector<unsigned char> Grab(vtkRenderWindow* window)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  return std::vector<unsigned char>(
    rgb->GetPointer(0), rgb->GetPointer(0) + rgb->GetNumberOfValues());
}

using Results = std::vector<std::vector<unsigned int>>;

// The reference: one filter owning its window, all jobs sequentially.
Results ReferenceResults(vtkSphereSource* sphere, const std::vector<Job>& jobs)
{
  Results expected;
  vtkNew<vtkSlicemapVoxelizer> owner;
  owner->SetFillRuleToParity();
  owner->SetInputConnection(sphere->GetOutputPort());
  for (const Job& job : jobs)
  {
    expected.push_back(Run(owner, job));
    Expect(!expected.back().empty(), "the reference filter voxelizes");
  }
  return expected;
}

// two filters in one window that VTK also renders into
void CheckSharedWindow(
  vtkSphereSource* sphere, const std::vector<Job>& jobs, const Results& expected)
{
  vtkNew<vtkSlicemapEGLRenderWindow> window;
  window->SetSize(160, 120);
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  renderer->SetBackground(0.2, 0.3, 0.4);
  window->AddRenderer(renderer);
  const std::vector<unsigned char> before = Grab(window);
  vtkSmartPointer<vtkSlicemapVoxelizer> a = vtkSmartPointer<vtkSlicemapVoxelizer>::New();
  a->SetDimensions(128, 128, 128);
  a->SetModeToSurface();
  a->SetFillRuleToParity();
  vtkNew<vtkSlicemapVoxelizer> b;
  b->SetFillRuleToParity();
  a->SetRenderWindow(window);
  b->SetRenderWindow(window);
  a->SetInputConnection(sphere->GetOutputPort());
  b->SetInputConnection(sphere->GetOutputPort());
  for (size_t j = 0; j < jobs.size(); ++j)
  {
    Expect(Run(j % 2 ? b.Get() : a.Get(), jobs[j]) == expected[j],
      "shared window, job " + std::to_string(j));
  }
  const std::vector<unsigned char> after = Grab(window);
  Expect(!before.empty() && before == after, "VTK renders the shared window as before");
  a = nullptr; // its GL objects go, b's stay
  Expect(Run(b, jobs[3]) == expected[3], "the other filter after one sharing it is destroyed");
}

// a shared window destroyed before the filter: the filter makes its own
void CheckSharedWindowDestroyedFirst(
  vtkSphereSource* sphere, const std::vector<Job>& jobs, const Results& expected)
{
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetFillRuleToParity();
  filter->SetInputConnection(sphere->GetOutputPort());
  {
    vtkNew<vtkSlicemapEGLRenderWindow> window;
    filter->SetRenderWindow(window);
    Expect(Run(filter, jobs[7]) == expected[7], "in a shared window");
  }
  Expect(filter->GetRenderWindow() == nullptr, "the filter does not keep a shared window");
  Expect(Run(filter, jobs[8]) == expected[8], "after the shared window is gone");
}

// owned contexts: destroying one leaves the other working
void CheckOwnedContexts(
  vtkSphereSource* sphere, const std::vector<Job>& jobs, const Results& expected)
{
  auto a = vtkSmartPointer<vtkSlicemapVoxelizer>::New();
  a->SetFillRuleToParity();
  vtkNew<vtkSlicemapVoxelizer> b;
  b->SetFillRuleToParity();
  a->SetInputConnection(sphere->GetOutputPort());
  b->SetInputConnection(sphere->GetOutputPort());
  Expect(Run(a, jobs[0]) == expected[0] && Run(b, jobs[1]) == expected[1], "two owners");
  a = nullptr;
  Expect(Run(b, jobs[2]) == expected[2], "an owner after another owner is destroyed");
}

// four threads, each its own filter, all jobs each, at once
void CheckConcurrentThreads(
  vtkSphereSource* sphere, const std::vector<Job>& jobs, const Results& expected)
{
  const int numThreads = 4;
  std::vector<std::vector<std::vector<unsigned int>>> results(numThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < numThreads; ++t)
  {
    threads.emplace_back(
      [&, t]()
      {
        vtkNew<vtkSlicemapVoxelizer> filter;
        filter->SetFillRuleToParity();
        filter->SetInputData(sphere->GetOutput());
        for (size_t j = 0; j < jobs.size(); ++j)
        {
          results[t].push_back(Run(filter, jobs[(j + 3 * t) % jobs.size()]));
        }
      });
  }
  for (auto& thread : threads)
  {
    thread.join();
  }
  for (int t = 0; t < numThreads; ++t)
  {
    for (size_t j = 0; j < jobs.size(); ++j)
    {
      Expect(results[t][j] == expected[(j + 3 * t) % jobs.size()],
        "thread " + std::to_string(t) + ", job " + std::to_string(j));
    }
  }
}

// one filter updated from one thread, then another, then this one
void CheckThreadAfterThread(
  vtkSphereSource* sphere, const std::vector<Job>& jobs, const Results& expected)
{
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetFillRuleToParity();
  filter->SetInputData(sphere->GetOutput());
  std::vector<unsigned int> first, second;
  std::thread([&]() { first = Run(filter, jobs[4]); }).join();
  std::thread([&]() { second = Run(filter, jobs[5]); }).join();
  Expect(first == expected[4] && second == expected[5], "one filter from several threads");
  Expect(Run(filter, jobs[6]) == expected[6], "and back in the main thread");
}

// a shared window current in this thread cannot be used from another one
void CheckWindowCurrentElsewhere(
  vtkSphereSource* sphere, const std::vector<Job>& jobs, const Results& expected)
{
  vtkNew<vtkSlicemapEGLRenderWindow> window;
  window->Initialize();
  window->MakeCurrent();
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetFillRuleToParity();
  filter->SetRenderWindow(window);
  filter->SetInputData(sphere->GetOutput());
  vtkNew<vtkTest::ErrorObserver> observer;
  filter->GetGPUVoxelizer()->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  std::vector<unsigned int> result;
  std::thread([&]() { result = Run(filter, jobs[0]); }).join();
  Expect(result.empty(), "a window current in another thread is refused");
  const std::string error = observer->GetErrorMessage();
  Expect(error.find("current in another thread") != std::string::npos,
    "with a clear error: '" + error + "'");
  Expect(Run(filter, jobs[0]) == expected[0], "the owning thread still voxelizes in it");
}
}

int TestSlicemapSharing(int, char*[])
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  sphere->Update();
  const std::vector<Job> jobs = Jobs();
  const Results expected = ReferenceResults(sphere, jobs);
  CheckSharedWindow(sphere, jobs, expected);
  CheckSharedWindowDestroyedFirst(sphere, jobs, expected);
  CheckOwnedContexts(sphere, jobs, expected);
  CheckConcurrentThreads(sphere, jobs, expected);
  CheckThreadAfterThread(sphere, jobs, expected);
  CheckWindowCurrentElsewhere(sphere, jobs, expected);
  std::printf("%d failure(s)\n", failures);
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
