/**
 * @class   vtkSlicemapGPUVoxelizer
 * @brief   GPU slicemap core: rasterizes triangles into a bit-packed column image.
 *
 * The core knows nothing of pipelines. It takes a render window (whose context
 * it makes current), triangles already transformed into *column space* and a
 * grid size, and produces the packed slicemap:
 *
 *  - Column space: x in [0, nu), y in [0, nv) are pixel coordinates (the center
 *    of column (u, v) is at (u + 0.5, v + 0.5)); z is the slice coordinate,
 *    slice k covering [k, k + 1).
 *  - Surface mode (OR): a fragment at depth z sets the bit of slice floor(z).
 *  - Solid mode (XOR): a fragment flips every slice whose center k + 0.5 lies
 *    beyond z, so a voxel ends up set iff an odd number of crossings lie before
 *    its center (inside a closed surface).
 *  - Output layout ("word planes"): planes[(w * nv + v) * nu + u] holds slices
 *    32w .. 32w + 31 of column (u, v), bit b being slice 32w + b.
 *
 * One pass renders up to 8 GL_RGBA32UI targets (1024 slices); more slices take
 * more passes, and images wider or taller than the GL limits are tiled. Only
 * the targets a pass needs are attached. Depth is a varying, not gl_Position.z,
 * so geometry in front of the grid is never clipped (it matters for parity).
 *
 * Threads: Voxelize() and ReleaseGraphicsResources() hold one process-wide
 * lock (GetGraphicsMutex()), so GL work of all Slicemap voxelizers is
 * serialized. The window's context must be current-able in the calling thread:
 * a context current in another thread makes Voxelize() fail with an error.
 *
 * @warning Needs OpenGL 3.3 with integer logic ops. Keep column-space
 * coordinates small (they are floats): callers re-centre in double first.
 *
 * @sa vtkSlicemapVoxelizer
 */
#ifndef vtkSlicemapGPUVoxelizer_h
#define vtkSlicemapGPUVoxelizer_h

#include "vtkObject.h"
#include "vtkRenderingSlicemapModule.h" // for export macro

#include <cstdint> // for uint32_t
#include <memory>  // for unique_ptr
#include <mutex>   // for recursive_mutex

class vtkOpenGLRenderWindow;
class vtkRenderWindow;
class vtkWindow;

class VTKRENDERINGSLICEMAP_EXPORT vtkSlicemapGPUVoxelizer : public vtkObject
{
public:
  static vtkSlicemapGPUVoxelizer* New();
  vtkTypeMacro(vtkSlicemapGPUVoxelizer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    SURFACE = 0,
    SOLID = 1
  };

  ///@{
  /**
   * The render window whose context is used. Must be a vtkOpenGLRenderWindow.
   */
  void SetRenderWindow(vtkRenderWindow* window);
  vtkRenderWindow* GetRenderWindow();
  ///@}

  /**
   * Voxelize. `points` holds numPoints xyz float triples in column space,
   * `triangles` 3 indices a triangle. `planes` must hold
   * ceil(ns / 32) * nu * nv words; it is overwritten. Returns false (with an
   * error) when the context is unusable or GL fails.
   */
  bool Voxelize(const float* points, vtkIdType numPoints, const unsigned int* triangles,
    vtkIdType numTriangles, int nu, int nv, int ns, int mode, uint32_t* planes);

  ///@{
  /**
   * Seconds spent by the last Voxelize() in each stage: making the context
   * current and building GL objects, uploading geometry, rendering (until the
   * GPU finished), reading back.
   */
  vtkGetMacro(ContextSeconds, double);
  vtkGetMacro(UploadSeconds, double);
  vtkGetMacro(RenderSeconds, double);
  vtkGetMacro(ReadbackSeconds, double);
  ///@}

  /**
   * Largest image side one tile may have (GL_MAX_TEXTURE_SIZE and viewport
   * limits of the current context). 0 before the first Voxelize().
   */
  vtkGetMacro(MaximumTileSize, int);

  /**
   * Use tiles no larger than this (0: the GL limit). Lets tests exercise
   * tiling without 16k-wide images.
   */
  vtkSetMacro(TileSizeLimit, int);
  vtkGetMacro(TileSizeLimit, int);

  /**
   * Free the GL objects (shader, buffers, framebuffer, textures).
   */
  void ReleaseGraphicsResources(vtkWindow* window);

#ifndef __VTK_WRAP__
  /**
   * The lock held by all Slicemap GL work in this process (recursive). Hold it
   * while creating or destroying a window a voxelizer uses from several threads.
   */
  static std::recursive_mutex& GetGraphicsMutex();
#endif

protected:
  vtkSlicemapGPUVoxelizer();
  ~vtkSlicemapGPUVoxelizer() override;

  double ContextSeconds = 0;
  double UploadSeconds = 0;
  double RenderSeconds = 0;
  double ReadbackSeconds = 0;
  int MaximumTileSize = 0;
  int TileSizeLimit = 0;

private:
  vtkSlicemapGPUVoxelizer(const vtkSlicemapGPUVoxelizer&) = delete;
  void operator=(const vtkSlicemapGPUVoxelizer&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
