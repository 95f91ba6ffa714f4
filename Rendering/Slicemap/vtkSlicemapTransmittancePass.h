// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapTransmittancePass
 * @brief   Transmittance shadows: lights attenuated by the number of blockers
 *          a slicemap built from each light counts between it and a fragment.
 *
 * Each frame (when the scene or a light changed) the pass rasterizes the
 * scene's actors into a slicemap seen from each shadowing light, with the GPU
 * core's shaders (vtkSlicemapGPUVoxelizer::GetFragmentShaderSource()):
 * orthographic for directional lights, perspective for positional and spot
 * lights, the map fitted to the casters' bounds. The slicemaps stay on the GPU
 * as integer 2D-array textures (128 slices a layer). The delegate pass then
 * renders the scene; the pass substitutes code into VTK's own polydata
 * shaders (at //%VTK::Light::Dec and //%VTK::Light::Impl, as vtkShadowMapPass
 * does), so every ordinary actor receives the shadows. Per fragment and light
 * it finds the fragment's column and slice in the light's slicemap and counts
 * the set bits before it (minus Bias slices, against self-shadowing):
 *
 *  - OPACITY mode (surface slicemap, OR): every crossing is a blocker. Actors
 *    are grouped by opacity (up to 4 groups, each its own slicemap); a light
 *    reaching a fragment through n_g blockers of group g is scaled by
 *    prod_g (1 - opacity_g)^n_g. Opaque actors (opacity 1) block fully.
 *    SetBlockerOpacity() overrides the actors' opacities with one value.
 *  - EXTINCTION mode (solid slicemap, XOR; casters must be watertight): the
 *    light is scaled by exp(-ExtinctionCoefficient * L), L the length of the
 *    ray inside the casters (filled slices times their length).
 *
 * FilterRadius r > 0 averages the transmittance over a box of 2r - 1 columns
 * a side centered on the fragment, the end columns weighted by the
 * fragment's position (r = 1: bilinear between the 4 nearest columns). ComputeBlockerCounts()
 * evaluates the shader's own count for given points, for tests against exact ray casting.
 *
 * Usage: renderer->SetPass(pass); the default delegate is a
 * vtkRenderStepsPass, so the renderer draws as usual otherwise. Lights:
 * every switched-on scene or camera light casts (headlights do not), up to 4,
 * or only those carrying SHADOWING_LIGHT() when one does. Casters: see
 * CASTER() and the warning below.
 *
 * Ownership: the renderer owns its pass and the render window its
 * renderers, and VTK's mappers keep the vtkOpenGLRenderPass that last drew
 * them, so the pass holds the window it renders into weakly and no renderer,
 * actor or mapper. It owns its delegate, the shadowing lights of the last
 * Render() and its GL objects (the casters' triangles, one slicemap a light
 * and opacity group) in that window's context. They are released when the
 * pass is deleted or renders into another window, and when the window
 * releases its graphics resources (the renderer removed from it, Finalize());
 * a window destroyed first takes them with its context. Dropping the window,
 * renderer and actors thus frees the whole scene.
 *
 * @warning A delegate pass must not own the renderer, window or actors this
 * pass renders either (VTK's passes do not; a vtkSlicemapRefractionPass
 * refers to its actors weakly), or it closes a reference cycle.
 *
 * @warning Casters are the visible vtkActors with a vtkPolyDataMapper whose
 * input is vtkPolyData (polygons are fan-triangulated, so keep them convex;
 * strips are split; lines are ribbons of LineWidth, none by default). A
 * positional light must see all casters within a cone
 * narrower than 2 x 80 degrees (a spot light's cone bounds the map): a light
 * among its casters is skipped with a warning. Triangles behind a positional
 * light's plane do not cast. Needs OpenGL 3.3.
 *
 * @sa vtkShadowMapPass vtkSlicemapGPUVoxelizer
 */
#ifndef vtkSlicemapTransmittancePass_h
#define vtkSlicemapTransmittancePass_h

#include "vtkOpenGLRenderPass.h"
#include "vtkRenderingSlicemapModule.h" // for export macro

#include <memory> // for unique_ptr

class vtkInformationIntegerKey;
class vtkIntArray;
class vtkLight;
class vtkMatrix4x4;
class vtkPoints;
class vtkRenderWindow;

class VTKRENDERINGSLICEMAP_EXPORT vtkSlicemapTransmittancePass : public vtkOpenGLRenderPass
{
public:
  static vtkSlicemapTransmittancePass* New();
  vtkTypeMacro(vtkSlicemapTransmittancePass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum AttenuationModes
  {
    OPACITY = 0,
    EXTINCTION = 1
  };

  /// Most lights that cast transmittance shadows; further lights do not.
  static constexpr int MaximumNumberOfShadowingLights = 4;
  /// Most opacity groups (one slicemap each) in OPACITY mode.
  static constexpr int MaximumNumberOfOpacityGroups = 4;

  /**
   * A prop key (vtkProp::SetPropertyKeys): when some actor carries it, only
   * the actors that do cast (a scene whose other actors are annotations, as
   * ParaView's render view's are); without any, every caster does. The value
   * is not read.
   */
  static vtkInformationIntegerKey* CASTER();
  /**
   * A light key (vtkLight::GetInformation()): when some switched-on light
   * carries it, only the lights that do cast (a headlight too), up to
   * MaximumNumberOfShadowingLights; vtkSlicemapShadowVolumePass takes the
   * first such directional light. The value is not read.
   */
  static vtkInformationIntegerKey* SHADOWING_LIGHT();

  ///@{
  /**
   * The pass that renders the scene with the shadows (default: a
   * vtkRenderStepsPass, which draws as the renderer would).
   */
  virtual void SetDelegatePass(vtkRenderPass* delegatePass);
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  ///@}

  ///@{
  /**
   * Width and height of each light's slicemap in columns (default 1024).
   */
  vtkSetClampMacro(Resolution, int, 16, 8192);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Slices along each light's rays between the casters' nearest and farthest
   * points (default 256, 1 to 16384). The slicemaps are baked 1024 slices a
   * pass (the core's multi-pass), up to 128 x GL_MAX_ARRAY_TEXTURE_LAYERS
   * slices (a Render() beyond the context's layers fails with an error
   * naming the limit). Each map takes 16 x Resolution^2 x ceil(slices / 128)
   * bytes (128 MiB at 1024^2 x 1024, for each light and opacity group), and
   * each shaded fragment reads up to ceil(slices / 128) texels of every map
   * for every filtered column, so the cost grows with the slices.
   */
  vtkSetClampMacro(NumberOfSlices, int, 1, 16384);
  vtkGetMacro(NumberOfSlices, int);
  ///@}

  ///@{
  /**
   * OPACITY (default): each crossing attenuates by its actor's opacity.
   * EXTINCTION: Beer-Lambert along the ray's length inside the casters.
   */
  vtkSetClampMacro(AttenuationMode, int, OPACITY, EXTINCTION);
  vtkGetMacro(AttenuationMode, int);
  void SetAttenuationModeToOpacity() { this->SetAttenuationMode(OPACITY); }
  void SetAttenuationModeToExtinction() { this->SetAttenuationMode(EXTINCTION); }
  ///@}

  ///@{
  /**
   * Opacity of every blocker in OPACITY mode; negative (default -1): each
   * actor's own opacity.
   */
  vtkSetClampMacro(BlockerOpacity, double, -1.0, 1.0);
  vtkGetMacro(BlockerOpacity, double);
  ///@}

  ///@{
  /**
   * Extinction coefficient (per world unit) of EXTINCTION mode (default 1).
   */
  vtkSetClampMacro(ExtinctionCoefficient, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ExtinctionCoefficient, double);
  ///@}

  ///@{
  /**
   * Slices before its own that a fragment ignores, so that a surface does
   * not shadow itself (default 1.5), in slices of the casters' whole depth
   * range (with AdaptiveSlices too).
   */
  vtkSetClampMacro(Bias, double, 0.0, 1024.0);
  vtkGetMacro(Bias, double);
  ///@}

  ///@{
  /**
   * Per-texel slice fitting (default off): each column of a light's map
   * spreads its NumberOfSlices slices between its own nearest and farthest
   * caster crossing (the GPU core's near/far range pass, as
   * vtkSlicemapGPUVoxelizer's adaptive grid, kept on the GPU: one more
   * Resolution^2 RG32F texture and range pass a light) instead of the
   * casters' whole depth range, so that close blockers fall in separate
   * slices. Bias stays in slices of the whole range (the same distance to the
   * fragment either way). docs/benchmark-shadows.md measures its accuracy
   * and cost.
   */
  vtkSetMacro(AdaptiveSlices, bool);
  vtkGetMacro(AdaptiveSlices, bool);
  vtkBooleanMacro(AdaptiveSlices, bool);
  ///@}

  ///@{
  /**
   * Width in world units of the ribbons the actors' lines (vtkPolyData
   * lines and polylines: strands of hair, grass) cast as (default 0: lines
   * cast no shadow). Each line becomes a ribbon of this width facing the
   * light it is baked for: at each line point p, the vertices p -/+ width / 2
   * * s, s the unit normal of the plane through the line's tangent there
   * (p[i+1] - p[i-1], one-sided at the ends) and the direction to the light;
   * two triangles a segment, blocking as the actor's other cells do. Lines
   * receive the shadows as every rendered primitive does.
   */
  vtkSetClampMacro(LineWidth, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(LineWidth, double);
  ///@}

  ///@{
  /**
   * Filter the transmittance over a box of 2r - 1 columns a side around the
   * fragment, bilinearly placed (default 1: bilinear; 0: nearest column).
   */
  vtkSetClampMacro(FilterRadius, int, 0, 3);
  vtkGetMacro(FilterRadius, int);
  ///@}

  ///@{
  /**
   * Wait for the GPU after building the slicemaps and after rendering so
   * that GetBakeSeconds() and GetShadeSeconds() are the stages' real times
   * (default off: the frame is not stalled).
   */
  vtkSetMacro(SynchronizeTimings, bool);
  vtkGetMacro(SynchronizeTimings, bool);
  vtkBooleanMacro(SynchronizeTimings, bool);
  ///@}

  ///@{
  /**
   * Seconds of the last Render(): gathering and uploading the casters (only
   * when they changed), building the slicemaps, rendering the delegate.
   */
  vtkGetMacro(UploadSeconds, double);
  vtkGetMacro(BakeSeconds, double);
  vtkGetMacro(ShadeSeconds, double);
  ///@}

  /// Triangles in the casters' slicemaps after the last Render().
  vtkGetMacro(NumberOfCasterTriangles, vtkIdType);

  /// Lights with a slicemap after the last Render().
  int GetNumberOfShadowingLights();

  /// The light of slicemap `index` (nullptr if none).
  vtkLight* GetShadowingLight(int index);

  /**
   * The projective map of slicemap `index` from world coordinates to its
   * column space: x, y in [0, Resolution) are column coordinates (column
   * (u, v) is centered at (u + 0.5, v + 0.5)), z in [0, NumberOfSlices) the
   * slice coordinate (slice k covers [k, k + 1)), after division by w.
   * Returns false when there is no such slicemap.
   */
  bool GetWorldToColumnMatrix(int index, vtkMatrix4x4* matrix);

  /// Opacity groups (slicemaps a light) after the last Render(), and their opacities.
  int GetNumberOfOpacityGroups();
  double GetOpacityGroupOpacity(int group);

  /**
   * For each world point, the number of blockers the shading counts between
   * light `index` and the point (set bits, summed over the opacity groups,
   * in the slices before floor(z - Bias) of the point's column, or with
   * AdaptiveSlices before the column's own slice of z - Bias), evaluated
   * on the GPU by the same GLSL function the shading uses. Points outside the
   * map get -1. Needs a Render() with this pass first. Returns false (with
   * an error) when there is no such slicemap or GL fails.
   */
  bool ComputeBlockerCounts(
    vtkRenderWindow* window, int index, vtkPoints* points, vtkIntArray* counts);

  // vtkRenderPass / vtkOpenGLRenderPass virtuals
  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;
  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;
  vtkMTimeType GetShaderStageMTime() override;

protected:
  vtkSlicemapTransmittancePass();
  ~vtkSlicemapTransmittancePass() override;

  vtkRenderPass* DelegatePass = nullptr;
  int Resolution = 1024;
  int NumberOfSlices = 256;
  int AttenuationMode = OPACITY;
  double BlockerOpacity = -1.0;
  double ExtinctionCoefficient = 1.0;
  double Bias = 1.5;
  double LineWidth = 0.0;
  bool AdaptiveSlices = false;
  int FilterRadius = 1;
  bool SynchronizeTimings = false;
  double UploadSeconds = 0;
  double BakeSeconds = 0;
  double ShadeSeconds = 0;
  vtkIdType NumberOfCasterTriangles = 0;

private:
  vtkSlicemapTransmittancePass(const vtkSlicemapTransmittancePass&) = delete;
  void operator=(const vtkSlicemapTransmittancePass&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
