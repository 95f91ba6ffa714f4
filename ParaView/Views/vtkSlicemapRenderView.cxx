// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapRenderView.h"

#include "vtkActor.h"
#include "vtkCleanPolyData.h"
#include "vtkCompositeDataGeometryFilter.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositeRepresentation.h"
#include "vtkFeatureEdges.h"
#include "vtkGeometryRepresentation.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkMapper.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVDefaultPass.h"
#include "vtkPVLODActor.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{
// vtkLightKit keeps its lights protected; a pointer to member named through
// a subclass reaches them on any light kit (no object of the subclass made).
struct LightKitLights : vtkLightKit
{
  static std::vector<vtkLight*> Of(vtkLightKit* kit)
  {
    return { kit->*(&LightKitLights::KeyLight), kit->*(&LightKitLights::FillLight),
      kit->*(&LightKitLights::BackLight0), kit->*(&LightKitLights::BackLight1),
      kit->*(&LightKitLights::HeadLight) };
  }
};

// What a representation's surface actor draws, as far as the effects care.
struct Shape
{
  vtkIdType Points = 0;
  vtkIdType Polygons = 0; // polygons and strips
  vtkIdType Lines = 0;
  bool Closed = false; // no boundary or non-manifold edge, the blocks merged
};

Shape MeasureShape(vtkDataObject* input)
{
  Shape shape;
  vtkSmartPointer<vtkPolyData> merged = vtkPolyData::SafeDownCast(input);
  if (vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkNew<vtkCompositeDataGeometryFilter> leaves;
    leaves->SetInputData(input);
    leaves->Update();
    merged = leaves->GetOutput();
  }
  if (!merged)
  {
    return shape;
  }
  shape.Points = merged->GetNumberOfPoints();
  shape.Polygons = merged->GetNumberOfPolys() + merged->GetNumberOfStrips();
  shape.Lines = merged->GetNumberOfLines();
  if (shape.Polygons > 0)
  {
    vtkNew<vtkCleanPolyData> weld; // blocks (and duplicate points) meet at shared points
    weld->SetInputData(merged);
    vtkNew<vtkFeatureEdges> edges;
    edges->SetInputConnection(weld->GetOutputPort());
    edges->BoundaryEdgesOn();
    edges->NonManifoldEdgesOn();
    edges->FeatureEdgesOff();
    edges->ManifoldEdgesOff();
    edges->Update();
    shape.Closed = edges->GetOutput()->GetNumberOfLines() == 0;
  }
  return shape;
}

bool Listed(
  const std::vector<vtkWeakPointer<vtkDataRepresentation>>& list, vtkDataRepresentation* r)
{
  return std::find(list.begin(), list.end(), r) != list.end();
}

// Mark an actor's property keys or a light's information with `key` (the
// value is not read), making the information object if there is none.
void Mark(vtkActor* actor, vtkInformationIntegerKey* key)
{
  if (!actor->GetPropertyKeys())
  {
    vtkNew<vtkInformation> keys;
    actor->SetPropertyKeys(keys);
  }
  actor->GetPropertyKeys()->Set(key, 1);
}

void Mark(vtkLight* light, vtkInformationIntegerKey* key)
{
  if (!light->GetInformation())
  {
    vtkNew<vtkInformation> info;
    light->SetInformation(info);
  }
  light->GetInformation()->Set(key, 1);
}
}

struct vtkSlicemapRenderView::Internals
{
  // One visible representation's surface actor, and what it draws.
  struct Display
  {
    vtkDataRepresentation* Representation;
    vtkActor* Actor;
    Shape Drawn;
  };

  std::vector<vtkWeakPointer<vtkDataRepresentation>> Casters, Refractive;
  std::vector<vtkWeakPointer<vtkActor>> MarkedActors;
  std::vector<vtkWeakPointer<vtkLight>> MarkedLights;
  std::map<vtkActor*, std::pair<vtkMTimeType, Shape>> Shapes; // by input time
  std::set<std::pair<vtkDataRepresentation*, std::string>> Warned;
  vtkNew<vtkPVDefaultPass> Default;

  // The actors and lights that take part in one render.
  struct Roles
  {
    std::vector<vtkActor*> Casters, Receivers, Glass;
    std::vector<vtkLight*> Lights;
  };
  vtkRenderPass* Shadows = nullptr; // the last render's shadow pass, if any
  bool DataHere = true;             // serial, rendering where the data is

  std::vector<Display> Displays(vtkSlicemapRenderView* view);
  void Choose(vtkSlicemapRenderView* view, Roles& roles);
  void ChooseGlass(
    vtkSlicemapRenderView* view, const Display& d, bool polygons, bool opaque, Roles& roles);
  void ChooseCaster(
    vtkSlicemapRenderView* view, const Display& d, bool surface, bool opaque, Roles& roles);
  void ChooseLights(vtkSlicemapRenderView* view, Roles& roles);
  void MarkShadows(bool volumes, const Roles& roles);
  Shape ShapeOf(vtkActor* actor);
  bool WarnOnce(vtkSlicemapRenderView* view, vtkDataRepresentation* r, const std::string& why);
  void Unmark();
};

// The visible displays (ParaView's vtkCompositeRepresentation: Surface,
// Points, Volume, ... as the active one) and their surface actor, if their
// active representation is a geometry one. The view holds their parts too
// (the active one, the selection's), which are not displays of their own.
std::vector<vtkSlicemapRenderView::Internals::Display> vtkSlicemapRenderView::Internals::Displays(
  vtkSlicemapRenderView* view)
{
  std::vector<Display> displays;
  for (int i = 0; i < view->GetNumberOfRepresentations(); ++i)
  {
    auto* display = vtkCompositeRepresentation::SafeDownCast(view->GetRepresentation(i));
    if (!display || !display->GetVisibility())
    {
      continue;
    }
    auto* geometry = vtkGeometryRepresentation::SafeDownCast(display->GetActiveRepresentation());
    vtkActor* actor = geometry ? geometry->GetActor() : nullptr;
    actor = actor && actor->GetVisibility() ? actor : nullptr;
    displays.push_back({ display, actor, actor ? this->ShapeOf(actor) : Shape() });
  }
  // the shapes of actors no longer shown go (a new actor may take a freed address)
  for (auto it = this->Shapes.begin(); it != this->Shapes.end();)
  {
    const bool shown = std::any_of(
      displays.begin(), displays.end(), [&](const Display& d) { return d.Actor == it->first; });
    it = shown ? std::next(it) : this->Shapes.erase(it);
  }
  return displays;
}

Shape vtkSlicemapRenderView::Internals::ShapeOf(vtkActor* actor)
{
  vtkMapper* mapper = actor->GetMapper();
  vtkDataObject* input = mapper ? mapper->GetInputDataObject(0, 0) : nullptr;
  if (!input)
  {
    return Shape();
  }
  auto& cached = this->Shapes[actor];
  if (cached.first != input->GetMTime())
  {
    cached = { input->GetMTime(), MeasureShape(input) };
  }
  return cached.second;
}

bool vtkSlicemapRenderView::Internals::WarnOnce(
  vtkSlicemapRenderView* view, vtkDataRepresentation* r, const std::string& why)
{
  if (this->Warned.insert({ r, why }).second)
  {
    vtkWarningWithObjectMacro(view, << "A representation (" << r->GetClassName() << ") " << why);
  }
  return false;
}

void vtkSlicemapRenderView::Internals::Unmark()
{
  for (vtkActor* actor : this->MarkedActors)
  {
    if (actor && actor->GetPropertyKeys())
    {
      vtkInformation* keys = actor->GetPropertyKeys();
      keys->Remove(vtkSlicemapTransmittancePass::CASTER());
      keys->Remove(vtkSlicemapShadowVolumePass::CASTER());
      keys->Remove(vtkSlicemapShadowVolumePass::RECEIVER());
    }
  }
  for (vtkLight* light : this->MarkedLights)
  {
    if (light && light->GetInformation())
    {
      light->GetInformation()->Remove(vtkSlicemapTransmittancePass::SHADOWING_LIGHT());
    }
  }
  this->MarkedActors.clear();
  this->MarkedLights.clear();
}

vtkStandardNewMacro(vtkSlicemapRenderView);

vtkSlicemapRenderView::vtkSlicemapRenderView()
  : Transmittance(vtkSlicemapTransmittancePass::New())
  , ShadowVolumes(vtkSlicemapShadowVolumePass::New())
  , Refractor(vtkSlicemapRefractionPass::New())
  , Internal(new Internals)
{
  this->Transmittance->SetDelegatePass(this->Internal->Default);
  this->ShadowVolumes->SetDelegatePass(this->Internal->Default);
}

vtkSlicemapRenderView::~vtkSlicemapRenderView()
{
  this->Internal->Unmark();
  this->SynchronizedRenderers->SetRenderPass(nullptr);
  this->Transmittance->Delete();
  this->ShadowVolumes->Delete();
  this->Refractor->Delete();
}

void vtkSlicemapRenderView::AddShadowCaster(vtkDataRepresentation* representation)
{
  this->Internal->Casters.emplace_back(representation);
  this->Modified();
}

void vtkSlicemapRenderView::RemoveAllShadowCasters()
{
  this->Internal->Casters.clear();
  this->Modified();
}

void vtkSlicemapRenderView::AddRefractiveRepresentation(vtkDataRepresentation* representation)
{
  this->Internal->Refractive.emplace_back(representation);
  this->Modified();
}

void vtkSlicemapRenderView::RemoveAllRefractiveRepresentations()
{
  this->Internal->Refractive.clear();
  this->Modified();
}

// Which displays cast, receive (shadow volumes) and refract.
void vtkSlicemapRenderView::Internals::Choose(vtkSlicemapRenderView* view, Roles& roles)
{
  for (const Display& d : this->Displays(view))
  {
    const bool surface = d.Actor && d.Actor->GetProperty()->GetRepresentation() == VTK_SURFACE;
    const bool opaque = d.Actor && d.Actor->GetProperty()->GetOpacity() >= 1.0;
    if (view->Refraction)
    {
      this->ChooseGlass(view, d, surface && d.Drawn.Polygons > 0, opaque, roles);
    }
    if (view->ShadowMode == SHADOW_VOLUMES && surface && d.Drawn.Polygons > 0 && opaque)
    {
      roles.Receivers.push_back(d.Actor);
    }
    if (view->ShadowMode != NO_SHADOWS &&
      (this->Casters.empty() || Listed(this->Casters, d.Representation)))
    {
      this->ChooseCaster(view, d, surface, opaque, roles);
    }
  }
}

// A display refracts if listed, or if none are and it is translucent.
void vtkSlicemapRenderView::Internals::ChooseGlass(
  vtkSlicemapRenderView* view, const Display& d, bool polygons, bool opaque, Roles& roles)
{
  if (!(this->Refractive.empty() ? polygons && !opaque
                                 : Listed(this->Refractive, d.Representation)))
  {
    return;
  }
  if (polygons && d.Drawn.Closed)
  {
    roles.Glass.push_back(d.Actor);
  }
  else
  {
    this->WarnOnce(view, d.Representation,
      polygons ? "is not closed: it does not refract"
               : "is no surface display of polygons: it does not refract");
  }
}

// A display that may cast: whether it can.
void vtkSlicemapRenderView::Internals::ChooseCaster(
  vtkSlicemapRenderView* view, const Display& d, bool surface, bool opaque, Roles& roles)
{
  const bool volumes = view->ShadowMode == SHADOW_VOLUMES;
  const bool lines = !volumes && view->Transmittance->GetLineWidth() > 0 && d.Drawn.Lines > 0;
  if (d.Actor && d.Drawn.Points == 0)
  {
    // an empty piece is what a rank of a parallel run, or a client whose
    // server renders, often holds
    if (this->DataHere || !this->Casters.empty())
    {
      this->WarnOnce(view, d.Representation, "has no data: it casts no shadow");
    }
  }
  else if (surface && d.Drawn.Polygons == 0 && d.Drawn.Lines > 0 && !lines)
  {
    this->WarnOnce(view, d.Representation,
      volumes ? "draws lines only: it casts no shadow volume"
              : "draws lines only: it casts no shadow unless ShadowLineWidth > 0");
  }
  else if (!surface || (d.Drawn.Polygons == 0 && !lines))
  {
    this->WarnOnce(view, d.Representation,
      "is no surface display of polygons (points, wireframe, a volume): it casts no shadow");
  }
  else if (!volumes || (d.Drawn.Closed && opaque))
  {
    roles.Casters.push_back(d.Actor);
  }
  else if (!this->Casters.empty())
  {
    this->WarnOnce(
      view, d.Representation, "is not a closed opaque surface: it casts no shadow volume");
  }
}

// The switched-on lights ShadowLight chooses.
void vtkSlicemapRenderView::Internals::ChooseLights(vtkSlicemapRenderView* view, Roles& roles)
{
  const std::vector<vtkLight*> kit =
    view->UseLightKit ? LightKitLights::Of(view->LightKit) : std::vector<vtkLight*>();
  vtkLightCollection* all = view->GetRenderer()->GetLights();
  vtkCollectionSimpleIterator it;
  all->InitTraversal(it);
  while (vtkLight* light = all->GetNextLight(it))
  {
    const bool ofKit = std::find(kit.begin(), kit.end(), light) != kit.end();
    const bool chosen = view->ShadowLight == KEY_LIGHT ? !kit.empty() && light == kit[0]
      : view->ShadowLight == ADDITIONAL_LIGHTS         ? !ofKit
                                                       : !light->LightTypeIsHeadlight();
    if (chosen && light->GetSwitch())
    {
      roles.Lights.push_back(light);
    }
  }
}

// Mark the casters, receivers and lights with the shadow pass's keys.
void vtkSlicemapRenderView::Internals::MarkShadows(bool volumes, const Roles& roles)
{
  for (vtkActor* actor : roles.Casters)
  {
    Mark(actor,
      volumes ? vtkSlicemapShadowVolumePass::CASTER() : vtkSlicemapTransmittancePass::CASTER());
    this->MarkedActors.emplace_back(actor);
  }
  for (vtkActor* actor : volumes ? roles.Receivers : std::vector<vtkActor*>())
  {
    Mark(actor, vtkSlicemapShadowVolumePass::RECEIVER());
    this->MarkedActors.emplace_back(actor);
  }
  for (vtkLight* light : roles.Lights)
  {
    Mark(light, vtkSlicemapTransmittancePass::SHADOWING_LIGHT());
    this->MarkedLights.emplace_back(light);
  }
}

// After the representations took their data for this render (REQUEST_RENDER),
// before it is drawn: what takes part, and the passes' chain.
void vtkSlicemapRenderView::AboutToRenderOnLocalProcess(bool interactive)
{
  this->Superclass::AboutToRenderOnLocalProcess(interactive);
  Internals& in = *this->Internal;
  in.Unmark();
  vtkMultiProcessController* ranks = vtkMultiProcessController::GetGlobalController();
  in.DataHere = (!ranks || ranks->GetNumberOfProcesses() < 2) &&
    !(interactive ? this->GetUseDistributedRenderingForLODRender()
                  : this->GetUseDistributedRenderingForRender());
  Internals::Roles roles;
  in.Choose(this, roles);
  in.ChooseLights(this, roles);
  const bool volumes = this->ShadowMode == SHADOW_VOLUMES;
  vtkRenderPass* shadows = nullptr;
  if (this->ShadowMode != NO_SHADOWS && !roles.Casters.empty() && !roles.Lights.empty())
  {
    shadows = volumes ? static_cast<vtkRenderPass*>(this->ShadowVolumes) : this->Transmittance;
    in.MarkShadows(volumes, roles);
  }
  vtkRenderPass* head = shadows;
  this->Refractor->RemoveAllActors();
  for (vtkActor* actor : roles.Glass)
  {
    this->Refractor->AddActor(actor);
  }
  if (!roles.Glass.empty())
  {
    this->Refractor->SetDelegatePass(shadows ? shadows : in.Default.Get());
    head = this->Refractor;
  }
  this->SynchronizedRenderers->SetRenderPass(head);
  in.Shadows = shadows;
  this->NumberOfShadowCasters = shadows ? static_cast<int>(roles.Casters.size()) : 0;
  this->NumberOfRefractiveActors = static_cast<int>(roles.Glass.size());
}

int vtkSlicemapRenderView::GetNumberOfShadowingLights()
{
  vtkRenderPass* shadows = this->Internal->Shadows;
  return shadows == this->Transmittance ? this->Transmittance->GetNumberOfShadowingLights()
                                        : (shadows ? 1 : 0);
}

int vtkSlicemapRenderView::GetNumberOfOpacityGroups()
{
  return this->Internal->Shadows == this->Transmittance
    ? this->Transmittance->GetNumberOfOpacityGroups()
    : 0;
}

void vtkSlicemapRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShadowMode: " << this->ShadowMode << "\n";
  os << indent << "ShadowLight: " << this->ShadowLight << "\n";
  os << indent << "Refraction: " << this->Refraction << "\n";
  os << indent << "ShadowCasters listed: " << this->Internal->Casters.size() << "\n";
  os << indent << "RefractiveRepresentations listed: " << this->Internal->Refractive.size() << "\n";
  os << indent << "NumberOfShadowingLights: " << this->GetNumberOfShadowingLights() << "\n";
  os << indent << "NumberOfShadowCasters: " << this->NumberOfShadowCasters << "\n";
  os << indent << "NumberOfRefractiveActors: " << this->NumberOfRefractiveActors << "\n";
}
