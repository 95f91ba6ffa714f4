// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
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
 *  - Conservative mode (OR): a triangle sets every voxel whose closed box
 *    [u, u+1] x [v, v+1] x [k, k+1] it touches, found by clipping it to each
 *    pixel's prism; the box is dilated by 1e-3 (plus the float rounding of the
 *    grid's size) so that no touching triangle is lost to rounding. A
 *    triangle whose pixels form one row or column (most of a dense mesh's)
 *    is drawn as one thin triangle through their centers, not a quad.
 *  - Adaptive (deformed) grid, as in the paper: ComputeColumnRanges() finds
 *    each column's near and far crossing depth (a GL_MIN-blended float pass
 *    with the same coverage and depth as the surface pass), and
 *    VoxelizeAdaptive() spreads the ns slices of each column evenly between
 *    them: slice k of column c covers near_c + [k, k + 1) * (far_c - near_c) /
 *    ns, the far crossing falling in the last slice. Surface and solid modes
 *    keep their meaning on these slices (solid: the first slice whose center
 *    lies beyond the crossing flips).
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
#include "vtkRenderingSlicemapCoreModule.h" // for export macro
#include "vtkSlicemapModes.h"               // for vtkSlicemapModes

#include <cstdint> // for uint32_t
#include <memory>  // for unique_ptr
#include <mutex>   // for recursive_mutex
#include <string>  // for std::string

class vtkOpenGLRenderWindow;
class vtkRenderWindow;
class vtkShaderProgram;
class vtkSlicemapBoundaryWinding;
class vtkSlicemapTileSink;
class vtkWindow;

class VTKRENDERINGSLICEMAPCORE_EXPORT vtkSlicemapGPUVoxelizer : public vtkObject
{
public:
  static vtkSlicemapGPUVoxelizer* New();
  vtkTypeMacro(vtkSlicemapGPUVoxelizer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The modes, defined once in vtkSlicemapModes (shared with the filters).
  static inline const int SURFACE = vtkSlicemapModes::SURFACE;
  static inline const int SOLID = vtkSlicemapModes::SOLID;
  static inline const int CONSERVATIVE = vtkSlicemapModes::CONSERVATIVE;
  static inline const int PARITY = vtkSlicemapModes::PARITY;
  static inline const int NONZERO = vtkSlicemapModes::NONZERO;

  ///@{
  /**
   * Fill rule of solid mode (uniform and adaptive): PARITY (default, the XOR
   * pass) or NONZERO (signed crossings, see above). Ignored by the other modes.
   */
  vtkSetClampMacro(FillRule, int, PARITY, NONZERO);
  vtkGetMacro(FillRule, int);
  ///@}

#ifndef __VTK_WRAP__
  /**
   * The winding rule (FillRule NONZERO with samples, see
   * vtkSlicemapBoundaryWinding): the samples of the caps' winding number, whose
   * columns along `axis` are the image's; nullptr (default) for the nonzero
   * rule. Not owned: it must outlive the Voxelize() calls that use it.
   */
  void SetBoundaryWinding(const vtkSlicemapBoundaryWinding* boundary, int axis);
#endif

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
   * error) when the context is unusable or GL fails, and false without one
   * when aborted (see AbortExecute).
   *
   * A `window` (u0, u1, v0, v1, s0, s1, inclusive, within the image) computes
   * only columns u0..u1 x v0..v1 and slices s0..s1: `planes` then holds
   * ceil(ns / 32) * (u1 - u0 + 1) * (v1 - v0 + 1) words, the word planes of
   * the window's whole columns, right in slices s0..s1 (others may be set).
   * Only the tiles and slice passes that meet the window are drawn, each
   * exactly as without a window (same tile origins, same slice shifts, the
   * rest of the tile cut by the scissor test), so the window's bits equal
   * those of the whole image; solid mode flips a pass's slices for every
   * crossing beneath it, so the slices below s0 still count.
   */
  bool Voxelize(const float* points, vtkIdType numPoints, const unsigned int* triangles,
    vtkIdType numTriangles, int nu, int nv, int ns, int mode, uint32_t* planes,
    const int window[6] = nullptr);

  ///@{
  /**
   * Progress and interruption: Voxelize() invokes vtkCommand::ProgressEvent
   * (call data: a double, the fraction of its tiles and passes done) after
   * each tile's pass. An observer may set AbortExecute: Voxelize() then stops
   * after that pass and returns false, with the GL state restored. Reset
   * when Voxelize() starts.
   */
  vtkSetMacro(AbortExecute, vtkTypeBool);
  vtkGetMacro(AbortExecute, vtkTypeBool);
  vtkBooleanMacro(AbortExecute, vtkTypeBool);
  ///@}

#ifndef __VTK_WRAP__
  /**
   * Voxelize() tile by tile: each rectangle of columns, once all its slice
   * passes are read back, goes to `sink` (see vtkSlicemapTileSink for the
   * layout; its MaximumTileWords bounds the tiles), so that only one tile's
   * words are held; columns no tile covers are empty (no triangles: no tiles).
   * Columns are drawn exactly as Voxelize() draws them when its tiles are the
   * same (always, for tiles within the sink's limit). The whole image, no
   * window; ProgressEvent and AbortExecute as in Voxelize() (an abort sends
   * no further tile).
   */
  bool VoxelizeTiles(const float* points, vtkIdType numPoints, const unsigned int* triangles,
    vtkIdType numTriangles, int nu, int nv, int ns, int mode, vtkSlicemapTileSink* sink);
#endif

  /**
   * Bytes a VoxelizeTiles() run on an nu x nv x ns grid holds at once for
   * tiles of at most `maximumTileWords` words (0: any): a tile's words, its
   * render targets (system memory on a software GL) and their readback.
   */
  static double GetTileBytes(int nu, int nv, int ns, vtkIdType maximumTileWords);

  ///@{
  /**
   * The adaptive slicemap (surface or solid mode): like Voxelize(), but the
   * slices of column (u, v) are spread between ranges[2 (v nu + u)] (near) and
   * ranges[2 (v nu + u) + 1] (far), in column-space slice units, as
   * ComputeColumnRanges() gives them. Every crossing is expected to lie in its
   * column's range: a surface crossing outside it lands in the first or last
   * slice.
   */
  bool VoxelizeAdaptive(const float* points, vtkIdType numPoints, const unsigned int* triangles,
    vtkIdType numTriangles, int nu, int nv, int ns, int mode, const float* ranges,
    uint32_t* planes);

  /**
   * Per-column depth range of the triangles: ranges (2 nu nv floats) gets, for
   * column (u, v), the smallest and the largest depth (z, column space) at
   * which a triangle crosses the column's center line, with the surface
   * pass's coverage rule. A column no triangle crosses gets (3e38, -3e38).
   */
  bool ComputeColumnRanges(const float* points, vtkIdType numPoints, const unsigned int* triangles,
    vtkIdType numTriangles, int nu, int nv, float* ranges);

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

  ///@{
  /**
   * The GLSL 3.30 geometry and fragment shaders that Voxelize() draws with,
   * for callers that build slicemaps into textures of their own (the render
   * passes). They expect a vertex shader that writes `out vec3 tilePosition`
   * (column space, relative to the tile) and uniforms `tileSize` (vec2),
   * `sliceShift` (float), `solid` (int) and `passSlices` (int); the masks go
   * to outputs 0..7, slices 128 t .. 128 t + 127 to output t.
   */
  static const char* GetGeometryShaderSource();
  static const char* GetFragmentShaderSource();
  ///@}

  ///@{
  /**
   * The fragment shaders of the adaptive grid for callers that keep it on
   * the GPU (the render passes): the depth range pass (writes (depth,
   * -depth) to output 0, to be blended with GL_MIN into each column's
   * (near, -far)), and the adaptive voxelization that reads that target as
   * it is (`columnRanges`, a sampler2D of (near, -far); `totalSlices`).
   */
  static const char* GetRangesFragmentShaderSource();
  static const char* GetFittedFragmentShaderSource();
  ///@}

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
  int FillRule = PARITY;
  const vtkSlicemapBoundaryWinding* BoundaryWinding = nullptr;
  int BoundaryAxis = 2;
  vtkTypeBool AbortExecute = 0;

private:
  vtkSlicemapGPUVoxelizer(const vtkSlicemapGPUVoxelizer&) = delete;
  void operator=(const vtkSlicemapGPUVoxelizer&) = delete;

  // One request of Voxelize(), VoxelizeTiles(), VoxelizeAdaptive() or
  // ComputeColumnRanges(): the triangles (column space), the grid, the mode.
  struct RenderRequest;
  // What Prepare() readied: the program, the tile size, the targets a pass.
  struct DrawSetup;
  // The tiles and slice passes a uniform or adaptive render draws, its target.
  struct PassPlan;
  // Where finished tiles go: the whole image's planes or a sink.
  struct TileOutput;

  // Context current with OpenGL 3.3; false (with an error) if not.
  bool MakeCurrent();
  // Context, limits, the program of this shader variant, geometry uploaded.
  bool Prepare(const RenderRequest& request, const std::string& variant, DrawSetup& setup);
  // Reset the stage times; false (with an error) when there is no window.
  bool StartWork();
  // The request into `output`: the checks and set-up, then the slice passes
  // or (nonzero solid) the winding draws.
  bool Render(const RenderRequest& request, TileOutput& output);
  // Positive sizes and a window (output.Window, or the whole image) inside
  // them, then output.Start(); false (with an error) if not.
  bool StartOutput(int nu, int nv, int ns, TileOutput& output);
  // Invoke ProgressEvent with `done`; false when an observer aborted.
  bool Progress(double done);
  void SetModeUniforms(vtkShaderProgram* program, const RenderRequest& request);
  // Surface, conservative and parity solid: every slice pass over every tile.
  bool RenderPasses(const RenderRequest& request, const DrawSetup& setup, TileOutput& output);
  // Tile `tileIndex` of the plan: each slice pass drawn, read back into
  // `output`, then the tile finished; false (with `error`) on failure or abort.
  bool RenderTile(const RenderRequest& request, const PassPlan& plan, size_t tileIndex,
    TileOutput& output, std::string& error);
  // Context current with OpenGL 4.3 (nonzero); false (with an error) if not.
  bool CheckWindingSupport();
  // Nonzero solid: one draw a tile appending signed crossings, summed on the CPU.
  bool RenderWinding(const RenderRequest& request, const DrawSetup& setup, TileOutput& output);
  // Tile `tileIndex` of the plan: its crossings drawn, summed into `output`,
  // the tile finished; false (with `error`) on failure or abort.
  bool RenderWindingTile(const RenderRequest& request, const PassPlan& plan, size_t tileIndex,
    TileOutput& output, std::string& error);
  // The adaptive pass reads the columns' ranges from texture unit `unit`.
  bool BindColumnRanges(vtkShaderProgram* program, int unit, int tileWidth, int tileHeight, int ns);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
