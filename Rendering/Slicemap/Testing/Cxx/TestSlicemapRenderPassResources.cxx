// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Render-pass resources: a scene with each pass (transmittance shadows,
// refraction, refraction as the transmittance pass's delegate, shadow
// volumes) is built,
// rendered and destroyed 100 times in one render window, and 100 times with
// a window of its own. Every scene's window, renderer, passes and actors are
// gone once the last reference to them is dropped (no reference cycle), and
// neither resident memory nor the shared window's live GL objects grow once
// each kind of scene was seen. Prints what it measured.
#include "SlicemapRenderTestWindow.h"
#include "SlicemapTestResources.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSlicemapRefractionPass.h"
#include "vtkSlicemapShadowVolumePass.h"
#include "vtkSlicemapTransmittancePass.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkWeakPointer.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::CheckResident;
using SlicemapTest::ResidentMiB;
const char* const ResidentNote = CheckResident ? "" : "; not checked under AddressSanitizer";

constexpr int Iterations = 100;
constexpr int Kinds = 4; // transmittance, refraction, refraction inside transmittance, volumes
const char* const KindNames[Kinds] = { "transmittance", "refraction", "both", "shadow volumes" };

// Names below the one glGen* hands out next that still name an object.
template <typename Gen, typename Is, typename Del>
int LiveNames(Gen gen, Is is, Del del)
{
  GLuint next = 0;
  gen(1, &next);
  int live = 0;
  for (GLuint name = 1; name < next; ++name)
  {
    live += is(name) == GL_TRUE;
  }
  del(1, &next);
  return live;
}

// Buffers, textures, framebuffers, vertex arrays, programs and shaders alive
// in the window's context.
using GLObjects = std::array<int, 6>;
GLObjects LiveObjects(vtkRenderWindow* window)
{
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  gl->MakeCurrent();
  GLObjects live = { LiveNames(glGenBuffers, glIsBuffer, glDeleteBuffers),
    LiveNames(glGenTextures, glIsTexture, glDeleteTextures),
    LiveNames(glGenFramebuffers, glIsFramebuffer, glDeleteFramebuffers),
    LiveNames(glGenVertexArrays, glIsVertexArray, glDeleteVertexArrays), 0, 0 };
  for (GLuint name = 1; name < 4096; ++name) // programs and shaders share one namespace
  {
    live[4] += glIsProgram(name) == GL_TRUE;
    live[5] += glIsShader(name) == GL_TRUE;
  }
  return live;
}

std::string Describe(const GLObjects& c)
{
  return std::to_string(c[0]) + " buffers, " + std::to_string(c[1]) + " textures, " +
    std::to_string(c[2]) + " framebuffers, " + std::to_string(c[3]) + " vertex arrays, " +
    std::to_string(c[4]) + " programs, " + std::to_string(c[5]) + " shaders";
}

// What must be gone once a scene is dropped.
struct Watch
{
  std::vector<vtkWeakPointer<vtkObject>> Objects;
  void Add(vtkObject* o) { this->Objects.emplace_back(o); }
  int Alive() const
  {
    int alive = 0;
    for (const auto& o : this->Objects)
    {
      alive += o.GetPointer() != nullptr;
    }
    return alive;
  }
};

// 1 (and the first time, a message) when some of the scene's objects are alive.
int Outlived(const Watch& watch, int i, const char* how)
{
  static int reported = 0;
  const int alive = watch.Alive();
  if (alive && !reported++)
  {
    std::printf("scene %d (%s)%s: %d of its objects outlive it (a reference cycle)  <-- FAIL\n", i,
      KindNames[i % Kinds], how, alive);
  }
  return alive ? 1 : 0;
}

vtkActor* AddActor(vtkRenderer* renderer, vtkAlgorithm* source, Watch& watch)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  watch.Add(actor);
  watch.Add(mapper);
  return actor;
}

// A small scene of the kind's passes: a closed sphere (caster, glass) over a
// ground plane, lit by a directional scene light.
vtkSmartPointer<vtkRenderer> MakeScene(int kind, Watch& watch)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  watch.Add(renderer);
  vtkNew<vtkPlaneSource> ground;
  ground->SetOrigin(-2, -2, 0);
  ground->SetPoint1(2, -2, 0);
  ground->SetPoint2(-2, 2, 0);
  vtkNew<vtkInformation> receives, both;
  receives->Set(vtkSlicemapShadowVolumePass::RECEIVER(), 1);
  both->Set(vtkSlicemapShadowVolumePass::RECEIVER(), 1);
  both->Set(vtkSlicemapShadowVolumePass::CASTER(), 1);
  AddActor(renderer, ground, watch)->SetPropertyKeys(receives);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0, 0, 1);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(8);
  vtkActor* glass = AddActor(renderer, sphere, watch);
  glass->SetPropertyKeys(both);
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPosition(1, 0.5, 3);
  sun->SetFocalPoint(0, 0, 0);
  renderer->AddLight(sun);
  watch.Add(sun);
  vtkNew<vtkSlicemapRefractionPass> refraction;
  refraction->AddActor(glass);
  refraction->SetNumberOfSlices(64);
  vtkNew<vtkSlicemapTransmittancePass> shadows;
  shadows->SetResolution(64);
  shadows->SetNumberOfSlices(64);
  if (kind == 2)
  {
    shadows->SetDelegatePass(refraction);
  }
  vtkNew<vtkSlicemapShadowVolumePass> volumes;
  volumes->SetReceiverResolution(32);
  vtkRenderPass* passes[Kinds] = { shadows, refraction, shadows, volumes };
  renderer->SetPass(passes[kind]);
  watch.Add(refraction);
  watch.Add(shadows);
  watch.Add(volumes);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(1, -5, 4);
  camera->SetFocalPoint(0, 0, 0.5);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();
  return renderer;
}

// Whether the scene rendered with its passes' effects.
bool Rendered(vtkRenderer* renderer, int kind)
{
  if (auto* volumes = vtkSlicemapShadowVolumePass::SafeDownCast(renderer->GetPass()))
  {
    return kind == 3 && volumes->GetNumberOfCasters() == 1 &&
      volumes->GetNumberOfShadowVolumeTriangles() > 0;
  }
  auto* shadows = vtkSlicemapTransmittancePass::SafeDownCast(renderer->GetPass());
  auto* refraction = vtkSlicemapRefractionPass::SafeDownCast(
    shadows ? shadows->GetDelegatePass() : renderer->GetPass());
  return (kind == 1 || (shadows && shadows->GetNumberOfShadowingLights() == 1)) &&
    (kind == 0 || (refraction && refraction->GetNumberOfRefractiveTriangles() > 0));
}

// One scene in `window`, rendered, its renderer removed (every other time
// its pass dropped first) and dropped; false after printing why it failed.
bool SceneInWindow(vtkRenderWindow* window, int i, Watch& watch)
{
  const int kind = i % Kinds;
  vtkSmartPointer<vtkRenderer> renderer = MakeScene(kind, watch);
  window->AddRenderer(renderer);
  window->Render();
  const bool ok = Rendered(renderer, kind);
  if (i % 2)
  {
    renderer->SetPass(nullptr); // the pass deleted while its window lives
  }
  window->RemoveRenderer(renderer);
  if (!ok)
  {
    std::printf("scene %d (%s) rendered without its effects  <-- FAIL\n", i, KindNames[kind]);
  }
  return ok;
}

// Scenes in one window: live GL objects and resident memory flat.
int SharedWindow()
{
  vtkSmartPointer<vtkRenderWindow> window = SlicemapRenderTest::MakeWindow(48, 36);
  if (!window)
  {
    return 1;
  }
  int failures = 0;
  GLObjects warm{}, end{};
  double warmMiB = 0, endMiB = 0;
  for (int i = 0; i < Iterations; ++i)
  {
    Watch watch;
    failures += !SceneInWindow(window, i, watch);
    failures += Outlived(watch, i, "");
    if (i == 2 * Kinds - 1) // each kind seen, both ways of dropping
    {
      warm = LiveObjects(window);
      warmMiB = ResidentMiB();
    }
  }
  end = LiveObjects(window);
  endMiB = ResidentMiB();
  std::printf("%d scenes in one window: resident %.1f MiB after %d, %.1f MiB at the end "
              "(growth %.2f MiB%s)\n  GL objects after %d: %s\n  GL objects at the end: %s\n",
    Iterations, warmMiB, 2 * Kinds, endMiB, endMiB - warmMiB, ResidentNote, 2 * Kinds,
    Describe(warm).c_str(), Describe(end).c_str());
  if (end != warm)
  {
    std::printf("live GL objects grew  <-- FAIL\n");
    ++failures;
  }
  if (CheckResident && endMiB - warmMiB > 2.0)
  {
    std::printf("resident memory grew  <-- FAIL\n");
    ++failures;
  }
  return failures;
}

// Scenes with a window each, dropped by their last reference: nothing
// outlives them and resident memory stays flat.
int OwnWindows()
{
  int failures = 0;
  double warmMiB = 0;
  for (int i = 0; i < Iterations; ++i)
  {
    Watch watch;
    {
      vtkSmartPointer<vtkRenderWindow> window = SlicemapRenderTest::MakeWindow(48, 36);
      if (!window)
      {
        return 1;
      }
      watch.Add(window);
      const int kind = i % Kinds;
      vtkSmartPointer<vtkRenderer> renderer = MakeScene(kind, watch);
      window->AddRenderer(renderer);
      window->Render();
      if (!Rendered(renderer, kind))
      {
        std::printf("scene %d (%s) rendered without its effects  <-- FAIL\n", i, KindNames[kind]);
        ++failures;
      }
    }
    failures += Outlived(watch, i, " with its window");
    if (i == 2 * Kinds - 1)
    {
      warmMiB = ResidentMiB();
    }
  }
  const double endMiB = ResidentMiB();
  std::printf("%d scenes with a window each: resident %.1f MiB after %d, %.1f MiB at the end "
              "(growth %.2f MiB%s)\n",
    Iterations, warmMiB, 2 * Kinds, endMiB, endMiB - warmMiB, ResidentNote);
  if (CheckResident && endMiB - warmMiB > 4.0)
  {
    std::printf("resident memory grew  <-- FAIL\n");
    ++failures;
  }
  return failures;
}
}

int TestSlicemapRenderPassResources(int, char*[])
{
  const int failures = SharedWindow() + OwnWindows();
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
