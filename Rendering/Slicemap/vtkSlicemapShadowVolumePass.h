// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapShadowVolumePass
 * @brief   Stencil shadow volumes of closed casters, culled and clamped with a
 *          light-space slicemap of the receivers (CC shadow volumes).
 *
 * The pass draws the scene with its delegate, then the shadows of one
 * directional light (the renderer's first switched-on light that is not
 * positional, among those carrying vtkSlicemapTransmittancePass::SHADOWING_LIGHT()
 * if some do) as stencil shadow volumes, counted **z-pass**: each volume
 * face in front of the visible surface adds 1 (facing the camera) or
 * subtracts 1 (facing away) in the stencil, so a pixel's count is nonzero
 * where its visible point lies inside a shadow volume. Receiver pixels with a
 * nonzero count are multiplied by ShadowFactor. Z-pass needs the camera
 * outside every shadow volume, and the near plane not cutting one: a camera
 * inside a volume shows its shadow inverted. Clamping makes this rarer.
 *
 * Which props take part is read from their property keys (as
 * vtkShadowMapBakerPass once did): casters carry CASTER(), receivers
 * RECEIVER() (a prop may carry both; vtkShadowMapPass makes every opaque
 * prop both). Both must be
 * visible opaque vtkActors with a vtkPolyDataMapper; casters must be closed,
 * consistently oriented surfaces (a caster that is not is skipped with an
 * error naming an open edge).
 *
 * Each caster's volume is its silhouette edges extruded along the light
 * (found on the CPU each frame) and its light-averted triangles as the far
 * cap; z-pass needs no near cap on the caster (the opaque caster hides what
 * lies behind it, and a cap there would z-fight with it). The receivers are
 * voxelized conservatively (with the GPU core, vtkSlicemapGPUVoxelizer) into
 * a slicemap across the light, ReceiverResolution² columns of
 * NumberOfSlices slices over the receivers' light-space bounds, rebuilt when
 * the light or a receiver changes. Per caster (Lloyd et al. 2004, per caster
 * region, with the paper's slicemap for the receiver volume):
 *  - Culling: when no voxel of the columns under the caster's light-space
 *    rectangle lies at or beyond the caster's nearest depth, its shadow falls
 *    on no receiver and it draws no volume.
 *  - Clamping: the volume ends at the depth of the last such voxel (or at the
 *    caster's deepest point if that is farther) and, when the first such
 *    voxel lies beyond the whole caster, starts there instead of at the
 *    caster: the gap between caster and receivers is left out.
 * Without Clamping the volume reaches infinity (and the far cap collapses
 * there), but it is cut across at the same two depths, into pieces: every
 * triangle a clamped volume keeps is then the plain volume's, vertex for
 * vertex, and rasterizes to the same pixels and depths. What differs (the
 * pieces beyond the cuts, the caps) lies a slice or a column away from every
 * receiver point (the voxels are conservative, with that margin), where
 * float rounding decides no depth test, and only receivers are darkened: culling
 * and clamping change the work, not the shadows, and the image is the plain
 * volumes' to the bit (TestSlicemapShadowVolumeImage).
 *
 * The delegate renders into a framebuffer of the pass's own (color and a
 * depth-stencil texture: VTK's window framebuffers may have no stencil),
 * copied onto the renderer's viewport (color and depth) at the end.
 * Receivers are marked in the stencil by rendering them once more (color
 * and depth writes off). The props are taken from the renderer's actors,
 * not the render state's: VTK's frustum culler leaves out casters outside
 * the view, whose shadows may still fall into it.
 *
 * GetShadowVolumeSamples() gives the samples of the last frame's volume
 * faces that passed the depth test (GL_SAMPLES_PASSED: the stencil updates),
 * GetShadowVolumeFragments() the fragment shader invocations of the volumes
 * (GL_ARB_pipeline_statistics_query; -1 without it).
 *
 * Ownership as for vtkSlicemapRefractionPass: the pass owns its delegate and
 * its GL objects, holds its window weakly and no actor.
 *
 * @warning Directional lights only (a positional light casts no shadow here,
 * with a warning). Needs OpenGL 3.3.
 *
 * @sa vtkShadowMapPass vtkShadowMapBakerPass vtkSlicemapGPUVoxelizer
 */
#ifndef vtkSlicemapShadowVolumePass_h
#define vtkSlicemapShadowVolumePass_h

#include "vtkRenderPass.h"
#include "vtkRenderingSlicemapModule.h" // for export macro

#include <memory> // for unique_ptr

class vtkInformationIntegerKey;

class VTKRENDERINGSLICEMAP_EXPORT vtkSlicemapShadowVolumePass : public vtkRenderPass
{
public:
  static vtkSlicemapShadowVolumePass* New();
  vtkTypeMacro(vtkSlicemapShadowVolumePass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Property keys (vtkProp::SetPropertyKeys) of the props that cast shadow
   * volumes and of those that receive shadows; the value is not read.
   */
  static vtkInformationIntegerKey* CASTER();
  static vtkInformationIntegerKey* RECEIVER();
  ///@}

  ///@{
  /**
   * The pass that renders the scene (default: a vtkRenderStepsPass).
   */
  virtual void SetDelegatePass(vtkRenderPass* delegatePass);
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  ///@}

  ///@{
  /**
   * Skip the volumes of casters whose shadow falls on no receiver (default on).
   */
  vtkSetMacro(Culling, bool);
  vtkGetMacro(Culling, bool);
  vtkBooleanMacro(Culling, bool);
  ///@}

  ///@{
  /**
   * Clamp each volume to the receivers' depth range under its caster
   * (default on). Off (with Culling off) gives the classic volumes to infinity.
   */
  vtkSetMacro(Clamping, bool);
  vtkGetMacro(Clamping, bool);
  vtkBooleanMacro(Clamping, bool);
  ///@}

  ///@{
  /**
   * Columns of the receivers' slicemap along each side across the light
   * (default 256): finer culls and clamps tighter, for a longer voxelization.
   */
  vtkSetClampMacro(ReceiverResolution, int, 8, 4096);
  vtkGetMacro(ReceiverResolution, int);
  ///@}

  ///@{
  /**
   * Slices of the receivers' slicemap over their depth range along the light
   * (default 64).
   */
  vtkSetClampMacro(NumberOfSlices, int, 4, 1024);
  vtkGetMacro(NumberOfSlices, int);
  ///@}

  ///@{
  /**
   * What a shadowed receiver pixel's color is multiplied by (default 0.4).
   */
  vtkSetClampMacro(ShadowFactor, double, 0.0, 1.0);
  vtkGetMacro(ShadowFactor, double);
  ///@}

  ///@{
  /**
   * The last Render()'s work: casters (closed ones with a volume drawn or
   * culled), those culled, those whose volume starts at the receivers
   * rather than at the caster, and the volumes' triangles.
   */
  vtkGetMacro(NumberOfCasters, int);
  vtkGetMacro(NumberOfCulledCasters, int);
  vtkGetMacro(NumberOfNearClampedCasters, int);
  vtkGetMacro(NumberOfShadowVolumeTriangles, vtkIdType);
  ///@}

  ///@{
  /**
   * GL query counts of the last Render()'s volume faces: samples that
   * passed the depth test, and fragment shader invocations (-1 when the
   * context lacks GL_ARB_pipeline_statistics_query).
   */
  vtkGetMacro(ShadowVolumeSamples, vtkTypeInt64);
  vtkGetMacro(ShadowVolumeFragments, vtkTypeInt64);
  ///@}

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkSlicemapShadowVolumePass();
  ~vtkSlicemapShadowVolumePass() override;

  vtkRenderPass* DelegatePass = nullptr;
  bool Culling = true;
  bool Clamping = true;
  int ReceiverResolution = 256;
  int NumberOfSlices = 64;
  double ShadowFactor = 0.4;
  int NumberOfCasters = 0;
  int NumberOfCulledCasters = 0;
  int NumberOfNearClampedCasters = 0;
  vtkIdType NumberOfShadowVolumeTriangles = 0;
  vtkTypeInt64 ShadowVolumeSamples = 0;
  vtkTypeInt64 ShadowVolumeFragments = -1;

private:
  vtkSlicemapShadowVolumePass(const vtkSlicemapShadowVolumePass&) = delete;
  void operator=(const vtkSlicemapShadowVolumePass&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
