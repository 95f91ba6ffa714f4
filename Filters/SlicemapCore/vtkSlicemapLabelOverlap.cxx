// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapLabelOverlap.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapModes.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <numeric>

namespace
{
// Resolve() with labels of ArrayT's type: per thread counts, contested last.
template <typename ArrayT>
vtkIdType Resolved(const std::vector<uint32_t>& owner, const std::vector<vtkIdType>& ids,
  unsigned char* occupied, std::vector<vtkIdType>& counts, vtkSmartPointer<vtkDataArray>& labels)
{
  using vtkSlicemapLabelOverlap::CONTESTED;
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName("Labels");
  const auto n = static_cast<vtkIdType>(owner.size());
  array->SetNumberOfValues(n);
  auto* out = array->GetPointer(0);
  using Value = typename ArrayT::ValueType;
  const size_t tally = ids.size() + 2;
  vtkSMPThreadLocal<std::vector<vtkIdType>> local;
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      std::vector<vtkIdType>& mine = local.Local();
      mine.resize(tally, 0);
      vtkIdType* count = mine.data();
      vtkIdType contested = 0;
      for (vtkIdType i = b; i < e; ++i)
      {
        const uint32_t label = owner[i] & ~CONTESTED;
        out[i] = label ? static_cast<Value>(ids[label - 1]) : Value(0);
        occupied[i] = label != 0;
        ++count[label];
        contested += owner[i] >> 31;
      }
      count[tally - 1] += contested;
    });
  counts.assign(tally, 0);
  for (auto it = local.begin(); it != local.end(); ++it)
  {
    for (size_t l = 0; l < tally; ++l)
    {
      counts[l] += (*it)[l];
    }
  }
  const vtkIdType contested = counts.back();
  counts.pop_back();
  labels = array;
  return contested;
}
}

namespace vtkSlicemapLabelOverlap
{
std::vector<size_t> PaintOrder(int policy, const std::vector<vtkIdType>& ids,
  const std::vector<Solid>& solids, const std::vector<vtkIdType>& priority)
{
  std::vector<size_t> order(ids.size());
  std::iota(order.begin(), order.end(), size_t(0));
  if (policy == vtkSlicemapModes::OVERLAP_FIRST)
  {
    std::reverse(order.begin(), order.end());
  }
  else if (policy == vtkSlicemapModes::OVERLAP_SMALLEST)
  {
    std::stable_sort(order.begin(), order.end(),
      [&](size_t a, size_t b) { return solids[a].Count > solids[b].Count; });
  }
  else if (policy == vtkSlicemapModes::OVERLAP_PRIORITY)
  {
    // rank: listed labels by their place (first listed highest), the others below
    std::vector<size_t> rank(ids.size(), priority.size());
    for (size_t p = 0; p < priority.size(); ++p)
    {
      auto it = std::lower_bound(ids.begin(), ids.end(), priority[p]);
      if (it != ids.end() && *it == priority[p])
      {
        rank[it - ids.begin()] = std::min(rank[it - ids.begin()], p);
      }
    }
    std::stable_sort(
      order.begin(), order.end(), [&](size_t a, size_t b) { return rank[a] > rank[b]; });
  }
  return order;
}

void Paint(const vtkSlicemapGrid& grid, const int extent[6], const std::vector<Solid>& solids,
  const std::vector<size_t>& order, std::vector<uint32_t>& owner)
{
  const vtkIdType nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const vtkIdType nz = extent[5] - extent[4] + 1;
  owner.assign(static_cast<size_t>(nx * ny * nz), 0u);
  std::vector<unsigned char> voxels;
  for (size_t l : order)
  {
    const Solid& solid = solids[l];
    int box[6];
    for (int a = 0; a < 3; ++a)
    {
      box[2 * a] = std::max(extent[2 * a], solid.Extent[2 * a]);
      box[2 * a + 1] = std::min(extent[2 * a + 1], solid.Extent[2 * a + 1]);
    }
    if (solid.Count == 0 || box[0] > box[1] || box[2] > box[3] || box[4] > box[5])
    {
      continue;
    }
    const vtkSlicemapGrid block = grid.SubGrid(solid.Extent);
    voxels.resize(static_cast<size_t>(block.NumberOfVoxels()));
    block.Unpack(solid.Planes.data(), voxels.data());
    const vtkIdType bx = block.Dims[0], by = block.Dims[1];
    const auto value = static_cast<uint32_t>(l + 1);
    vtkSMPTools::For(box[4], box[5] + 1,
      [&](vtkIdType kb, vtkIdType ke)
      {
        for (vtkIdType k = kb; k < ke; ++k)
        {
          for (vtkIdType j = box[2]; j <= box[3]; ++j)
          {
            const unsigned char* in = voxels.data() +
              ((k - solid.Extent[4]) * by + (j - solid.Extent[2])) * bx - solid.Extent[0];
            const vtkIdType row = ((k - extent[4]) * ny + (j - extent[2])) * nx - extent[0];
            for (vtkIdType i = box[0]; i <= box[1]; ++i)
            {
              if (in[i])
              {
                owner[row + i] = value | (owner[row + i] ? CONTESTED : 0u);
              }
            }
          }
        }
      });
  }
}

vtkIdType Resolve(const std::vector<uint32_t>& owner, const std::vector<vtkIdType>& ids,
  unsigned char* occupied, std::vector<vtkIdType>& counts, vtkSmartPointer<vtkDataArray>& labels)
{
  const vtkIdType largest = ids.empty() ? 0 : ids.back();
  if (largest <= 255)
  {
    return Resolved<vtkUnsignedCharArray>(owner, ids, occupied, counts, labels);
  }
  if (largest <= 65535)
  {
    return Resolved<vtkUnsignedShortArray>(owner, ids, occupied, counts, labels);
  }
  return Resolved<vtkUnsignedIntArray>(owner, ids, occupied, counts, labels);
}
}
