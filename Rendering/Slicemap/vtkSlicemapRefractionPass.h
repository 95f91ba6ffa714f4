// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapRefractionPass
 * @brief   Refraction and absorption of watertight actors from a solid
 *          slicemap along the view.
 *
 * The pass renders the scene without its refractive actors into a texture
 * (color and depth), voxelizes the refractive actors solid (XOR, with the GPU
 * core's shaders) into a slicemap whose columns are the viewport's pixels and
 * whose NumberOfSlices slices span the actors' depth range, renders the
 * actors' surfaces (a surface pass: the nearest and the farthest surface of
 * each pixel, with the mesh's own normals, each point's the unit sum of its
 * triangles' area-weighted normals, interpolated across the triangles), and
 * composites two interfaces: per pixel, the filled slices in front of the
 * opaque scene give the thickness T along the view ray (runs of filled
 * slices, each as long as the ray inside it); the ray refracts (index
 * IndexOfRefraction) into the front surface at the surface pass's depth and
 * normal, runs T, and refracts out through the back surface with the normal
 * found where that exit point projects (reflected inside past the critical
 * angle; straight on where the exit pixel has no back surface). The
 * background is looked up where the outgoing ray has run as far as the
 * opaque scene behind the exit point, and attenuated by Beer-Lambert,
 * exp(-AbsorptionCoefficient * T) per color channel; a Schlick Fresnel term
 * at the front surface mixes in SurfaceColor.
 *
 * With ComputeVolume on, each Render() also sums the filled voxels' volumes
 * (frusta for a perspective camera) into GetVolume(), in world units cubed.
 *
 * Usage: add the actors to the renderer as usual, AddActor() them here too,
 * and renderer->SetPass(pass). The default delegate is a vtkRenderStepsPass.
 *
 * Ownership: the renderer owns its pass and the render window its
 * renderers, and VTK's mappers keep the vtkOpenGLRenderPass that last drew
 * them (this pass may be the delegate of one), so the pass holds the window
 * it renders into and its refractive actors weakly, and no renderer or mapper.
 * It owns its delegate and its GL objects (the actors' triangles, the
 * slicemap, the background's framebuffer and textures) in that window's
 * context. They are released when the pass is deleted or renders into
 * another window, and when the window releases its graphics resources (the
 * renderer removed from it, Finalize()); a window destroyed first takes them
 * with its context. Dropping the window, renderer and actors thus frees the
 * whole scene; an actor deleted while the pass lives leaves its list.
 *
 * @warning Refractive actors must be closed surfaces (the solid is decided
 * by crossing parity along each pixel's ray) and vtkActors with a
 * vtkPolyDataMapper; the renderer (or the caller) must keep them alive. A
 * delegate pass must not own the renderer, window or actors either, or it
 * closes a reference cycle. Refraction is image-space, through two
 * interfaces (the nearest and the farthest surface of a pixel: inner
 * surfaces between are crossed straight), and what the refracted ray meets
 * outside the image is clamped to its border.
 * Needs OpenGL 3.3.
 *
 * @sa vtkSlicemapTransmittancePass vtkSlicemapGPUVoxelizer
 */
#ifndef vtkSlicemapRefractionPass_h
#define vtkSlicemapRefractionPass_h

#include "vtkRenderPass.h"
#include "vtkRenderingSlicemapModule.h" // for export macro

#include <memory> // for unique_ptr

class vtkActor;

class VTKRENDERINGSLICEMAP_EXPORT vtkSlicemapRefractionPass : public vtkRenderPass
{
public:
  static vtkSlicemapRefractionPass* New();
  vtkTypeMacro(vtkSlicemapRefractionPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The pass that renders the rest of the scene (default: a vtkRenderStepsPass).
   */
  virtual void SetDelegatePass(vtkRenderPass* delegatePass);
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  ///@}

  ///@{
  /**
   * The refractive (glass, liquid) actors. They should be in the renderer
   * as well; the pass leaves them out of the background. The pass refers to
   * them without keeping them alive (see the ownership rule above): an actor
   * deleted elsewhere leaves the list.
   */
  void AddActor(vtkActor* actor);
  void RemoveActor(vtkActor* actor);
  void RemoveAllActors();
  int GetNumberOfActors();
  vtkActor* GetActor(int index);
  ///@}

  ///@{
  /**
   * Slices over the refractive actors' depth range (default 512), baked 1024
   * a pass. The slicemap is one GL_RGBA32UI 2D array texture of 128 slices a
   * layer, sampled whole by the composite (not tiled), so Render() takes at
   * most 128 x GL_MAX_ARRAY_TEXTURE_LAYERS slices (32768 at GL 3.3's minimum
   * of 256 layers, 262144 with 2048) and a viewport within
   * GL_MAX_TEXTURE_SIZE and GL_MAX_VIEWPORT_DIMS; beyond, it reports the limit
   * and renders the scene without refraction. The texture takes width x
   * height x ceil(slices / 128) x 16 bytes (not checked ahead of GL).
   * Clamped to [1, 2^20]: slice coordinates are floats in the shaders, to
   * 1/8 slice at 2^20.
   */
  vtkSetClampMacro(NumberOfSlices, int, 1, 1 << 20);
  vtkGetMacro(NumberOfSlices, int);
  ///@}

  ///@{
  /**
   * Beer-Lambert absorption per world unit of thickness, per color channel
   * (default 0.5, 1.5, 3.0: a warm amber).
   */
  vtkSetVector3Macro(AbsorptionCoefficient, double);
  vtkGetVector3Macro(AbsorptionCoefficient, double);
  ///@}

  ///@{
  /**
   * Index of refraction of the actors against the surrounding medium
   * (default 1.33, water; 1 gives absorption only).
   */
  vtkSetClampMacro(IndexOfRefraction, double, 1.0, 4.0);
  vtkGetMacro(IndexOfRefraction, double);
  ///@}

  ///@{
  /**
   * Color the Fresnel reflection mixes in (default white).
   */
  vtkSetVector3Macro(SurfaceColor, double);
  vtkGetVector3Macro(SurfaceColor, double);
  ///@}

  ///@{
  /**
   * Also compute the filled voxels' volume each Render() (a readback of one
   * float a pixel; default off).
   */
  vtkSetMacro(ComputeVolume, bool);
  vtkGetMacro(ComputeVolume, bool);
  vtkBooleanMacro(ComputeVolume, bool);
  ///@}

  /// Volume of the refractive actors' solid slicemap after the last Render()
  /// with ComputeVolume on (world units cubed); 0 before.
  vtkGetMacro(Volume, double);

  /// Triangles of the refractive actors after the last Render().
  vtkGetMacro(NumberOfRefractiveTriangles, vtkIdType);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkSlicemapRefractionPass();
  ~vtkSlicemapRefractionPass() override;

  vtkRenderPass* DelegatePass = nullptr;
  int NumberOfSlices = 512;
  double AbsorptionCoefficient[3] = { 0.5, 1.5, 3.0 };
  double IndexOfRefraction = 1.33;
  double SurfaceColor[3] = { 1.0, 1.0, 1.0 };
  bool ComputeVolume = false;
  double Volume = 0;
  vtkIdType NumberOfRefractiveTriangles = 0;

private:
  vtkSlicemapRefractionPass(const vtkSlicemapRefractionPass&) = delete;
  void operator=(const vtkSlicemapRefractionPass&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
