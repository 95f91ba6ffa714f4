/**
 * @class   vtkSlicemapVoxelizer
 * @brief   Voxelizes polygonal data on the GPU with a slicemap, in one pass per 1024 slices.
 *
 * The triangles are rasterized once along the slicing axis into integer
 * render targets whose bits are the voxels of each column, combined by the
 * framebuffer's logic op: OR for Surface, XOR for Solid (no flood fill). Solid
 * with FillRule NonZero draws the same fragments once, each appending its
 * signed crossing to a GL buffer, and sums each column's crossings into
 * winding numbers (OpenGL 4.3; as fast as parity on llvmpipe, see
 * docs/benchmark-fill.md); parity and nonzero share every tie rule. See
 * vtkSlicemapVoxelizerBase for options, output and voxel semantics, which the
 * exact reference (vtkSlicemapExactVoxelizer) shares.
 *
 * The filter uses the render window given with SetRenderWindow(), or owns a
 * hidden offscreen one, created on the first update and reused: a GLX window
 * when $DISPLAY opens, else a surfaceless EGL context, so it runs on servers
 * without a screen. Geometry is re-centred into grid coordinates in double
 * before the float upload, so far-from-origin input keeps its precision.
 *
 * Sharing and threads: several filters may share one render window (each
 * keeps its own GL objects in it; updates may interleave). GL work of all
 * Slicemap filters in a process is serialized by one lock, so filters may be
 * updated from several threads at once (their CPU stages run in parallel).
 * A filter's own window is released from the updating thread after each
 * update, so any thread may update it next; a shared window's context must be
 * current-able in the updating thread (not current in another one), else the
 * update fails with an error.
 *
 * @warning Disagreements with the exact reference are limited to ties: voxels
 * whose exact value changes when the grid moves by about 1/100 voxel
 * (rasterizers snap vertices to 1/256 pixel and interpolate depth in float).
 *
 * @sa vtkSlicemapGPUVoxelizer vtkSlicemapExactVoxelizer vtkPolyDataToImageStencil
 */
#ifndef vtkSlicemapVoxelizer_h
#define vtkSlicemapVoxelizer_h

#include "vtkFiltersSlicemapModule.h" // for export macro
#include "vtkSlicemapVoxelizerBase.h"
#include "vtkSmartPointer.h" // for ivars
#include "vtkWeakPointer.h"  // for ivars

class vtkRenderWindow;
class vtkSlicemapGPUVoxelizer;

class VTKFILTERSSLICEMAP_EXPORT vtkSlicemapVoxelizer : public vtkSlicemapVoxelizerBase
{
public:
  static vtkSlicemapVoxelizer* New();
  vtkTypeMacro(vtkSlicemapVoxelizer, vtkSlicemapVoxelizerBase);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Share a render window (its context is used and its GL state restored).
   * Without one the filter owns a hidden offscreen window. The filter does not
   * keep a shared window alive: when it is destroyed, the next update makes a
   * hidden window of its own.
   */
  void SetRenderWindow(vtkRenderWindow* window);
  vtkRenderWindow* GetRenderWindow();
  ///@}

  /**
   * The GPU core (for its limits and per-stage times).
   */
  vtkSlicemapGPUVoxelizer* GetGPUVoxelizer();

  /**
   * Free the GL objects the filter made in its window.
   */
  void ReleaseGraphicsResources();

protected:
  vtkSlicemapVoxelizer();
  ~vtkSlicemapVoxelizer() override;

  bool ComputeAdaptiveSlicemap(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, bool computeRanges, double* nearDepths, double* farDepths,
    uint32_t* planes) override;
  // Create the context if needed; points in float column space, indices.
  bool PrepareGeometry(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, std::vector<float>& columnPoints,
    std::vector<unsigned int>& indices);
  void FinishGPUWork(); // stage times; release an owned context
  bool ComputeSlicemap(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], uint32_t* planes) override;
  // The core's ProgressEvent: this filter's progress; abort the core on AbortExecute.
  void CoreProgress(vtkObject* caller, unsigned long event, void* done);

  // One axis: the GPU's tiles straight to the sink (FuseAxes: the base's whole slicemap).
  bool ComputeSlicemapTiles(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, vtkSlicemapTileSink* sink) override;
  double TileBytesHeld(const vtkSlicemapGrid& grid, vtkIdType maximumTileWords) override;

  // The window in use: weak, since a shared window that renders this filter's
  // output would otherwise form a reference cycle (window -> renderer -> actor
  // -> mapper -> ... -> this filter -> window) that nothing frees.
  vtkWeakPointer<vtkRenderWindow> RenderWindow;
  vtkSmartPointer<vtkRenderWindow> OwnedRenderWindow; // the hidden one this filter made
  vtkSmartPointer<vtkSlicemapGPUVoxelizer> GPU;
  bool OwnsRenderWindow = false;

private:
  vtkSlicemapVoxelizer(const vtkSlicemapVoxelizer&) = delete;
  void operator=(const vtkSlicemapVoxelizer&) = delete;
};

#endif
