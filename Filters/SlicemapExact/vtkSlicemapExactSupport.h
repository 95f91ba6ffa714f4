// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapExactSupport
 * @brief   What the exact backend's translation units share.
 *
 * ChunkedFor() (a loop in chunks with progress between them) and
 * GatherPoints() (points as doubles, permuted to (u, v, axis)), used by the
 * dispatch and tiles (vtkSlicemapExactBackend.cxx), the crossing scans
 * (vtkSlicemapExactParity.cxx) and the Side_of_triangle_mesh path
 * (vtkSlicemapExactSideOfMesh.cxx). Private to FiltersSlicemapExact; no CGAL.
 */
#ifndef vtkSlicemapExactSupport_h
#define vtkSlicemapExactSupport_h

#include "vtkType.h"

#include <algorithm>
#include <vector>

class vtkPoints;

namespace vtkSlicemapExactSupport
{
/**
 * body(begin, end) over [0, n) in about 32 successive chunks (each body
 * threads its chunk), calling `progress(fraction done)` between them on this
 * thread, where observers expect it; false, with the rest skipped, when it
 * returns false (abort).
 */
template <typename Progress, typename Body>
bool ChunkedFor(vtkIdType n, const Progress& progress, const Body& body)
{
  const vtkIdType chunk = std::max<vtkIdType>(1, (n + 31) / 32);
  for (vtkIdType begin = 0; begin < n; begin += chunk)
  {
    const vtkIdType end = std::min(n, begin + chunk);
    body(begin, end);
    if (!progress(static_cast<double>(end) / n))
    {
      return false;
    }
  }
  return true;
}

// Gather points as doubles, permuted so that index 2 is the slicing axis.
bool GatherPoints(vtkPoints* points, int au, int av, int aa, std::vector<double>& out);
}

#endif
