// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapModes
 * @brief   The voxelization modes, solid fill rules, label sources and overlap
 *          policies, one definition for every layer.
 *
 * The GPU core (vtkSlicemapGPUVoxelizer) and the filters
 * (vtkSlicemapVoxelizerBase and its subclasses) take a mode as an int; both
 * name these values as their own class constants (SURFACE, SOLID,
 * CONSERVATIVE), so that C++ and Python keep writing
 * vtkSlicemapVoxelizerBase::SOLID. The semantics of each mode are in
 * vtkSlicemapVoxelizerBase.
 *
 * Header only, free of GL, CGAL and the pipeline.
 *
 * @sa vtkSlicemapVoxelizerBase vtkSlicemapGPUVoxelizer
 */
#ifndef vtkSlicemapModes_h
#define vtkSlicemapModes_h

struct vtkSlicemapModes
{
  enum Modes
  {
    SURFACE = 0,
    SOLID = 1,
    CONSERVATIVE = 2
  };
  // Which voxel centres a solid fills (see vtkSlicemapVoxelizerBase::FillRule).
  enum FillRules
  {
    PARITY = 0,
    NONZERO = 1,
    WINDING = 2
  };
  // Whether a fill rule depends on orientation (so the filter checks and
  // repairs it before filling); parity does not.
  static bool NeedsOrientation(int fillRule) { return fillRule != PARITY; }
  // Where a label volume's labels come from (see vtkSlicemapVoxelizerBase::LabelSource).
  enum LabelSources
  {
    LABELS_NONE = 0,
    LABELS_BLOCKS = 1,
    LABELS_CELL_ARRAY = 2,
    LABELS_COMPONENTS = 3
  };
  // Which label a voxel claimed by several gets (see vtkSlicemapVoxelizerBase::OverlapPolicy).
  enum OverlapPolicies
  {
    OVERLAP_LAST = 0,
    OVERLAP_FIRST = 1,
    OVERLAP_SMALLEST = 2,
    OVERLAP_PRIORITY = 3
  };
};

#endif
