// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapBoundaryWinding.h"

#include "vtkSlicemapGrid.h"

#include <algorithm>

namespace
{
bool Before(
  const vtkSlicemapBoundaryWinding::Sample& a, const vtkSlicemapBoundaryWinding::Sample& b)
{
  return a.Column < b.Column || (a.Column == b.Column && a.Slice < b.Slice);
}
}

void vtkSlicemapBoundaryWinding::SetSamples(
  const int dims[3], const std::vector<std::pair<vtkIdType, double>>& voxels)
{
  const vtkIdType nx = dims[0], ny = dims[1];
  for (int axis = 0; axis < 3; ++axis)
  {
    vtkSlicemapGrid grid;
    std::copy(dims, dims + 3, grid.Dims);
    grid.Axis = axis;
    const int au = grid.AxisU(), av = grid.AxisV();
    this->NU[axis] = grid.NU();
    std::vector<Sample>& samples = this->ByAxis[axis];
    samples.resize(voxels.size());
    for (size_t s = 0; s < voxels.size(); ++s)
    {
      const vtkIdType id = voxels[s].first;
      const vtkIdType ijk[3] = { id % nx, (id / nx) % ny, id / (nx * ny) };
      samples[s] = { ijk[av] * grid.NU() + ijk[au], static_cast<int>(ijk[axis]), voxels[s].second };
    }
    std::sort(samples.begin(), samples.end(), Before);
  }
}

std::pair<const vtkSlicemapBoundaryWinding::Sample*, const vtkSlicemapBoundaryWinding::Sample*>
vtkSlicemapBoundaryWinding::Rows(int axis, int v0, int v1) const
{
  const std::vector<Sample>& samples = this->ByAxis[axis];
  auto column = [](const Sample& a, vtkIdType c) { return a.Column < c; };
  const auto first = std::lower_bound(
    samples.begin(), samples.end(), static_cast<vtkIdType>(v0) * this->NU[axis], column);
  const auto last =
    std::lower_bound(first, samples.end(), static_cast<vtkIdType>(v1) * this->NU[axis], column);
  return { samples.data() + (first - samples.begin()), samples.data() + (last - samples.begin()) };
}

void vtkSlicemapBoundaryWinding::ColumnUV(int axis, vtkIdType column, int& u, int& v) const
{
  u = static_cast<int>(column % this->NU[axis]);
  v = static_cast<int>(column / this->NU[axis]);
}
