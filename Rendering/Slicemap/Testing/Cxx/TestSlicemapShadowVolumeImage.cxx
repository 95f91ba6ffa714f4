// Shadow volumes, culled and clamped with the receivers' slicemap, against
// the same pass without culling and clamping: the two images must be equal
// but for a few pixels on shadow edges (float rounding, see
// CountDifferences), the culled casters exactly those whose shadow misses every
// receiver (two balloons far off the ground, found from the light's
// direction here), and the culled, clamped volumes must rasterize fewer
// fragments. Then the image against its baseline. Scene: 3 x 3 cones
// (casting and receiving) on a ground patch (receiving), four balloons
// (casting only), a directional sun.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkConeSource.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSlicemapOffscreenWindow.h"
#include "vtkSlicemapShadowVolumePass.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <iostream>
#include <string>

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

// The window's pixels, read without rendering again.
vtkSmartPointer<vtkUnsignedCharArray> Pixels(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ShouldRerenderOff();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  vtkSmartPointer<vtkUnsignedCharArray> copy = vtkSmartPointer<vtkUnsignedCharArray>::New();
  copy->DeepCopy(pixels);
  return copy;
}

// Pixels (of width x height RGB images) where `a` and `b` differ, or -1 if
// one of them does not lie on the edge of a's shadow (a pixel of the 3 x 3
// around it shadowed in `a` while another is not: shadowed meaning unlike
// `lit`). There, a volume face passes through the visible surface, and the
// two modes set the same face's plane up from different vertices (the
// clamped end or infinity), so float rounding may put the pixel on either side.
int CountDifferences(vtkUnsignedCharArray* a, vtkUnsignedCharArray* b, vtkUnsignedCharArray* lit,
  int width, int height)
{
  auto differ = [width](vtkUnsignedCharArray* p, vtkUnsignedCharArray* q, int x, int y) {
    const vtkIdType i = 3 * (static_cast<vtkIdType>(y) * width + x);
    return p->GetValue(i) != q->GetValue(i) || p->GetValue(i + 1) != q->GetValue(i + 1) ||
      p->GetValue(i + 2) != q->GetValue(i + 2);
  };
  int count = 0;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      if (!differ(a, b, x, y))
      {
        continue;
      }
      if (x == 0 || y == 0 || x + 1 == width || y + 1 == height)
      {
        return -1; // no 3 x 3 around it to tell an edge
      }
      int inShadow = 0;
      for (int k = 0; k < 9; ++k)
      {
        inShadow += differ(a, lit, x + k % 3 - 1, y + k / 3 - 1) ? 1 : 0;
      }
      if (inShadow == 0 || inShadow == 9)
      {
        return -1;
      }
      ++count;
    }
  }
  return count;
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

int TestSlicemapShadowVolumeImage(int argc, char* argv[])
{
  std::string error;
  vtkSmartPointer<vtkRenderWindow> window = vtkSlicemapOffscreenWindow::Create(error);
  if (!window)
  {
    std::cerr << error << "\n";
    return EXIT_FAILURE;
  }
  window->SetSize(400, 300);
  window->SetMultiSamples(0);

  vtkNew<vtkRenderer> renderer;
  AddScene(renderer);
  vtkNew<vtkSlicemapShadowVolumePass> pass;
  renderer->SetPass(pass);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(1.5, -8, 5.5);
  camera->SetFocalPoint(0, 0, 0.5);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();

  window->Render();
  vtkSmartPointer<vtkUnsignedCharArray> culledClamped = Pixels(window);
  const int expected = ExpectedCulled(Balloons, 4, BalloonRadius);
  const vtkTypeInt64 ccSamples = pass->GetShadowVolumeSamples();
  const vtkTypeInt64 ccFragments = pass->GetShadowVolumeFragments();
  if (pass->GetNumberOfCasters() != 13 || pass->GetNumberOfCulledCasters() != expected ||
    expected != 2)
  {
    std::cerr << "Expected 13 casters, 2 of them culled (independent count: " << expected
              << "), got " << pass->GetNumberOfCasters() << " and "
              << pass->GetNumberOfCulledCasters() << "\n";
    return EXIT_FAILURE;
  }

  pass->CullingOff();
  pass->ClampingOff();
  window->Render();
  vtkSmartPointer<vtkUnsignedCharArray> plain = Pixels(window);
  pass->SetShadowFactor(1.0); // darkens nothing: the unshadowed image
  window->Render();
  vtkSmartPointer<vtkUnsignedCharArray> unshadowed = Pixels(window);
  const int differing = CountDifferences(plain, culledClamped, unshadowed, 400, 300);
  std::cout << "volume samples passed " << ccSamples << " (culled, clamped) vs "
            << pass->GetShadowVolumeSamples() << "; fragment shader invocations " << ccFragments
            << " vs " << pass->GetShadowVolumeFragments() << "; " << differing
            << " pixels differ, all on shadow edges\n";
  if (differing < 0 || differing > 60 || pass->GetNumberOfCulledCasters() != 0)
  {
    std::cerr << "The culled, clamped volumes' image differs from the plain volumes' "
              << (differing < 0 ? "off a shadow's edge" : "in too many pixels") << "\n";
    return EXIT_FAILURE;
  }
  const bool counted = ccFragments >= 0;
  if (counted ? ccFragments >= pass->GetShadowVolumeFragments()
              : ccSamples >= pass->GetShadowVolumeSamples())
  {
    std::cerr << "Culling and clamping did not reduce the volumes' fragments\n";
    return EXIT_FAILURE;
  }

  pass->CullingOn();
  pass->ClampingOn();
  pass->SetShadowFactor(0.4);
  window->Render();
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
