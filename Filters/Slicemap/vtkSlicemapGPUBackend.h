// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapGPUBackend
 * @brief   The GPU's slicemap (vtkSlicemapGPUVoxelizer) as a vtkSlicemapBackend.
 *
 * Moves the triangles into column space (in double, then float, so that
 * far-from-origin input keeps its precision), makes sure a GL context is
 * there and runs the GPU core on it: a block, the adaptive grid or tiles
 * straight into a sink. Stages reported: "context" (excluded from
 * "voxelize"), "transform", "upload", "render", "readback" ("ranges" on the
 * adaptive grid). The core's ProgressEvent after each tile and pass is the
 * run's progress; an abort stops the core after that pass.
 *
 * The window: the one given with SetRenderWindow(), or a hidden one this
 * backend owns, made on first use and reused. One GL context per process
 * serves the renderer query (GetRendererString()) and the first backend
 * without a window, in either order: the query keeps its hidden window and
 * that backend takes it; or that backend makes its window and a later query
 * reads the renderer from it. Later backends without a window make their
 * own. A query's window no backend took is destroyed at exit (or by
 * ReleaseRendererQueryWindow()).
 *
 * Sharing and threads: see vtkSlicemapVoxelizer (GL work of all Slicemap
 * backends in a process is serialized by vtkSlicemapGPUVoxelizer's lock; an
 * owned window is released from the updating thread after each run).
 *
 * @sa vtkSlicemapVoxelizer vtkSlicemapBackend vtkSlicemapGPUVoxelizer
 */
#ifndef vtkSlicemapGPUBackend_h
#define vtkSlicemapGPUBackend_h

#include "vtkFiltersSlicemapModule.h" // for export macro
#include "vtkSlicemapBackend.h"
#include "vtkSmartPointer.h" // for ivars
#include "vtkWeakPointer.h"  // for ivars

#include <functional> // for std::function
#include <string>     // for std::string

class vtkRenderWindow;
class vtkSlicemapGPUVoxelizer;

class VTKFILTERSSLICEMAP_EXPORT vtkSlicemapGPUBackend : public vtkSlicemapBackend
{
public:
  static vtkSlicemapGPUBackend* New();
  vtkTypeMacro(vtkSlicemapGPUBackend, vtkSlicemapBackend);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Share a render window (its context is used and its GL state restored).
   * Without one the backend owns a hidden offscreen window. The backend does
   * not keep a shared window alive: when it is destroyed, the next run uses
   * a hidden window of its own.
   */
  void SetRenderWindow(vtkRenderWindow* window);
  vtkRenderWindow* GetRenderWindow();
  ///@}

  /**
   * The GPU core (for its limits and per-stage times).
   */
  vtkSlicemapGPUVoxelizer* GetGPUVoxelizer();

  /**
   * Free the GL objects the backend made in its window.
   */
  void ReleaseGraphicsResources();

  /**
   * The OpenGL renderer string of the hidden context a backend without a
   * window gets (vtkSlicemapOffscreenWindow), "" when none can be made.
   * Asked once per process, then remembered, on the process's shared hidden
   * window (see the class description).
   */
  static const char* GetRendererString();

  /**
   * Seconds the renderer query took (making a context included, where it
   * made one); the query is made here if it was not yet.
   */
  static double GetRendererQuerySeconds();

  /**
   * Whether the renderer query has been made (it is not made here).
   */
  static bool HasRendererQuery();

  /**
   * Destroy the renderer query's context if no backend has taken it (for a
   * process that goes on without the GPU: vtkSlicemapAutoVoxelizer calls it
   * when it chooses the exact backend).
   */
  static void ReleaseRendererQueryWindow();

  /**
   * The backend's overrides (see vtkSlicemapBackend); ComputeSlicemapTiles():
   * the GPU's tiles straight to the sink.
   */
  vtkSlicemapBackendOverridesMacro();

protected:
  vtkSlicemapGPUBackend();
  ~vtkSlicemapGPUBackend() override;

  // A window if needed (the renderer query's, else a new one); points in
  // float column space, indices.
  bool PrepareGeometry(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, std::vector<float>& columnPoints,
    std::vector<unsigned int>& indices);
  bool AcquireWindow();
  void FinishGPUWork(); // stage times; release an owned context
  // The geometry the GPU core draws.
  struct GPUGeometry
  {
    const float* Points;
    vtkIdType NumberOfPoints;
    const unsigned int* Triangles;
    vtkIdType NumberOfTriangles;
  };
  // Under the graphics lock: a window, the geometry in column space, `draw`
  // on it, then FinishGPUWork(); false when any fails.
  bool RunGPU(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const std::function<bool(const GPUGeometry&)>& draw);
  // The core's ProgressEvent: the run's progress; abort the core when it says stop.
  void CoreProgress(vtkObject* caller, unsigned long event, void* done);

  // The window in use: weak, since a shared window that renders a filter's
  // output would otherwise form a reference cycle (window -> renderer -> actor
  // -> mapper -> ... -> filter -> backend -> window) that nothing frees.
  vtkWeakPointer<vtkRenderWindow> RenderWindow;
  vtkSmartPointer<vtkRenderWindow> OwnedRenderWindow; // the hidden one this backend has
  vtkSmartPointer<vtkSlicemapGPUVoxelizer> GPU;
  bool OwnsRenderWindow = false;

private:
  vtkSlicemapGPUBackend(const vtkSlicemapGPUBackend&) = delete;
  void operator=(const vtkSlicemapGPUBackend&) = delete;
};

#endif
