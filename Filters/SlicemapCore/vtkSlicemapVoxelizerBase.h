// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapVoxelizerBase
 * @brief   Options, grid and output shared by the GPU and the exact voxelizers.
 *
 * Input: vtkPolyData, or a vtkCompositeDataSet (vtkMultiBlockDataSet,
 * vtkPartitionedDataSetCollection) whose leaves are appended (leaves other
 * than vtkPolyData through vtkGeometryFilter: their outer surface); a label
 * volume of the parts with LabelSource. Polygons and triangle strips are
 * triangulated; lines and vertices are ignored with a warning. Output 0: vtkImageData whose points
 * are the voxel centers of the grid (see vtkSlicemapGrid), with unsigned char
 * point scalars "Occupancy" (0/1). Output 1, when GeneratePackedSlicemap is on:
 * the packed slicemap itself, one bit a voxel, as a vtkImageData of
 * (nu, nv, words) with unsigned int scalars "Slicemap" (layout in
 * vtkSlicemapGrid) and field data "SlicingAxis".
 *
 * - Surface: a voxel is set iff the surface crosses its column (the line
 *   through its center along the slicing axis) within the voxel's slice,
 *   [lower face, upper face).
 * - Solid: a voxel is set iff its center is inside, under FillRule. Parity
 *   (the paper's XOR): its column crosses the surface an odd number
 *   of times below the center (CGAL's Side_of_triangle_mesh for closed meshes
 *   without self-overlap). NonZero (default): the winding number of the surface around
 *   the center is not 0, counted along the column from signed crossings (+1
 *   where the column enters through a triangle facing against it, -1 where it
 *   leaves): the union of overlapping closed parts, while a cavity whose shell
 *   faces inward stays empty. The two agree on clean closed meshes; for open
 *   meshes neither is defined. Ties as in surface mode: a center exactly on
 *   the surface is inside where the column leaves the solid, outside where it
 *   enters; a column through an edge or vertex follows the backends' symbolic
 *   perturbation, so each crossing is counted once.
 * - Conservative: a voxel is set iff some triangle touches its closed box
 *   (CGAL::do_intersect of the triangle and the voxel's Iso_cuboid_3); no thin
 *   part or surface parallel to the column is missed. The GPU dilates boxes by
 *   about 1e-3 voxel against float rounding: it has no false negatives, and
 *   its false positives are voxels within that margin of a triangle.
 *
 * FuseAxes voxelizes along x, y and z and combines the three: OR in surface
 * and conservative mode, a 2-of-3 vote in solid mode (robust where a mesh is
 * not watertight: a hole spoils the columns of one axis through it, rarely two).
 *
 * In solid mode the input is checked up front (CheckClosed): points are
 * welded by coordinates and edges shared by an odd number of triangles (open
 * edges: holes, cracks) or by more than two (non-manifold) are counted and
 * named in a warning; parity is undefined for an open mesh. With FillRule
 * NonZero or Winding its connected components are counted with their
 * orientation (GetNumberOfComponents() and the counts beside it):
 * inconsistently oriented ones are made consistent (each patch takes the
 * orientation of the majority of its area) and named in a warning, and a
 * closed component that faces inward
 * everywhere and does not lie inside the others is reversed before voxelizing (a
 * flipped STL still fills; both backends see the reversed triangles), with a
 * warning.
 *
 * GridType Adaptive (the paper's deformed grid): the (u, v) columns are the
 * uniform grid's, but the NS slices of each column are spread evenly between
 * its own near and far depth, the first and last crossing of its center line
 * with the surface, so every bit lands inside the object's depth range:
 * slice k of column c covers near_c + [k, k + 1) h_c, h_c = (far_c - near_c) /
 * NS (the far crossing lands in the last slice). ModelBounds along the slicing
 * axis then only place empty columns. Surface and solid keep their meaning on
 * these slices; conservative mode and FuseAxes are refused. Output 0 holds the
 * occupancy in index space (voxel (i, j, k) is slice k of its column) with
 * field data "ColumnNear" and "ColumnFar" (nu nv doubles, u fastest, world
 * coordinates; empty columns get the grid's bounds); output 2 is a
 * vtkStructuredGrid of the voxel centers at their true positions with the
 * same "Occupancy" point scalars and field data (GenerateAdaptiveGrid). The
 * volume inside is sum_c count_c h_c times the column's cross-section area.
 *
 * Bounds default to the input's bounds grown by one voxel on every side, so
 * nothing touches the border (BoundsPadding; 0 for tight bounds); user bounds clip what lies
 * outside. All grid arithmetic is done in double. Bad input (NaN or infinite coordinates,
 * non-positive dims, a grid larger than this machine's memory) is refused with
 * an error before anything is allocated; empty input gives an empty volume
 * and a warning.
 *
 * Streaming (update extents and pieces): output 0 honours the update
 * extent requested downstream (vtkImageDataStreamer, vtkXMLImageDataWriter
 * with SetNumberOfPieces, vtkXMLPImageDataWriter, ParaView's and pvbatch's
 * piece requests: RequestInformation sets CAN_PRODUCE_SUB_EXTENT, so the
 * executive turns piece p of n into an extent with vtkExtentTranslator,
 * BLOCK_MODE unless the request gives another split). Only the voxels of
 * that extent are computed: the GPU draws only the tiles and slice passes
 * that meet it, the exact backend visits only its columns; both still count
 * every crossing beneath the extent's slices, so the piece equals the same
 * sub-box of the whole volume bit for bit, in every mode, fill rule and
 * axis, with FuseAxes too. The output's extent is the piece's (origin and
 * spacing are the whole grid's); GetComputedExtent() tells what was
 * computed, and NumberOfOccupiedVoxels and SolidVolume count that extent.
 * The input is always requested whole (piece 0 of 1): every piece needs the
 * whole scene. A piece repeats the work an update does on the whole scene
 * (triangulation, solid mode's closed-surface check, the GPU upload, every
 * triangle's setup in each pass drawn, cut to the piece by the scissor
 * test), plus its own voxels: docs/benchmark-streaming.md measures 8 pieces
 * of 512^3 against the whole. Two outputs are whole by nature and make every
 * request compute the whole extent: the packed slicemap (GeneratePackedSlicemap;
 * its consumers, the render passes, read whole columns) and the adaptive grid
 * (GridType Adaptive: output 0's ColumnNear/ColumnFar and output 2 describe
 * every column); so does a tile sink (SetTileSink), which takes the whole
 * grid. An empty update extent gives an empty output.
 *
 * Progress and interruption: a long update reports progress (ProgressEvent)
 * after every GPU tile and slice pass, and after each of about 32 chunks of
 * the exact backend's rows or triangles. An observer that sets AbortExecute
 * stops it at the next one: the update then fails with an error naming the
 * abort, leaves the outputs empty and restores the GL state.
 *
 * Defaults, the same for every entry point (C++, slicemap.simple,
 * slicemap.pyvista, the command line, ParaView's Voxelize): Mode Auto (solid
 * for a closed mesh, conservative for an open one, decided from the
 * triangles of each update: see GetResolvedMode()), FillRule NonZero, and
 * Dimensions from LongestDimension (256 voxels along the longest side of the
 * bounds, cubic voxels: see GetResolvedDimensions()). Setting Dimensions,
 * Mode or FillRule gives any other grid or mode (128^3, surface and parity
 * were the filters' defaults before).
 *
 * Backends. The slicemap itself is computed by a backend object
 * (vtkSlicemapBackend, SetSlicemapBackend()): this class does everything
 * around it (grid, input checks, triangulation, FuseAxes, pieces, tiles,
 * outputs, statistics) and is a complete filter given any backend:
 *
 * @code
 * vtkNew<vtkSlicemapVoxelizerBase> voxelizer;
 * voxelizer->SetSlicemapBackend(vtkNew<vtkSlicemapExactBackend>());
 * @endcode
 *
 * Without one an update fails with an error. The backend's progress, abort,
 * stage times and messages are this filter's (see vtkSlicemapBackend::Host),
 * and its modification time is part of this filter's. The subclasses are
 * this filter with a backend of their own, made in their constructor, and
 * that backend's options as their own: vtkSlicemapVoxelizer (a
 * vtkSlicemapGPUBackend), vtkSlicemapExactVoxelizer (a
 * vtkSlicemapExactBackend) and vtkSlicemapAutoVoxelizer (either, chosen at
 * each update). They keep their own backend even when another is set with
 * SetSlicemapBackend() (which they do not expect): their forwarded options
 * then set the backend they made, not the one that runs.
 *
 * @sa vtkSlicemapBackend vtkSlicemapVoxelizer vtkSlicemapExactVoxelizer vtkVoxelModeller
 */
#ifndef vtkSlicemapVoxelizerBase_h
#define vtkSlicemapVoxelizerBase_h

#include "vtkFiltersSlicemapCoreModule.h" // for export macro
#include "vtkImageAlgorithm.h"
#include "vtkSlicemapModes.h" // for vtkSlicemapModes
#include "vtkSmartPointer.h"  // for vtkSmartPointer

#include <cstdint>    // for uint32_t
#include <functional> // for std::function
#include <memory>     // for std::unique_ptr
#include <string>     // for std::string
#include <utility>    // for std::pair
#include <vector>     // for std::vector

class vtkCompositeDataSet;
class vtkDataArray;
class vtkDataObject;
class vtkIdTypeArray;
class vtkPoints;
class vtkSlicemapBackend;
class vtkSlicemapBoundaryWinding;
class vtkStructuredGrid;
class vtkPolyData;
class vtkSlicemapGrid;
namespace vtkSlicemapComponents
{
struct EdgeSurvey;
}
namespace vtkSlicemapLabelOverlap
{
struct Solid;
}
class vtkSlicemapOccupancyAllocation;
class vtkSlicemapTileSink;
class vtkSlicemapValueStreaming;
class vtkSlicemapVolumeFraction;
struct vtkSlicemapFractionPart;
class vtkStringArray;
class vtkUnsignedCharArray;
class vtkUnsignedIntArray;

class VTKFILTERSSLICEMAPCORE_EXPORT vtkSlicemapVoxelizerBase : public vtkImageAlgorithm
{
public:
  static vtkSlicemapVoxelizerBase* New();
  vtkTypeMacro(vtkSlicemapVoxelizerBase, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The backend that computes the slicemap (see the class description);
   * none by default here, the subclasses' own in them. Kept alive by the filter.
   */
  void SetSlicemapBackend(vtkSlicemapBackend* backend);
  vtkSlicemapBackend* GetSlicemapBackend();
  ///@}

  /**
   * This filter's modification time and its backend's.
   */
  vtkMTimeType GetMTime() override;

  ///@{
  /**
   * The modes (see Mode), defined once in vtkSlicemapModes for the GPU core
   * and the filters alike.
   */
  static inline const int SURFACE = vtkSlicemapModes::SURFACE;
  static inline const int SOLID = vtkSlicemapModes::SOLID;
  static inline const int CONSERVATIVE = vtkSlicemapModes::CONSERVATIVE;
  ///@}

  /**
   * Mode Auto: the mode chosen from the mesh at each update (see Mode). A
   * filter-level choice, resolved before a backend runs, so it is not one of
   * vtkSlicemapModes (not named AUTO: vtkSlicemapAutoVoxelizer's Backend is).
   */
  static inline const int AUTO_MODE = vtkSlicemapModes::CONSERVATIVE + 1;

  ///@{
  /**
   * Voxels along x, y and z. (0, 0, 0), the default: from LongestDimension
   * and the bounds (see GetResolvedDimensions()). Otherwise each must be
   * positive (any other value with a 0 or a negative one is refused).
   */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  void SetDimensionsToDefault() { this->SetDimensions(0, 0, 0); }
  ///@}

  ///@{
  /**
   * While Dimensions are (0, 0, 0): the voxels along the longest side of the
   * bounds the grid is sized from (default 256; >= 1), with cubic voxels:
   * each other axis gets round(LongestDimension * extent / longest extent)
   * voxels (half to even), at least 1. Those bounds are ModelBounds when
   * given, else the input's points' bounds before BoundsPadding (so that the
   * padding voxels come on top: a 256-voxel side gets 256 voxels over the
   * grown bounds, the mesh spanning 254); bounds without size give
   * LongestDimension on every axis. The whole extent then depends on the
   * input's data: RequestInformation brings the input up to date first
   * (updating what feeds it), so that pieces and writers see the right one.
   */
  vtkSetClampMacro(LongestDimension, int, 1, VTK_INT_MAX);
  vtkGetMacro(LongestDimension, int);
  ///@}

  /**
   * The dimensions the last update used: Dimensions, or those
   * LongestDimension gave for its input; (0, 0, 0) before the first update
   * and after one refused before its grid was known.
   */
  vtkGetVector3Macro(ResolvedDimensions, int);

  ///@{
  /**
   * Grid bounds (xmin, xmax, ymin, ymax, zmin, zmax). When min >= max on every
   * axis (the default) the input's bounds are used, grown by BoundsPadding
   * voxels on each side; on an axis where the input is flat its extent is
   * taken from the largest voxel size of the other axes. min >= max on some
   * axes but not all is an error. Bounds that miss the input give an empty
   * volume and a warning.
   */
  vtkSetVector6Macro(ModelBounds, double);
  vtkGetVector6Macro(ModelBounds, double);
  ///@}

  ///@{
  /**
   * Voxels added on each side of the input's bounds when ModelBounds are not
   * given (default 1, so that nothing touches the border; >= 0). 0 gives the
   * scene's tight bounds, every voxel inside them: then a surface crossing
   * exactly on the upper bound of the slicing axis (a flat top face) lies
   * past the half-open last slice and is not set in surface mode (solid and
   * conservative mode are unaffected). Axes of fewer than 2 * padding + 1
   * voxels keep the input in their middle half.
   */
  vtkSetClampMacro(BoundsPadding, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(BoundsPadding, double);
  ///@}

  ///@{
  /**
   * Surface (OR of crossings), Solid (inside under FillRule, for closed
   * meshes), Conservative (every voxel a triangle touches) or Auto (the
   * default, AUTO_MODE): at each update, Solid when the input's triangles
   * have no open edge (counted as GetNumberOfOpenEdges() counts them, on the
   * triangles the update voxelizes), Conservative otherwise (a solid of an
   * open mesh is undefined) and for an input without triangles. Auto with the
   * adaptive grid refuses an open mesh (conservative mode needs the uniform
   * grid). GetResolvedMode() tells which mode an update used.
   */
  vtkSetClampMacro(Mode, int, SURFACE, AUTO_MODE);
  vtkGetMacro(Mode, int);
  void SetModeToSurface() { this->SetMode(SURFACE); }
  void SetModeToSolid() { this->SetMode(SOLID); }
  void SetModeToConservative() { this->SetMode(CONSERVATIVE); }
  void SetModeToAuto() { this->SetMode(AUTO_MODE); }
  const char* GetModeAsString();
  ///@}

  ///@{
  /**
   * The mode the last update voxelized in (SURFACE, SOLID or CONSERVATIVE):
   * Mode, or the one Auto chose for its input; during an update, until the
   * mesh is examined, Mode; -1 before the first update. As a string: "Solid",
   * "Conservative", "Surface" ("Auto" while undecided, "" before any update).
   */
  vtkGetMacro(ResolvedMode, int);
  const char* GetResolvedModeAsString();
  ///@}

  ///@{
  /**
   * The fill rules of solid mode (see FillRule), defined in vtkSlicemapModes.
   */
  static inline const int PARITY = vtkSlicemapModes::PARITY;
  static inline const int NONZERO = vtkSlicemapModes::NONZERO;
  static inline const int WINDING = vtkSlicemapModes::WINDING;
  ///@}

  ///@{
  /**
   * Which voxel centres solid mode fills: PARITY (the paper's XOR: a
   * centre is inside when its column crosses the surface an odd number of
   * times below it), NONZERO (default; inside when the winding number of the mesh
   * around the centre is not 0: the union of overlapping closed parts, a
   * cavity whose shell faces inward staying empty) or WINDING (inside when
   * the generalized winding number w of Jacobson et al. 2013 has |w| > 1/2:
   * the solid of a mesh with holes, cracks or soup; on a closed mesh exactly
   * NONZERO, at no extra cost; see GetNumberOfBoundaryLoops() for how). All
   * agree on closed meshes without self-overlap. Ignored by surface and
   * conservative mode. NONZERO and WINDING also make inconsistently oriented
   * components consistent (see GetNumberOfFlippedTriangles()) and reverse
   * closed components that face inward and do not lie inside the others (see
   * GetNumberOfReversedComponents()). WINDING on an open mesh needs the
   * uniform grid. The volume of a NONZERO or WINDING solid (GetSolidVolume(),
   * voxels times their volume) is that of the union: vtkMassProperties of the
   * same mesh counts every overlap once per part.
   */
  vtkSetClampMacro(FillRule, int, PARITY, WINDING);
  vtkGetMacro(FillRule, int);
  void SetFillRuleToParity() { this->SetFillRule(PARITY); }
  void SetFillRuleToNonZero() { this->SetFillRule(NONZERO); }
  void SetFillRuleToWinding() { this->SetFillRule(WINDING); }
  const char* GetFillRuleAsString();
  ///@}

  enum GridTypes
  {
    UNIFORM_GRID = 0,
    ADAPTIVE_GRID = 1
  };

  ///@{
  /**
   * Uniform (default) or Adaptive: each column's slices spread between its own
   * near and far crossing (see the class description).
   */
  vtkSetClampMacro(GridType, int, UNIFORM_GRID, ADAPTIVE_GRID);
  vtkGetMacro(GridType, int);
  void SetGridTypeToUniform() { this->SetGridType(UNIFORM_GRID); }
  void SetGridTypeToAdaptive() { this->SetGridType(ADAPTIVE_GRID); }
  const char* GetGridTypeAsString();
  ///@}

  /**
   * Adaptive grid: use these per-column depth ranges (world coordinates along
   * the slicing axis, nu nv tuples each, u fastest; near <= far) instead of
   * the scene's. Crossings outside a column's range land in its first or last
   * slice (surface) or flip from before/after it (solid). nullptr for both
   * (the default) computes them. For comparing backends on the same slices.
   */
  void SetColumnRanges(vtkDataArray* nearDepths, vtkDataArray* farDepths);

  ///@{
  /**
   * Produce the adaptive grid's vtkStructuredGrid on output 2 (default on;
   * adaptive grids only). It costs a float point a voxel.
   */
  vtkSetMacro(GenerateAdaptiveGrid, vtkTypeBool);
  vtkGetMacro(GenerateAdaptiveGrid, vtkTypeBool);
  vtkBooleanMacro(GenerateAdaptiveGrid, vtkTypeBool);
  ///@}

  /**
   * The adaptive grid (output 2): empty unless GridType is Adaptive.
   */
  vtkStructuredGrid* GetAdaptiveOutput();

  ///@{
  /**
   * Voxelize along all three axes and combine (default off): OR for surface
   * and conservative, majority vote (at least 2 of 3) for solid. Costs three
   * slicemaps. SlicingAxis then only sets the layout of the packed output.
   */
  vtkSetMacro(FuseAxes, vtkTypeBool);
  vtkGetMacro(FuseAxes, vtkTypeBool);
  vtkBooleanMacro(FuseAxes, vtkTypeBool);
  ///@}

  ///@{
  /**
   * In solid mode, count open and non-manifold edges before voxelizing and
   * warn when there are any (default on). See GetNumberOfOpenEdges().
   */
  vtkSetMacro(CheckClosed, vtkTypeBool);
  vtkGetMacro(CheckClosed, vtkTypeBool);
  vtkBooleanMacro(CheckClosed, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Edges of the last solid or Auto update's input (points welded by exact
   * coordinates; triangles with a repeated point ignored) shared by an odd
   * number of triangles, and by more than two. -1 when not checked.
   */
  vtkGetMacro(NumberOfOpenEdges, vtkIdType);
  vtkGetMacro(NumberOfNonManifoldEdges, vtkIdType);
  ///@}

  ///@{
  /**
   * Orientation of the last solid update's input, by connected component
   * (triangles sharing a point, as vtkPolyDataConnectivityFilter connects
   * cells; points welded as for the open edges), counted with the fill
   * rules that depend on orientation (NonZero and Winding: see
   * vtkSlicemapModes::NeedsOrientation; parity ignores orientation, and its
   * check stays the cheap open-edge count); -1 when not counted.
   * Inconsistent (as given): some edge is not traversed equally often in each
   * direction by the triangles using it (neighbours disagree on which side is
   * out; the winding number is undefined there). Such a component is repaired
   * before voxelizing (as vtkPolyDataNormals' Consistency): orientation
   * propagates across the edges used by exactly two of its triangles, and each
   * patch so connected takes the orientation of the larger share of its area
   * as given, so a minority of flipped faces is turned back; FlippedTriangles
   * counts the triangles reversed, RepairedComponents the inconsistent
   * components consistent after it. NonOrientable: components with a patch
   * that no flips make consistent (a Moebius-like strip), left as given.
   * Inward (after the repair): closed, consistent and of negative signed
   * volume (facing into what it bounds). Reversed: the inward components that
   * do not lie inside the others (the winding number of the other triangles
   * is 0 at one of their six extreme vertices, lowest and highest along x, y,
   * z: they lie in no other part, or only partly overlap one). Those are parts
   * whose file faces inward, not cavities: they are reversed before
   * voxelizing, so a flipped STL still fills, while an inward shell wholly
   * inside an outward one stays a cavity. Both backends voxelize the same
   * repaired and reversed triangles.
   */
  vtkGetMacro(NumberOfComponents, vtkIdType);
  vtkGetMacro(NumberOfInconsistentComponents, vtkIdType);
  vtkGetMacro(NumberOfRepairedComponents, vtkIdType);
  vtkGetMacro(NumberOfNonOrientableComponents, vtkIdType);
  vtkGetMacro(NumberOfFlippedTriangles, vtkIdType);
  vtkGetMacro(NumberOfInwardComponents, vtkIdType);
  vtkGetMacro(NumberOfReversedComponents, vtkIdType);
  ///@}

  ///@{
  /**
   * The fill rule the last update used: FillRule, or Winding where Mode Auto
   * found an open mesh that encloses a volume (FillRule NonZero or Winding).
   */
  vtkGetMacro(ResolvedFillRule, int);
  const char* GetResolvedFillRuleAsString();
  ///@}

  ///@{
  /**
   * The holes of the last winding solid's input (FillRule Winding, given or
   * resolved; -1 when not computed): the loops its open edges form (an
   * edge a -> b used by more triangles listing a then b than b then a, after
   * the orientation check), each closed by a fan cap around its centroid; the
   * caps' area over the mesh's; and the voxel centres where the caps' own
   * winding number was sampled because it could decide the inside test
   * (near the holes; 0 far from small holes). A mesh whose caps have at least
   * SHEET_CAP_AREA_FRACTION of its area is a sheet (a terrain, a single open
   * patch: w is near 1/2 over much of the grid): Mode Auto keeps it a
   * conservative surface.
   */
  vtkGetMacro(NumberOfBoundaryLoops, vtkIdType);
  vtkGetMacro(CapAreaFraction, double);
  vtkGetMacro(NumberOfWindingSamples, vtkIdType);
  static constexpr double SHEET_CAP_AREA_FRACTION = 0.6;
  ///@}

  ///@{
  /**
   * Label sources (see LabelSource), defined in vtkSlicemapModes.
   */
  static inline const int LABELS_NONE = vtkSlicemapModes::LABELS_NONE;
  static inline const int LABELS_BLOCKS = vtkSlicemapModes::LABELS_BLOCKS;
  static inline const int LABELS_CELL_ARRAY = vtkSlicemapModes::LABELS_CELL_ARRAY;
  static inline const int LABELS_COMPONENTS = vtkSlicemapModes::LABELS_COMPONENTS;
  ///@}

  ///@{
  /**
   * The reductions of AttributeReduction: the mean (default), the maximum or
   * the minimum per component, or the mean weighted by the area of each
   * triangle inside the voxel's box.
   */
  static inline const int ATTRIBUTE_MEAN = 0;
  static inline const int ATTRIBUTE_MAX = 1;
  static inline const int ATTRIBUTE_MIN = 2;
  static inline const int ATTRIBUTE_AREA = 3;
  ///@}

  ///@{
  /**
   * A label volume (default LABELS_NONE: Occupancy only). LABELS_BLOCKS:
   * leaf i of a composite input (every leaf, empty ones too, in the order of
   * vtkDataObjectTreeIterator) is label i + 1, named as GetLeafNames() names
   * it, else "block i+1". LABELS_CELL_ARRAY: the
   * integer cell-data array LabelArrayName, values as they are (0: background,
   * not voxelized; negative values and values past VTK_INT_MAX refused), named
   * "NAME VALUE". LABELS_COMPONENTS: the connected components of the
   * triangles (sharing a point, welded by coordinates as the solid check welds),
   * label k for the k-th in order of first triangle, named "component k".
   *
   * Each label's voxels are those of its own triangles alone under Mode and
   * FillRule, on the one grid: one backend run per label over the part of
   * the extent its triangles' bounds reach, so a part's inward cavity is
   * empty of that label only. Mode Auto is resolved per label (a closed part
   * fills even where another part is open; an open part takes the winding
   * rule, a sheet stays a conservative shell); GetResolvedMode() is Solid when
   * some label was. Where labels overlap, OverlapPolicy decides. Output 0 then
   * has the point array "Labels" as its active scalars (vtkUnsignedCharArray
   * when the largest label is at most 255, vtkUnsignedShortArray to 65535,
   * else vtkUnsignedIntArray; 0: background; the type RequestInformation
   * announces for blocks and cell arrays, unsigned char for components, which
   * are counted in RequestData) and "Occupancy" (the union of
   * the labels, 0/1) beside it, and the label table in field data, a tuple a
   * label of the input (those with no voxels too), in label order: LabelIds
   * (int), LabelNames (string), LabelVoxelCounts (vtkIdType: after the
   * overlap policy, in the computed extent), LabelVolumes (double: counts
   * times the voxel volume), and ContestedVoxels (one vtkIdType: voxels
   * claimed by more than one label). Uniform grid only. Into a tile sink that
   * AcceptsLabels() (a .vdb label grid written from tiles) the labels go in
   * slabs of z-slices, never the whole dense volume (only each label's packed
   * solid), and output 0 keeps only the geometry and the label table.
   * FuseAxes, pieces and slabs give the same Labels as a whole update.
   */
  vtkSetClampMacro(LabelSource, int, LABELS_NONE, LABELS_COMPONENTS);
  /**
   * The names LABELS_BLOCKS gives the leaves of `input` (in traversal order,
   * empty leaves too) into `names` (cleared): a leaf's vtkCompositeDataSet::NAME(),
   * else the names of its named ancestors joined by "/" (vtkGLTFReader names
   * nodes and meshes, not primitives: "Node_0/Mesh_0"), else "" (a label
   * "block i+1"). A vtkPolyData input is one leaf.
   */
  static void GetLeafNames(vtkDataObject* input, vtkStringArray* names);
  vtkGetMacro(LabelSource, int);
  void SetLabelSourceToNone() { this->SetLabelSource(LABELS_NONE); }
  void SetLabelSourceToBlocks() { this->SetLabelSource(LABELS_BLOCKS); }
  void SetLabelSourceToCellArray() { this->SetLabelSource(LABELS_CELL_ARRAY); }
  void SetLabelSourceToComponents() { this->SetLabelSource(LABELS_COMPONENTS); }
  ///@}

  ///@{
  /**
   * The integer cell-data array of LABELS_CELL_ARRAY (default none).
   */
  vtkSetStringMacro(LabelArrayName);
  vtkGetStringMacro(LabelArrayName);
  ///@}

  ///@{
  /**
   * Overlap policies (see OverlapPolicy), defined in vtkSlicemapModes.
   */
  static inline const int OVERLAP_LAST = vtkSlicemapModes::OVERLAP_LAST;
  static inline const int OVERLAP_FIRST = vtkSlicemapModes::OVERLAP_FIRST;
  static inline const int OVERLAP_SMALLEST = vtkSlicemapModes::OVERLAP_SMALLEST;
  static inline const int OVERLAP_PRIORITY = vtkSlicemapModes::OVERLAP_PRIORITY;
  ///@}

  ///@{
  /**
   * Which label a voxel claimed by several labels gets: OVERLAP_LAST (default:
   * the larger label id), OVERLAP_FIRST (the smaller), OVERLAP_SMALLEST (the
   * label whose own solid, over the whole grid, has the fewest voxels: thin
   * structures survive; equal counts as LAST), OVERLAP_PRIORITY (LabelPriority,
   * highest first; labels not listed rank below the listed ones, among
   * themselves as LAST; a listed label the input lacks is refused).
   */
  vtkSetClampMacro(OverlapPolicy, int, OVERLAP_LAST, OVERLAP_PRIORITY);
  vtkGetMacro(OverlapPolicy, int);
  void SetOverlapPolicyToLast() { this->SetOverlapPolicy(OVERLAP_LAST); }
  void SetOverlapPolicyToFirst() { this->SetOverlapPolicy(OVERLAP_FIRST); }
  void SetOverlapPolicyToSmallest() { this->SetOverlapPolicy(OVERLAP_SMALLEST); }
  void SetOverlapPolicyToPriority() { this->SetOverlapPolicy(OVERLAP_PRIORITY); }
  void SetLabelPriority(vtkIdTypeArray* labels);
  void AddLabelPriority(vtkIdType label);
  void RemoveAllLabelPriorities();
  ///@}

  ///@{
  /**
   * The label table's size and the voxels claimed by more than one label,
   * from the last update (0 without labels).
   */
  vtkGetMacro(NumberOfLabels, vtkIdType);
  vtkGetMacro(NumberOfContestedVoxels, vtkIdType);
  ///@}

  ///@{
  /**
   * Surface attributes (vtkSlicemapAttributeRule.cxx): point or cell data
   * arrays of the input (colours, scalars, vectors) carried into the voxels
   * of its conservative shell, those whose closed box some triangle touches,
   * whatever Mode voxelizes (and independently of the backend: the shell is
   * computed here, in double, as the exact backend's conservative mode
   * defines it). Output 0 gets one point-data array per name, of the same
   * name and components: unsigned char for unsigned char colours (3 or 4
   * components, rounded), float otherwise. A voxel's value reduces those of
   * the triangles touching it (AttributeReduction): a cell array gives each
   * triangle its cell's tuple (the triangles of a polygon or strip share
   * it); a point array its barycentric interpolation at the triangle's
   * closest point to the voxel centre. Voxels off the shell get
   * AttributeFillValue (default 0; rounded and clamped to [0, 255] for
   * colours). A name is looked up in the point data first, then the cell
   * data; a missing or non-numeric array is an error listing the arrays
   * there are. Uniform grid only; not with a TileSink; pieces compute their
   * extent's voxels only.
   */
  void AddAttributeArray(const char* name);
  void RemoveAllAttributeArrays();
  int GetNumberOfAttributeArrays();
  const char* GetAttributeArray(int i);
  vtkSetClampMacro(AttributeReduction, int, ATTRIBUTE_MEAN, ATTRIBUTE_AREA);
  vtkGetMacro(AttributeReduction, int);
  void SetAttributeReductionToMean() { this->SetAttributeReduction(ATTRIBUTE_MEAN); }
  void SetAttributeReductionToMax() { this->SetAttributeReduction(ATTRIBUTE_MAX); }
  void SetAttributeReductionToMin() { this->SetAttributeReduction(ATTRIBUTE_MIN); }
  void SetAttributeReductionToArea() { this->SetAttributeReduction(ATTRIBUTE_AREA); }
  const char* GetAttributeReductionAsString();
  vtkSetMacro(AttributeFillValue, double);
  vtkGetMacro(AttributeFillValue, double);
  ///@}

  ///@{
  /**
   * Volume fractions (vtkSlicemapFractionRule.cxx; default off): output 0
   * gains the float point-data array "VolumeFraction", the fraction of each
   * voxel's closed box inside the solid under the fill rule (Parity, NonZero;
   * Winding is NonZero on the closed meshes this takes), exact up to
   * rounding: 0 or 1 exactly where no triangle meets the box, in [0, 1]
   * everywhere. It is computed from the triangles alone (a sweep along z,
   * see vtkSlicemapVolumeFraction), so every backend gives the same values;
   * the solid's voxels are not used. Overlapping and self-intersecting parts
   * are handled (the union under NonZero); coplanar overlapping faces are
   * not. Solid mode (Mode Solid, or Auto on a closed mesh), uniform grid,
   * closed meshes only: an open mesh, surface or conservative mode and the
   * adaptive grid are refused with an error. A TileSink that
   * takes VolumeFraction (a .vdb fog grid of fractions) gets them tile by
   * tile; one that takes bits gets no fractions. Pieces
   * compute their extent's voxels.
   *
   * With labels (LabelSource; each label's part closed, else refused naming
   * it; a dense output, not a TileSink) VolumeFraction is the fraction of
   * the voxel's label: of that label's own part (its own solid under the fill
   * rule, the part alone, as Labels is) where Labels is not 0, so that a
   * contested voxel has its winner's fraction, not the union's; where Labels
   * is 0 (the centre in no part) that of the whole input, the array the same
   * input gives without labels (the union of the parts under NonZero, and
   * under Parity where they do not overlap). One label gives the unlabelled
   * array (to rounding); shell voxels outside every part keep their partial
   * volume. Each
   * part is swept alone over its block of the extent, so the cost is about
   * one sweep of the whole mesh, plus one for the label-0 voxels that two
   * parts reach, if any (of the triangles near them, or of the whole input
   * over their bounds; a voxel only one part reaches has that part's
   * fraction: its box meets no other part). The label table gains
   * LabelFractionVolumes: each part's own volume within the extent, exact
   * (parts overlapping or not), where LabelVolumes counts voxels.
   *
   * GetFractionVolume(): the fractions'
   * sum times the voxel volume, in double (-1 when not computed);
   * VolumeFractionPrecision: vtkAlgorithm::SINGLE_PRECISION (default, a
   * float array) or DOUBLE_PRECISION (a double array, the values as computed);
   * GetNumberOfCrossingTriangles(): the triangles found crossing others.
   */
  vtkSetMacro(GenerateVolumeFraction, vtkTypeBool);
  vtkGetMacro(GenerateVolumeFraction, vtkTypeBool);
  vtkBooleanMacro(GenerateVolumeFraction, vtkTypeBool);
  vtkSetClampMacro(
    VolumeFractionPrecision, int, vtkAlgorithm::SINGLE_PRECISION, vtkAlgorithm::DOUBLE_PRECISION);
  vtkGetMacro(VolumeFractionPrecision, int);
  vtkGetMacro(FractionVolume, double);
  vtkGetMacro(NumberOfCrossingTriangles, vtkIdType);
  ///@}

  ///@{
  /**
   * Signed distance (vtkSlicemapDistanceRule.cxx; default off): output 0
   * gets the float point-data array "SignedDistance", the Euclidean distance
   * in world units from each voxel centre to the nearest input triangle,
   * negative exactly where Occupancy is set (its sign is the solid's, never
   * recomputed; a centre on the surface is 0, -0 when inside). Exact (double,
   * point-triangle) for every voxel nearer than DistanceBand * h, clamped to
   * +/- DistanceBand * h beyond, h being the grid's largest spacing (its
   * voxel size when cubic). DistanceBand (default 3 voxels) must be > 0 and
   * at most the grid's diagonal in voxels of h; SetDistanceBandToAll()
   * (an infinite band) gives the whole grid: exact within 3 voxels, beyond
   * that the exact distance to a nearest triangle propagated from the
   * neighbours (see vtkSlicemapSignedDistance). The sign needs a solid:
   * Mode Surface and Conservative are refused, as is Mode Auto where it
   * chooses conservative (an open sheet, or parity on an open mesh); an open
   * mesh under the winding rule takes the winding solid's sign (the zero
   * level then closes the holes as the winding solid does, while the distance
   * is to the triangles only, not the caps). Uniform grid only; not with labels or a
   * TileSink (refused with an error); pieces compute their extent's voxels,
   * with the triangles of the whole input. NumberOfBandVoxels: the voxels of
   * the last update nearer than the band's half-width (all, for the whole
   * grid).
   */
  vtkSetMacro(GenerateSignedDistance, vtkTypeBool);
  vtkGetMacro(GenerateSignedDistance, vtkTypeBool);
  vtkBooleanMacro(GenerateSignedDistance, vtkTypeBool);
  vtkSetMacro(DistanceBand, double);
  vtkGetMacro(DistanceBand, double);
  void SetDistanceBandToAll();
  bool GetDistanceBandIsAll();
  vtkGetMacro(NumberOfBandVoxels, vtkIdType);
  ///@}

  ///@{
  /**
   * Slicing (column) axis: 0 x, 1 y, 2 z (default).
   */
  vtkSetClampMacro(SlicingAxis, int, 0, 2);
  vtkGetMacro(SlicingAxis, int);
  void SetSlicingAxisToX() { this->SetSlicingAxis(0); }
  void SetSlicingAxisToY() { this->SetSlicingAxis(1); }
  void SetSlicingAxisToZ() { this->SetSlicingAxis(2); }
  ///@}

  ///@{
  /**
   * Produce the unsigned char "Occupancy" volume on output 0 (default on).
   * Turn off when only the packed slicemap (output 1) is wanted.
   */
  vtkSetMacro(GenerateOccupancy, vtkTypeBool);
  vtkGetMacro(GenerateOccupancy, vtkTypeBool);
  vtkBooleanMacro(GenerateOccupancy, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Produce the packed slicemap on output 1 (default off).
   */
  vtkSetMacro(GeneratePackedSlicemap, vtkTypeBool);
  vtkGetMacro(GeneratePackedSlicemap, vtkTypeBool);
  vtkBooleanMacro(GeneratePackedSlicemap, vtkTypeBool);
  ///@}

  /**
   * The packed slicemap (output 1).
   */
  vtkImageData* GetPackedOutput();

  ///@{
  /**
   * Seconds spent in each stage of the last update, in order. Every backend
   * reports "voxelize": everything from the input polydata to the finished
   * output, context creation excluded; the others are backend stages
   * (for the GPU: context, upload, render, readback, unpack). A label
   * volume's small parts run side by side on the exact backend: their
   * stages add up the seconds of every thread, and may exceed "voxelize".
   */
  int GetNumberOfStages() { return static_cast<int>(this->Stages.size()); }
  const char* GetStageName(int i);
  double GetStageSeconds(int i);
  double GetStageSeconds(const char* name);
  ///@}

  /**
   * The voxels the last update computed (inclusive extent): the whole
   * extent, or the update extent requested downstream (see the class
   * description); empty (min > max) when that was empty or the update failed.
   */
  vtkGetVector6Macro(ComputedExtent, int);

  ///@{
  /**
   * Triangles voxelized, and voxels set (in ComputedExtent), by the last update.
   */
  vtkGetMacro(NumberOfTriangles, vtkIdType);
  vtkGetMacro(NumberOfOccupiedVoxels, vtkIdType);
  ///@}

  /**
   * Volume inside, from the last solid update: the solid voxels times the
   * voxel volume (uniform grid), or the sum over columns of their solid
   * slices times the column's slice thickness and cross-section (adaptive
   * grid). For a guaranteed bracket see `slicemap volume`. -1 after a
   * surface or conservative update.
   */
  vtkGetMacro(SolidVolume, double);

  /**
   * The grid of the last update (bounds resolved).
   */
  void GetGridBounds(double bounds[6]);

#ifndef __VTK_WRAP__
  ///@{
  /**
   * Send the packed slicemap tile by tile to `sink` instead of producing
   * outputs 0 and 1 (default none; not owned; uniform grid only). Output 0
   * then has the grid's extent, origin and spacing but no scalars; the
   * statistics are kept. A backend that voxelizes column tiles (the GPU
   * filter on one axis; the exact one in bands of rows, except with FuseAxes
   * or UseSideOfTriangleMesh) holds one tile's words at a time, within the
   * sink's MaximumTileWords, so that neither the dense volume nor the whole
   * packed slicemap is allocated; otherwise the packed slicemap is computed,
   * then handed over as one tile. Labels go as slabs of values instead
   * (vtkSlicemapTileSink::AddLabels). The whole grid is sent: while a sink is set, output
   * 0 offers no sub-extents and an update extent is ignored. Progress and
   * AbortExecute work as without a sink (ProgressEvent after each GPU tile
   * pass; an abort fails the update before the next tile is sent).
   * vtkSlicemapOpenVDBWriter sets this on the voxelizer it is connected to.
   */
  void SetTileSink(vtkSlicemapTileSink* sink);
  vtkSlicemapTileSink* GetTileSink()
  {
    return this->TileSink;
  }
  ///@}
#endif

protected:
  vtkSlicemapVoxelizerBase();
  ~vtkSlicemapVoxelizerBase() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * A backend's progress, `done` in [0, 1] of its slicemap (one axis's; the
   * base maps it into the update's progress and the axes of FuseAxes).
   * False when AbortExecute is set: the backend stops and returns false.
   */
  bool ReportProgress(double done);

  /**
   * The block `extent` of the slicemap (layout grid.SubGrid(extent)): the
   * backend's ComputeSlicemap() on the grid's axis, or on all three combined
   * (FuseAxes).
   */
  bool ComputeFusedSlicemap(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], uint32_t* planes);

  /**
   * The adaptive grid's geometry (voxel centers at their columns' depths)
   * with `occupancy` as point scalars.
   */
  void BuildAdaptiveGrid(const vtkSlicemapGrid& grid, const std::vector<double>& nearDepths,
    const std::vector<double>& farDepths, vtkDataArray* occupancy, vtkStructuredGrid* output);

  /**
   * Count open and non-manifold edges (welding points by coordinates when the
   * ids alone leave edges open; warn when CheckClosed); with FillRule NonZero
   * or Winding also the components and their orientation, repairing (in
   * place) the inconsistent ones and reversing the closed components that face
   * inward and do not lie inside the others. `counted`:
   * the edges as Mode Auto counted them on these triangles (not counted
   * again), with the welded ids it used (empty: none needed).
   */
  void CheckSurface(vtkPoints* points, std::vector<vtkIdType>& triangles,
    const vtkSlicemapComponents::EdgeSurvey* counted = nullptr);

  /// Warn of repaired, inconsistent and reversed components (after CheckSurface).
  void WarnOrientation();

  /**
   * Seconds excluded from "voxelize" (creating a GL context, for instance).
   * A stage added twice (FuseAxes) accumulates.
   */
  void AddStage(const char* name, double seconds, bool excludeFromTotal = false);

  /**
   * Resolve the grid for this input; false (with `error` set) when it is unusable.
   */
  bool ResolveGrid(vtkPolyData* input, vtkSlicemapGrid& grid, std::string& error);

  int Dimensions[3];
  int LongestDimension;
  int ResolvedDimensions[3] = { 0, 0, 0 };
  double ModelBounds[6];
  double BoundsPadding;
  int Mode;
  int ResolvedMode = -1;
  int FillRule;
  int ResolvedFillRule = -1;
  int SlicingAxis;
  vtkTypeBool GenerateOccupancy;
  vtkTypeBool GeneratePackedSlicemap;
  vtkTypeBool FuseAxes;
  vtkTypeBool CheckClosed;
  int GridType;
  vtkTypeBool GenerateAdaptiveGrid;
  vtkSmartPointer<vtkDataArray> ColumnNear;
  vtkSmartPointer<vtkDataArray> ColumnFar;
  vtkIdType NumberOfOpenEdges = -1;
  vtkIdType NumberOfNonManifoldEdges = -1;
  vtkIdType NumberOfComponents = -1;
  vtkIdType NumberOfInconsistentComponents = -1;
  vtkIdType NumberOfRepairedComponents = -1;
  vtkIdType NumberOfNonOrientableComponents = -1;
  vtkIdType NumberOfFlippedTriangles = -1;
  vtkIdType NumberOfInwardComponents = -1;
  vtkIdType NumberOfReversedComponents = -1;
  vtkIdType NumberOfBoundaryLoops = -1;
  double CapAreaFraction = -1.0;
  vtkIdType NumberOfWindingSamples = -1;
  std::unique_ptr<vtkSlicemapBoundaryWinding> BoundaryWinding; // this update's, or none
  std::vector<vtkIdType> WeldedIds;      // the ids CheckSurface welded by coordinates, if it did
  std::vector<vtkIdType> BoundaryPoints; // CheckSurface's: where the open edges may be
  vtkIdType NumberOfTriangles = 0;
  vtkIdType NumberOfOccupiedVoxels = 0;
  double SolidVolume = -1.0;
  double GridBounds[6] = { 0, 0, 0, 0, 0, 0 };
  std::vector<std::pair<std::string, double>> Stages;
  double ExcludedSeconds = 0;
  vtkSlicemapTileSink* TileSink = nullptr;
  vtkSmartPointer<vtkSlicemapBackend> SlicemapBackend;
  std::vector<std::string> AttributeArrays;
  // the cell data of ExtractTriangles' surface that names each triangle's input cell
  static constexpr const char* SOURCE_CELLS_ARRAY_NAME = "vtkSlicemapSourceCells";
  int AttributeReduction = ATTRIBUTE_MEAN;
  double AttributeFillValue = 0.0;
  double AttributeBytesPerVoxel = 0.0; // the output arrays', for the memory check
  vtkTypeBool GenerateSignedDistance = 0;
  double DistanceBand = 3.0;
  double DistanceBytesPerVoxel = 0.0; // its arrays', for the memory check
  vtkIdType NumberOfBandVoxels = 0;
  int ComputedExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int LabelSource = LABELS_NONE;
  char* LabelArrayName = nullptr;
  int OverlapPolicy = OVERLAP_LAST;
  std::vector<vtkIdType> LabelPriority;
  vtkIdType NumberOfLabels = 0;
  vtkIdType NumberOfContestedVoxels = 0;
  vtkTypeBool GenerateVolumeFraction = 0;
  int VolumeFractionPrecision = vtkAlgorithm::SINGLE_PRECISION;
  double FractionVolume = -1.0;
  vtkIdType NumberOfCrossingTriangles = -1;
  double ProgressStart = 0.0; // the span of the update's progress that
  double ProgressSpan = 1.0;  // ReportProgress() fills

private:
  ///@{
  /**
   * RequestData's phases, in order. The checks report their error and return
   * false before anything is allocated.
   */
  void ResetStatistics();
  bool ValidateInput(vtkPolyData* input, vtkSlicemapGrid& grid);
  // ResolvedMode and ResolvedFillRule for these triangles (Mode Auto counts
  // their edges), then the solid check and the winding rule's caps
  // (PrepareWinding); a warning when there are none; false (with an error)
  // when the mode chosen cannot be used.
  bool ResolveMode(vtkSmartPointer<vtkPoints>& points, std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6]);
  // The winding solid of an open mesh (vtkSlicemapWindingRule.cxx): its caps
  // appended to `points` (a copy) and `triangles`, the caps' winding number
  // sampled over `extent`; Mode Auto turns a sheet conservative. `counted`:
  // the edges Mode Auto counted (their welded ids). False (with an error)
  // when it cannot be used.
  bool PrepareWinding(vtkSmartPointer<vtkPoints>& points, std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6],
    const vtkSlicemapComponents::EdgeSurvey* counted);
  // The solid input's check (CheckSurface), timed as the "check" stage.
  void CheckSolidInput(vtkPoints* points, std::vector<vtkIdType>& triangles,
    const vtkSlicemapComponents::EdgeSurvey* counted);
  bool CanProduceSubExtent() const;
  void RequestedExtent(
    const vtkSlicemapGrid& grid, vtkInformationVector* outputVector, int extent[6]) const;
  bool ComputeBlock(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], uint32_t* planes);
  bool ValidateAdaptiveOptions(const vtkSlicemapGrid& grid);
  bool ValidateGridSize(const vtkSlicemapGrid& block);
  // The bytes a dense update of `grid` holds at once (`fused`: FuseAxes'),
  // what they are written to `what`.
  double DenseBytesNeeded(const vtkSlicemapGrid& grid, double fused, std::ostream& what);
  void WarnIfGridMissesInput(vtkPoints* points, const vtkSlicemapGrid& grid);
  // The input's triangles; with `cellLabels` (an array of the input's cells)
  // each triangle's value of it in `triangleLabels`.
  void ExtractTriangles(vtkPolyData* input, vtkSmartPointer<vtkPolyData>& surface,
    std::vector<vtkIdType>& triangles, vtkDataArray* cellLabels = nullptr,
    std::vector<vtkIdType>* triangleLabels = nullptr);
  ///@{
  /**
   * Surface attributes (vtkSlicemapAttributeRule.cxx): the requested arrays
   * and options checked (false with an error), and the arrays added to
   * `output` over `extent` (the first NumberOfTriangles `triangles` of
   * `surface`, ExtractTriangles' own).
   */
  bool ValidateAttributes(vtkPolyData* input);
  void AddAttributes(vtkPolyData* input, vtkPolyData* surface,
    const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
    vtkImageData* output);
  ///@}
  ///@{
  /**
   * Volume fractions (vtkSlicemapFractionRule.cxx): the options checked
   * before anything is allocated, the mesh checked once its mode is
   * resolved (closed, solid), and the array added to `output` over `extent`
   * (false with an error when refused).
   */
  bool ValidateFraction();
  bool CheckFractionMesh(
    vtkPoints* points, const std::vector<vtkIdType>& triangles, vtkIdType label = 0);
  void AddVolumeFraction(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], vtkImageData* output);
  // `fraction` prepared for the update's triangles and fill rule (dense or tiles)
  void PrepareFraction(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, vtkSlicemapVolumeFraction& fraction);
  // labels: each label's part checked and kept as ComputeLabel left it
  // (`part`, its Label set), and the fractions of the label each voxel has
  // (the whole input's where it has none) added with the table's
  // LabelFractionVolumes
  bool KeepFractionPart(
    vtkPoints* points, const std::vector<vtkIdType>& triangles, vtkSlicemapFractionPart& part);
  void AddLabelFractions(const std::vector<vtkSlicemapFractionPart>& parts,
    const std::vector<vtkSlicemapLabelOverlap::Solid>& solids, const vtkSlicemapGrid& grid,
    const int extent[6], vtkImageData* output);
  // the background voxels (label 0) the parts reach (index, fraction; sorted
  // here) into `fractions`: their sum
  double SettleBackground(const std::vector<vtkSlicemapFractionPart>& parts,
    const vtkSlicemapGrid& grid, const int extent[6],
    std::vector<std::pair<vtkIdType, double>>& background, vtkDataArray* fractions);
  int FractionFillRule() const;
  void WarnFractionRange(vtkIdType outOfRange);
  ///@}
  ///@{
  /**
   * Signed distance (vtkSlicemapDistanceRule.cxx): the options checked
   * against the grid (false with an error), the mode resolved checked
   * (after ResolveMode), and the array added to `output` over `extent` with
   * the sign of its Occupancy, else of the block's `words` (the first
   * NumberOfTriangles `triangles` of `surface`).
   */
  bool ValidateDistance(const vtkSlicemapGrid& grid);
  bool CheckDistanceMode();
  void AddSignedDistance(vtkPolyData* surface, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], const uint32_t* words, vtkImageData* output);
  ///@}
  bool ComputePlanes(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], uint32_t* words,
    std::vector<double>& nearDepths, std::vector<double>& farDepths);
  void ComputeStatistics(const vtkSlicemapGrid& grid, const uint32_t* words,
    const std::vector<double>& nearDepths, const std::vector<double>& farDepths);
  void FillOutputs(const vtkSlicemapGrid& grid, const int extent[6], vtkUnsignedIntArray* planes,
    const std::vector<double>& nearDepths, const std::vector<double>& farDepths,
    vtkUnsignedCharArray* occupancy, vtkInformationVector* outputVector);
  ///@{
  /**
   * Label volumes (vtkSlicemapLabelRule.cxx). InputSurface: the input as one
   * surface (a composite's leaves appended; with LABELS_BLOCKS each cell's
   * leaf as the cell array LabelCellArray, and BlockNames); nullptr with an
   * error when it is neither; a composite's appended surface is made once an update
   * (`keep`: RequestInformation's, taken by RequestData). ValidateLabels: the options labels cannot
   * take. LabelTable: each cell's label array (none for components) and the table's ids and names.
   * ComputeLabels: each label's voxels (ComputeLabel: one backend run over its own triangles' part
   * of the extent) combined by OverlapPolicy into the outputs (FillLabelOutputs) or the TileSink
   * (StreamLabels: slab by slab), the update finished (FinishUpdate from `updateStart`). False
   * with an error when they fail. AnnouncedScalarType: output 0's scalar type for
   * RequestInformation (that of Labels by blocks or a cell array, else unsigned char).
   * BlocksLacking: for an error about array `name` missing from a composite input's
   * surface, the blocks that have it and those that do not (empty when it is on none).
   */
  static const char* const LabelCellArray;
  vtkSmartPointer<vtkPolyData> InputSurface(vtkDataObject* input, bool keep);
  bool ValidateLabels(vtkPolyData* input);
  bool LabelTable(vtkPolyData* input, vtkSmartPointer<vtkDataArray>& cellLabels,
    std::vector<vtkIdType>& ids, std::vector<std::string>& names);
  bool ComputeLabels(vtkPolyData* input, const vtkSlicemapGrid& grid, const int extent[6],
    vtkInformationVector* outputVector, vtkSlicemapOccupancyAllocation& occupancy,
    double updateStart);
  bool ComputeLabel(vtkSmartPointer<vtkPoints> points, std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], std::vector<uint32_t>& planes);
  void ComponentLabels(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    std::vector<vtkIdType>& labels, std::vector<vtkIdType>& ids, std::vector<std::string>& names);
  bool CheckPriority(const std::vector<vtkIdType>& ids);
  bool ComputeSolids(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const std::vector<std::vector<vtkIdType>>& groups, const vtkSlicemapGrid& grid,
    const int extent[6], std::vector<vtkSlicemapLabelOverlap::Solid>& solids,
    std::vector<vtkSlicemapFractionPart>& parts);
  class LabelParts; // ComputeSolids' runs (vtkSlicemapLabelSolids.cxx)
  void FillLabelOutputs(const vtkSlicemapGrid& grid, const int extent[6],
    const std::vector<vtkSlicemapLabelOverlap::Solid>& solids, const std::vector<vtkIdType>& ids,
    const std::vector<std::string>& names, vtkInformationVector* outputVector,
    vtkSlicemapOccupancyAllocation& occupancy);
  int AnnouncedScalarType(vtkPolyData* input);
  bool StreamLabels(const vtkSlicemapGrid& grid, const int extent[6],
    const std::vector<vtkSlicemapLabelOverlap::Solid>& solids, const std::vector<vtkIdType>& ids,
    const std::vector<std::string>& names, vtkInformationVector* outputVector);
  std::string BlocksLacking(const char* name) const;
  std::vector<std::string> BlockNames;
  // a composite input's appended leaves: name, and its point and cell arrays' names
  std::vector<std::pair<std::string, std::vector<std::string>>> LeafArrays;
  struct AppendedInput
  {
    vtkSmartPointer<vtkPolyData> Surface;
    vtkDataObject* Of = nullptr;
    vtkMTimeType Time = 0;
    int LabelSource = -1;
    std::vector<std::string> BlockNames;
    std::vector<std::pair<std::string, std::vector<std::string>>> LeafArrays;
  } Appended; // the surface InputSurface kept for the RequestData that follows
  ///@}
  ///@{
  /**
   * Tiles into the TileSink (vtkSlicemapTileStreaming.cxx): the whole grid
   * through the backend's ComputeSlicemapTiles(), or (FuseAxes) the fused
   * slicemap as one tile; TileBytesHeld() is what either holds at once.
   */
  bool StreamTiles(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, const int extent[6], vtkInformationVector* outputVector);
  /**
   * For a TileSink that takes values (vtkSlicemapTileSink::ValuesName:
   * VolumeFraction, SignedDistance) the adapter that computes them tile by
   * tile into `streaming`; null for one that takes bits. False, with an
   * error, for values this filter is not set to generate.
   */
  bool ValueStreaming(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, std::unique_ptr<vtkSlicemapValueStreaming>& streaming);
  bool ComputeSlicemapTiles(vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const vtkSlicemapGrid& grid, vtkSlicemapTileSink* sink);
  double TileBytesHeld(const vtkSlicemapGrid& grid, vtkIdType maximumTileWords);
  ///@}
  class BackendHost;
  /**
   * `work` on the backend (ValidateInput() refuses an update without one)
   * inside its run (vtkSlicemapBackend::BeginRun: this filter its host, with
   * this Mode and FillRule); what `work` returns.
   */
  bool RunBackend(const std::function<bool(vtkSlicemapBackend&)>& work);
  // The update's last stage time and progress; true.
  bool FinishUpdate(double start);
  void SetOutputGeometry(
    const vtkSlicemapGrid& grid, const int extent[6], vtkInformationVector* outputVector);
  // After a failed computation: the error of an abort (AbortExecute).
  void ReportAbort();
  ///@}

  /**
   * Mode Auto's rule, in one place: the mode and fill rule for a mesh with or
   * without open edges (as GetNumberOfOpenEdges() counts them) that is or
   * is not a sheet, under FillRule `fillRule`. A closed mesh: SOLID with
   * `fillRule`. An open one: SOLID with WINDING (the union of what its open
   * surfaces enclose), unless it is a sheet or `fillRule` is PARITY (which
   * has no solid for open meshes): CONSERVATIVE. No triangles: CONSERVATIVE.
   */
  static std::pair<int, int> ModeForMesh(bool hasTriangles, bool open, bool sheet, int fillRule);

  vtkSlicemapVoxelizerBase(const vtkSlicemapVoxelizerBase&) = delete;
  void operator=(const vtkSlicemapVoxelizerBase&) = delete;
};

#endif
