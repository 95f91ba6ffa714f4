// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Resources: 1000 voxelizations in one process (sizes, axes and modes
// varying) do not grow resident memory nor the GL objects of the context, and
// 40 filters each creating and destroying their own GL context do not grow
// resident memory either. Prints the resident memory it measured.
#include "SlicemapTestResources.h"

#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPolyData.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkSphereSource.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
using SlicemapTest::CheckResident;
using SlicemapTest::ResidentMiB;

// Live GL objects of the context: names up to the next one it would hand out
// (GL names only grow here) that still name an object.
struct GLObjects
{
  int Buffers = 0, Textures = 0, Framebuffers = 0, VertexArrays = 0, Programs = 0, Shaders = 0;
  bool operator==(const GLObjects& o) const
  {
    return Buffers == o.Buffers && Textures == o.Textures && Framebuffers == o.Framebuffers &&
      VertexArrays == o.VertexArrays && Programs == o.Programs && Shaders == o.Shaders;
  }
};

GLObjects CountObjects(vtkRenderWindow* window)
{
  GLObjects count;
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!gl)
  {
    return count;
  }
  gl->MakeCurrent();
  GLuint next[4];
  glGenBuffers(1, next);
  glGenTextures(1, next + 1);
  glGenFramebuffers(1, next + 2);
  glGenVertexArrays(1, next + 3);
  for (GLuint i = 1; i < next[0]; ++i)
  {
    count.Buffers += glIsBuffer(i) == GL_TRUE;
  }
  for (GLuint i = 1; i < next[1]; ++i)
  {
    count.Textures += glIsTexture(i) == GL_TRUE;
  }
  for (GLuint i = 1; i < next[2]; ++i)
  {
    count.Framebuffers += glIsFramebuffer(i) == GL_TRUE;
  }
  for (GLuint i = 1; i < next[3]; ++i)
  {
    count.VertexArrays += glIsVertexArray(i) == GL_TRUE;
  }
  for (GLuint i = 1; i < 4096; ++i)
  {
    count.Programs += glIsProgram(i) == GL_TRUE;
    count.Shaders += glIsShader(i) == GL_TRUE;
  }
  glDeleteBuffers(1, next);
  glDeleteTextures(1, next + 1);
  glDeleteFramebuffers(1, next + 2);
  glDeleteVertexArrays(1, next + 3);
  gl->ReleaseCurrent();
  return count;
}

void Print(const char* when, const GLObjects& c)
{
  std::printf("  GL objects %s: %d buffers, %d textures, %d framebuffers, %d vertex arrays, "
              "%d programs, %d shaders\n",
    when, c.Buffers, c.Textures, c.Framebuffers, c.VertexArrays, c.Programs, c.Shaders);
}

struct Job
{
  int Dims[3];
  int Axis;
  int Mode;
};

// 250 jobs of varying sizes, axes and modes (seed 42), now and then a wide
// image or more than 1024 slices (two passes, all render targets).
std::vector<Job> MakeJobs()
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(42);
  auto next = [&](int lo, int hi)
  {
    random->Next();
    return static_cast<int>(random->GetRangeValue(lo, hi + 1)) % (hi + 1);
  };
  std::vector<Job> jobs;
  for (int i = 1; i <= 250; ++i)
  {
    jobs.push_back({ { next(4, 64) * (i % 97 == 0 ? 4 : 1), next(4, 64),
                       next(4, 48) + (i % 89 == 0 ? 1100 : 0) },
      next(0, 2), next(0, 1) });
  }
  return jobs;
}

// One round of every job in `filter`, adding to `occupied`; returns 1 (and
// stops) at the first empty volume.
int RunRound(vtkSlicemapVoxelizer* filter, const std::vector<Job>& jobs, long long& occupied)
{
  for (size_t j = 0; j < jobs.size(); ++j)
  {
    const Job& job = jobs[j];
    filter->SetDimensions(job.Dims[0], job.Dims[1], job.Dims[2]);
    filter->SetSlicingAxis(job.Axis);
    filter->SetMode(job.Mode);
    filter->SetGeneratePackedSlicemap(j % 2);
    filter->Update();
    occupied += filter->GetNumberOfOccupiedVoxels();
    if (filter->GetNumberOfOccupiedVoxels() == 0)
    {
      std::printf("job %d gave an empty volume  <-- FAIL\n", static_cast<int>(j));
      return 1;
    }
  }
  return 0;
}

// The jobs run 4 times over in one filter. The first round fills what is kept
// on purpose or cached by the GL driver (render targets at their largest
// size, compiled shader variants); the next 750 voxelizations must not grow
// anything. Returns the number of failures.
int CheckRepeatedJobs(vtkSphereSource* sphere, long long& occupied)
{
  const std::vector<Job> jobs = MakeJobs();
  vtkNew<vtkSlicemapVoxelizer> filter;
  filter->SetFillRuleToParity();
  filter->SetInputConnection(sphere->GetOutputPort());
  const double start = ResidentMiB();
  std::vector<double> resident;
  GLObjects warmObjects;
  int failures = 0;
  const int rounds = 4;
  for (int round = 0; round < rounds; ++round)
  {
    failures += RunRound(filter, jobs, occupied);
    resident.push_back(ResidentMiB());
    if (round == 0)
    {
      warmObjects = CountObjects(filter->GetRenderWindow());
    }
  }
  const GLObjects afterObjects = CountObjects(filter->GetRenderWindow());
  std::printf("%d voxelizations in one filter (%d rounds of %d jobs): resident %.1f MiB at start",
    rounds * static_cast<int>(jobs.size()), rounds, static_cast<int>(jobs.size()), start);
  for (int round = 0; round < rounds; ++round)
  {
    std::printf(", %.1f after round %d", resident[round], round + 1);
  }
  std::printf(" (growth after round 1: %.2f MiB)\n", resident.back() - resident[0]);
  Print("after round 1", warmObjects);
  Print("at the end", afterObjects);
  if (CheckResident && resident.back() - resident[0] > 2.0)
  {
    std::printf("resident memory grew by %.2f MiB  <-- FAIL\n", resident.back() - resident[0]);
    ++failures;
  }
  if (!(afterObjects == warmObjects) || warmObjects.Buffers == 0)
  {
    std::printf("GL objects leaked  <-- FAIL\n");
    ++failures;
  }
  return failures;
}

// 40 filters that own (create and destroy) their GL context. Returns the
// number of failures.
int CheckOwnedContexts(vtkSphereSource* sphere)
{
  int failures = 0;
  double contextsWarm = 0.0;
  const int filters = 40;
  for (int i = 1; i <= filters; ++i)
  {
    vtkNew<vtkSlicemapVoxelizer> owner;
    owner->SetModeToSurface();
    owner->SetFillRuleToParity();
    owner->SetInputConnection(sphere->GetOutputPort());
    owner->SetDimensions(32, 32, 32);
    owner->Update();
    if (owner->GetNumberOfOccupiedVoxels() == 0)
    {
      std::printf("filter %d gave an empty volume  <-- FAIL\n", i);
      ++failures;
      break;
    }
    if (i == 10)
    {
      contextsWarm = ResidentMiB();
    }
  }
  const double contextsAfter = ResidentMiB();
  std::printf("%d filters with their own GL context: resident %.1f MiB after 10, %.1f MiB "
              "after %d (growth %.2f MiB)\n",
    filters, contextsWarm, contextsAfter, filters, contextsAfter - contextsWarm);
  if (CheckResident && contextsAfter - contextsWarm > 4.0)
  {
    std::printf("resident memory grew with each context  <-- FAIL\n");
    ++failures;
  }
  return failures;
}
}

int TestSlicemapResources(int, char*[])
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  sphere->Update();
  long long occupied = 0;
  int failures = CheckRepeatedJobs(sphere, occupied);
  failures += CheckOwnedContexts(sphere);
  return failures || occupied == 0 ? EXIT_FAILURE : EXIT_SUCCESS;
}
