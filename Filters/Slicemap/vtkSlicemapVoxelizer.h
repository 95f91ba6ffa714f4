// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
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
 * The filter is vtkSlicemapVoxelizerBase over a vtkSlicemapGPUBackend of its
 * own (GetGPUBackend()), whose window options it forwards. It uses the
 * render window given with SetRenderWindow(), or owns a hidden offscreen
 * one, created on the first update and reused: a GLX window when $DISPLAY
 * opens, else a surfaceless EGL context, so it runs on servers without a
 * screen; the first such window of a process is the renderer query's
 * (vtkSlicemapGPUBackend::GetRendererString()), so the query and the
 * voxelizer share one context. Geometry is re-centred into grid coordinates
 * in double before the float upload, so far-from-origin input keeps its
 * precision.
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
 * @sa vtkSlicemapGPUBackend vtkSlicemapGPUVoxelizer vtkSlicemapExactVoxelizer
 * vtkPolyDataToImageStencil
 */
#ifndef vtkSlicemapVoxelizer_h
#define vtkSlicemapVoxelizer_h

#include "vtkFiltersSlicemapModule.h" // for export macro
#include "vtkSlicemapVoxelizerBase.h"
#include "vtkSmartPointer.h" // for ivars

class vtkRenderWindow;
class vtkSlicemapGPUBackend;
class vtkSlicemapGPUVoxelizer;

class VTKFILTERSSLICEMAP_EXPORT vtkSlicemapVoxelizer : public vtkSlicemapVoxelizerBase
{
public:
  static vtkSlicemapVoxelizer* New();
  vtkTypeMacro(vtkSlicemapVoxelizer, vtkSlicemapVoxelizerBase);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The backend this filter made and runs, whose options it forwards (below).
   */
  vtkSlicemapGPUBackend* GetGPUBackend();

  ///@{
  /**
   * Share a render window (its context is used and its GL state restored).
   * Without one the filter owns a hidden offscreen window. The filter does not
   * keep a shared window alive: when it is destroyed, the next update makes a
   * hidden window of its own. (Its backend's, see vtkSlicemapGPUBackend.)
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

  vtkSmartPointer<vtkSlicemapGPUBackend> GPUBackend;

private:
  vtkSlicemapVoxelizer(const vtkSlicemapVoxelizer&) = delete;
  void operator=(const vtkSlicemapVoxelizer&) = delete;
};

#endif
