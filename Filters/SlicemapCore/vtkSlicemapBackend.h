// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapBackend
 * @brief   What computes a packed slicemap: the GPU's or the exact one.
 *
 * A backend turns triangles on a vtkSlicemapGrid into packed planes (the
 * layout of vtkSlicemapGrid), for a block of the grid, on the adaptive grid,
 * or tile by tile into a vtkSlicemapTileSink. It knows nothing of pipelines:
 * vtkSlicemapVoxelizerBase resolves the grid, checks and triangulates the
 * input, splits FuseAxes into one axis at a time and fills the outputs, and
 * calls a backend for the slicemap itself (vtkSlicemapVoxelizerBase::
 * SetSlicemapBackend). vtkSlicemapGPUBackend (FiltersSlicemap) and
 * vtkSlicemapExactBackend (FiltersSlicemapExact) implement it.
 *
 * The filter that runs a backend brackets its calls with BeginRun() and
 * EndRun(), giving the run's Mode and FillRule and a Host: the backend
 * reports its progress and stage times to the host, stops when the host
 * says so (AbortExecute), and sends its errors and warnings as the host's
 * (GetMessenger(): the filter, so that observers of the filter see them).
 * Without a run (a backend called directly) it voxelizes in surface mode
 * with the parity rule, reports progress and stages nowhere and its
 * messages as its own. A backend serves one run at a time.
 *
 * A backend's options (vtkSlicemapExactBackend::SetUseConservativeFilter,
 * vtkSlicemapGPUBackend::SetRenderWindow) modify it; the filter running it
 * includes its modification time in its own, so changing them re-executes
 * the filter.
 *
 * @sa vtkSlicemapVoxelizerBase vtkSlicemapGPUBackend vtkSlicemapExactBackend
 */
#ifndef vtkSlicemapBackend_h
#define vtkSlicemapBackend_h

#include "vtkFiltersSlicemapCoreModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSlicemapModes.h" // for vtkSlicemapModes

#include <cstdint> // for uint32_t
#include <vector>  // for std::vector

class vtkPoints;
class vtkSlicemapBoundaryWinding;
class vtkSlicemapGrid;
class vtkSlicemapTileSink;

/**
 * In a backend's public section: its overrides of ComputeSlicemap(),
 * ComputeAdaptiveSlicemap(), ComputeSlicemapTiles() and TileBytesHeld(),
 * documented here (a backend's header says what its versions do). Not
 * wrapped, as they are not here.
 */
#ifdef __VTK_WRAP__
#define vtkSlicemapBackendOverridesMacro()
#else
#define vtkSlicemapBackendOverridesMacro()                                                         \
  bool ComputeSlicemap(vtkPoints* points, const std::vector<vtkIdType>& triangles,                 \
    const vtkSlicemapGrid& grid, const int extent[6], uint32_t* planes) override;                  \
  bool ComputeAdaptiveSlicemap(vtkPoints* points, const std::vector<vtkIdType>& triangles,         \
    const vtkSlicemapGrid& grid, bool computeRanges, double* nearDepths, double* farDepths,        \
    uint32_t* planes) override;                                                                    \
  bool ComputeSlicemapTiles(vtkPoints* points, const std::vector<vtkIdType>& triangles,            \
    const vtkSlicemapGrid& grid, vtkSlicemapTileSink* sink) override;                              \
  double TileBytesHeld(const vtkSlicemapGrid& grid, vtkIdType maximumTileWords) override
#endif

/**
 * A filter's vtkTypeBool option that is its backend's (document it in the
 * filter's header): declares Set`name`() and Get`name`(), and `name`On()
 * and `name`Off() with vtkBooleanMacro; vtkSlicemapForwardBooleanDefinitionMacro()
 * in the filter's source defines the first two, forwarding to the backend.
 */
#define vtkSlicemapForwardBooleanMacro(name)                                                       \
  void Set##name(vtkTypeBool use);                                                                 \
  vtkTypeBool Get##name();                                                                         \
  vtkBooleanMacro(name, vtkTypeBool)

/**
 * Defines thisClass::Set`name`() and Get`name`() declared by
 * vtkSlicemapForwardBooleanMacro(), as its member `backend`'s.
 */
#define vtkSlicemapForwardBooleanDefinitionMacro(thisClass, backend, name)                         \
  void thisClass::Set##name(vtkTypeBool use)                                                       \
  {                                                                                                \
    this->backend->Set##name(use);                                                                 \
  }                                                                                                \
  vtkTypeBool thisClass::Get##name()                                                               \
  {                                                                                                \
    return this->backend->Get##name();                                                             \
  }

class VTKFILTERSSLICEMAPCORE_EXPORT vtkSlicemapBackend : public vtkObject
{
public:
  vtkTypeMacro(vtkSlicemapBackend, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

#ifndef __VTK_WRAP__
  /**
   * The side of the filter running a backend.
   */
  class VTKFILTERSSLICEMAPCORE_EXPORT Host
  {
  public:
    virtual ~Host();
    /**
     * `done` in [0, 1] of the backend's slicemap (one axis's); false when the
     * backend must stop (AbortExecute): it then returns false.
     */
    virtual bool ReportProgress(double done) = 0;
    /**
     * Seconds of a named stage (accumulated when added twice);
     * `excludeFromTotal` for time outside the voxelization proper (creating
     * a GL context).
     */
    virtual void AddStage(const char* name, double seconds, bool excludeFromTotal) = 0;
    /**
     * The object whose ErrorEvent and WarningEvent carry the backend's messages.
     */
    virtual vtkObject* GetMessenger() = 0;
  };

  ///@{
  /**
   * The run of a filter: `host` (not owned) hears progress, stages and
   * messages until EndRun(); `mode` and `fillRule` are vtkSlicemapModes'.
   * Neither modifies the backend. The WINDING rule runs as NONZERO (the
   * triangles given are closed by caps) corrected at `boundary`'s samples:
   * see vtkSlicemapBoundaryWinding, and GetBoundaryWinding() for backends.
   */
  void BeginRun(
    Host* host, int mode, int fillRule, const vtkSlicemapBoundaryWinding* boundary = nullptr);
  void EndRun();
  ///@}

  /**
   * Fill `planes` (zeroed) with the packed slicemap of the triangles (3 point
   * ids each) on `grid` for the voxels of `extent` (a block of the grid, see
   * vtkSlicemapGrid::SubGrid()): `planes` has the layout of the block's whole
   * columns, grid.SubGrid(columns) with grid.ColumnExtent(extent, columns);
   * the slices of `extent` must be right, the others may hold anything (a
   * backend computes what lies beneath a block's slices as it needs). Return
   * false after reporting an error, or on abort.
   */
  virtual bool ComputeSlicemap(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], uint32_t* planes) = 0;

  /**
   * The adaptive slicemap (surface or solid): when `computeRanges`, first
   * fill nearDepths and farDepths (grid.NU() * grid.NV() each, world
   * coordinates) with each column's first and last crossing, +inf and -inf
   * where none; then fill `planes` with the slices spread between them.
   */
  virtual bool ComputeAdaptiveSlicemap(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, bool computeRanges, double* nearDepths, double* farDepths,
    uint32_t* planes) = 0;

  /**
   * The whole grid's slicemap tile by tile into `sink` (after its BeginGrid).
   * This default computes it whole with ComputeSlicemap() and sends one
   * tile; backends that can tile override it, and TileBytesHeld().
   */
  virtual bool ComputeSlicemapTiles(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, vtkSlicemapTileSink* sink);

  /**
   * Bytes ComputeSlicemapTiles() holds at once for tiles of at most
   * `maximumTileWords` words (0: no limit): here the whole packed slicemap.
   */
  virtual double TileBytesHeld(const vtkSlicemapGrid& grid, vtkIdType maximumTileWords);

  /**
   * `planes` (the whole grid's, padding cleared here) into `sink` as one
   * tile; false, with the sink's error reported by `messenger`, when it fails.
   */
  static bool SendWhole(
    const vtkSlicemapGrid& grid, uint32_t* planes, vtkSlicemapTileSink* sink, vtkObject* messenger);

  /**
   * A new backend with this one's options (the caller's reference), for runs
   * on another thread beside this one's (a label volume's small parts,
   * vtkSlicemapVoxelizerBase), or nullptr where runs cannot go side by side.
   * This default: nullptr (the GPU backend's, one OpenGL context).
   */
  virtual vtkSlicemapBackend* NewConcurrentBackend();
#endif

protected:
  vtkSlicemapBackend();
  ~vtkSlicemapBackend() override;

  ///@{
  /**
   * The host's, during a run; otherwise progress goes nowhere (and never
   * stops the backend), stages are dropped and messages are this backend's.
   */
  bool ReportProgress(double done);
  void AddStage(const char* name, double seconds, bool excludeFromTotal = false);
  vtkObject* GetMessenger();
  ///@}

  int Mode = vtkSlicemapModes::SURFACE;
  int FillRule = vtkSlicemapModes::PARITY; // PARITY or NONZERO (WINDING runs as NONZERO)

  /**
   * The run's samples of the caps' winding number (FillRule WINDING), or
   * nullptr: a NONZERO scan sets each sampled slice by
   * vtkSlicemapBoundaryWinding::Inside() of its winding number instead of
   * by winding != 0.
   */
  const vtkSlicemapBoundaryWinding* GetBoundaryWinding() const
  {
    return this->BoundaryWinding;
  }

private:
  Host* RunHost = nullptr;
  const vtkSlicemapBoundaryWinding* BoundaryWinding = nullptr;

  vtkSlicemapBackend(const vtkSlicemapBackend&) = delete;
  void operator=(const vtkSlicemapBackend&) = delete;
};

#endif
