// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapLabelOverlap.h"

#include "vtkSMPTools.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapModes.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <atomic>
#include <numeric>

namespace
{
template <typename ArrayT>
vtkSmartPointer<vtkDataArray> Converted(
  const std::vector<uint32_t>& owner, const std::vector<vtkIdType>& ids)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName("Labels");
  const auto n = static_cast<vtkIdType>(owner.size());
  array->SetNumberOfValues(n);
  auto* out = array->GetPointer(0);
  using Value = typename ArrayT::ValueType;
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        out[i] = owner[i] ? static_cast<Value>(ids[owner[i] - 1]) : Value(0);
      }
    });
  return array;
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

vtkIdType Paint(const vtkSlicemapGrid& grid, const int extent[6], const std::vector<Solid>& solids,
  const std::vector<size_t>& order, std::vector<uint32_t>& owner)
{
  const vtkIdType nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const vtkIdType nz = extent[5] - extent[4] + 1;
  owner.assign(static_cast<size_t>(nx * ny * nz), 0u);
  std::vector<unsigned char> claims(owner.size(), 0), voxels;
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
                owner[row + i] = value;
                claims[row + i] = static_cast<unsigned char>(std::min(claims[row + i] + 1, 2));
              }
            }
          }
        }
      });
  }
  std::atomic<vtkIdType> contested(0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(claims.size()),
    [&](vtkIdType b, vtkIdType e)
    {
      vtkIdType local = 0;
      for (vtkIdType i = b; i < e; ++i)
      {
        local += claims[i] > 1;
      }
      contested += local;
    });
  return contested;
}

vtkSmartPointer<vtkDataArray> LabelArray(
  const std::vector<uint32_t>& owner, const std::vector<vtkIdType>& ids)
{
  const vtkIdType largest = ids.empty() ? 0 : ids.back();
  if (largest <= 255)
  {
    return Converted<vtkUnsignedCharArray>(owner, ids);
  }
  if (largest <= 65535)
  {
    return Converted<vtkUnsignedShortArray>(owner, ids);
  }
  return Converted<vtkUnsignedIntArray>(owner, ids);
}
}
