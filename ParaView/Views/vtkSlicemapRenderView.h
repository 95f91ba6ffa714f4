// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapRenderView
 * @brief   ParaView's render view with Slicemap's effects: transmittance
 *          shadows, culled and clamped shadow volumes, refraction.
 *
 * "Render View (Slicemap)" in the GUI's view menu, `CreateView("SlicemapRenderView")`
 * in pvpython. Everything ParaView's render view does it does (it is one, as
 * ParaView's panoramic projection and eye-dome lighting views are), with the
 * passes in its geometry stage: ParaView's chain is FXAA -> camera pass ->
 * this view's pass -> vtkPVDefaultPass, the one ParaView renders with
 * otherwise, so depth peeling, annotations and compositing stay ParaView's.
 * The chain is refraction (if on) -> shadows (transmittance or shadow
 * volumes, if on) -> vtkPVDefaultPass, set on the vtkPVSynchronizedRenderer
 * (the place vtkPVRenderView keeps for a geometry pass, IceT's too) before
 * each render. A hardware selector's render (selections, picking) is the
 * plain one.
 *
 * What takes part, decided before each render from the view's
 * representations:
 *  - Shadow casters: the representations in ShadowCasters, or when that list
 *    is empty every visible one. Only a surface display (Surface, Surface
 *    With Edges) of polygons (or of lines with TransmittanceLineWidth > 0)
 *    casts; shadow volumes need closed casters. Another one listed or seen
 *    (points, wireframe, a volume, an empty dataset, an open caster of
 *    shadow volumes) gets a warning once and takes no part. Transmittance
 *    shadows fall on everything drawn; shadow volumes on the opaque surfaces.
 *  - Refraction: the representations in RefractiveRepresentations, or when
 *    that list is empty every visible translucent surface display (opacity
 *    below 1: glass is what the GUI's Opacity makes refract). They must be
 *    closed: one that is not gets a warning once and is drawn as usual.
 *  - Lights (ShadowLight): the light kit's key light (default; when the view
 *    uses no light kit, none), the lights added to the view (AdditionalLights,
 *    "Add Light" in the GUI's Lights panel), or all its lights but the
 *    headlight. Transmittance takes up to 4 of them, shadow volumes the first
 *    directional one.
 * The view marks the casters' actors with vtkSlicemapTransmittancePass::CASTER()
 * or vtkSlicemapShadowVolumePass's keys and the lights with SHADOWING_LIGHT(),
 * and takes the marks off what leaves.
 *
 * In parallel (pvbatch or pvserver on several ranks, IceT compositing) each
 * rank renders its own pieces through the same passes, so its casters are its
 * own pieces: a shadow falls only on the rank that holds its caster, and
 * refraction sees the background of its own rank. A scene whose casters must
 * shadow other ranks' pieces needs them on every rank (a source that does not
 * split, or data replicated by the user); the view does not move data.
 *
 * @sa vtkSlicemapTransmittancePass vtkSlicemapShadowVolumePass
 * vtkSlicemapRefractionPass vtkPVRenderView
 */
#ifndef vtkSlicemapRenderView_h
#define vtkSlicemapRenderView_h

#include "vtkPVRenderView.h"
#include "vtkRemotingSlicemapViewsModule.h" // for export macro
#include "vtkSlicemapRefractionPass.h"      // forwarded setters
#include "vtkSlicemapShadowVolumePass.h"    // forwarded setters
#include "vtkSlicemapTransmittancePass.h"   // forwarded setters

#include <memory> // for unique_ptr

class vtkDataRepresentation;

class VTKREMOTINGSLICEMAPVIEWS_EXPORT vtkSlicemapRenderView : public vtkPVRenderView
{
public:
  static vtkSlicemapRenderView* New();
  vtkTypeMacro(vtkSlicemapRenderView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ShadowModes
  {
    NO_SHADOWS = 0,
    TRANSMITTANCE = 1,
    SHADOW_VOLUMES = 2
  };
  enum ShadowLights
  {
    KEY_LIGHT = 0,
    ADDITIONAL_LIGHTS = 1,
    ALL_LIGHTS = 2
  };

  ///@{
  /// Which shadows (default TRANSMITTANCE) and from which lights (default KEY_LIGHT).
  vtkSetClampMacro(ShadowMode, int, NO_SHADOWS, SHADOW_VOLUMES);
  vtkGetMacro(ShadowMode, int);
  vtkSetClampMacro(ShadowLight, int, KEY_LIGHT, ALL_LIGHTS);
  vtkGetMacro(ShadowLight, int);
  ///@}

  ///@{
  /// Refraction of the refractive representations (default off).
  vtkSetMacro(Refraction, bool);
  vtkGetMacro(Refraction, bool);
  ///@}

  ///@{
  /**
   * The representations that cast shadows (none listed: every visible one)
   * and those that refract (none listed: the translucent ones). The view
   * refers to them weakly (it holds them as its representations already).
   */
  void AddShadowCaster(vtkDataRepresentation* representation);
  void RemoveAllShadowCasters();
  void AddRefractiveRepresentation(vtkDataRepresentation* representation);
  void RemoveAllRefractiveRepresentations();
  ///@}

  ///@{
  /// The passes, for their options and figures.
  vtkSlicemapTransmittancePass* GetTransmittancePass() { return this->Transmittance; }
  vtkSlicemapShadowVolumePass* GetShadowVolumePass() { return this->ShadowVolumes; }
  vtkSlicemapRefractionPass* GetRefractionPass() { return this->Refractor; }
  ///@}

  ///@{
  /// The passes' options, as the view's properties set them.
  void SetTransmittanceResolution(int v) { this->Transmittance->SetResolution(v); }
  void SetTransmittanceSlices(int v) { this->Transmittance->SetNumberOfSlices(v); }
  void SetTransmittanceAttenuationMode(int v) { this->Transmittance->SetAttenuationMode(v); }
  void SetTransmittanceBlockerOpacity(double v) { this->Transmittance->SetBlockerOpacity(v); }
  void SetTransmittanceExtinction(double v) { this->Transmittance->SetExtinctionCoefficient(v); }
  void SetTransmittanceBias(double v) { this->Transmittance->SetBias(v); }
  void SetTransmittanceLineWidth(double v) { this->Transmittance->SetLineWidth(v); }
  void SetTransmittanceFilterRadius(int v) { this->Transmittance->SetFilterRadius(v); }
  void SetTransmittanceAdaptiveSlices(bool v) { this->Transmittance->SetAdaptiveSlices(v); }
  void SetShadowVolumeCulling(bool v) { this->ShadowVolumes->SetCulling(v); }
  void SetShadowVolumeClamping(bool v) { this->ShadowVolumes->SetClamping(v); }
  void SetShadowVolumeResolution(int v) { this->ShadowVolumes->SetReceiverResolution(v); }
  void SetShadowVolumeSlices(int v) { this->ShadowVolumes->SetNumberOfSlices(v); }
  void SetShadowFactor(double v) { this->ShadowVolumes->SetShadowFactor(v); }
  void SetRefractionSlices(int v) { this->Refractor->SetNumberOfSlices(v); }
  void SetIndexOfRefraction(double v) { this->Refractor->SetIndexOfRefraction(v); }
  void SetAbsorption(double r, double g, double b)
  {
    this->Refractor->SetAbsorptionCoefficient(r, g, b);
  }
  void SetRefractionSurfaceColor(double r, double g, double b)
  {
    this->Refractor->SetSurfaceColor(r, g, b);
  }
  ///@}

  ///@{
  /**
   * The last render's figures (this rank's): lights with shadows, casters'
   * opacity groups, shadow casters (representations' actors), refractive actors.
   */
  int GetNumberOfShadowingLights();
  /// Opacity groups of the casters (transmittance: one slicemap a light and group).
  int GetNumberOfOpacityGroups();
  vtkGetMacro(NumberOfShadowCasters, int);
  vtkGetMacro(NumberOfRefractiveActors, int);
  ///@}

protected:
  vtkSlicemapRenderView();
  ~vtkSlicemapRenderView() override;

  void AboutToRenderOnLocalProcess(bool interactive) override;

  int ShadowMode = TRANSMITTANCE;
  int ShadowLight = KEY_LIGHT;
  bool Refraction = false;
  int NumberOfShadowCasters = 0;
  int NumberOfRefractiveActors = 0;
  vtkSlicemapTransmittancePass* Transmittance;
  vtkSlicemapShadowVolumePass* ShadowVolumes;
  vtkSlicemapRefractionPass* Refractor;

private:
  vtkSlicemapRenderView(const vtkSlicemapRenderView&) = delete;
  void operator=(const vtkSlicemapRenderView&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
