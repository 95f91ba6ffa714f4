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
// Where a label's voxels are counted: 1 + its index, from its id (a table up to
// 65535, a search beyond); each thread's counts, contested last.
struct Tallies
{
  const std::vector<vtkIdType>& Ids;
  std::vector<uint32_t> Table;
  vtkSMPThreadLocal<std::vector<vtkIdType>> Local;
  explicit Tallies(const std::vector<vtkIdType>& ids)
    : Ids(ids)
    , Table(ids.empty() || ids.back() > 65535 ? 0 : ids.back() + 1, 0)
  {
    for (size_t l = 0; l < ids.size() && !this->Table.empty(); ++l)
    {
      this->Table[ids[l]] = static_cast<uint32_t>(l + 1);
    }
  }
  size_t Slot(vtkIdType id) const
  {
    return !this->Table.empty()
      ? this->Table[id]
      : 1 + (std::lower_bound(this->Ids.begin(), this->Ids.end(), id) - this->Ids.begin());
  }
  std::vector<vtkIdType>& Mine()
  {
    std::vector<vtkIdType>& mine = this->Local.Local();
    mine.resize(this->Ids.size() + 2, 0);
    return mine;
  }
  // counts[1 + index] (counts[0]: the voxels of `n` no label won); the contested voxels
  vtkIdType Sum(vtkIdType n, std::vector<vtkIdType>& counts)
  {
    counts.assign(this->Ids.size() + 2, 0);
    for (auto it = this->Local.begin(); it != this->Local.end(); ++it)
    {
      for (size_t l = 0; l < it->size(); ++l)
      {
        counts[l] += (*it)[l];
      }
    }
    const vtkIdType contested = counts.back();
    counts.pop_back();
    counts[0] = n - std::accumulate(counts.begin() + 1, counts.end(), vtkIdType(0));
    return contested;
  }
};

// One solid (label `l`) painted over the slices [kb, ke) of `extent`: its id
// where it is set, the label it replaces uncounted (in `mine`, a thread's
// tallies), a voxel's second claim counted as contested. Its bits are read
// where they lie (no unpacked copy): a slab of a large solid costs the slab's
// voxels only.
template <typename Value>
void PaintSolid(const vtkSlicemapGrid& grid, const int extent[6],
  const vtkSlicemapLabelOverlap::Solid& solid, size_t l, vtkIdType kb, vtkIdType ke, Value* out,
  unsigned char* claims, const Tallies& tallies, std::vector<vtkIdType>& mine)
{
  int box[6];
  for (int a = 0; a < 3; ++a)
  {
    box[2 * a] = std::max(extent[2 * a], solid.Extent[2 * a]);
    box[2 * a + 1] = std::min(extent[2 * a + 1], solid.Extent[2 * a + 1]);
  }
  kb = std::max<vtkIdType>(kb, box[4]);
  ke = std::min<vtkIdType>(ke, box[5] + 1);
  if (solid.Count == 0 || box[0] > box[1] || box[2] > box[3] || kb >= ke)
  {
    return;
  }
  // the packed layout (vtkSlicemapGrid): slice l[axis] of column (l[u], l[v])
  const vtkSlicemapGrid block = grid.SubGrid(solid.Extent);
  const int axis = block.Axis, au = block.AxisU(), av = block.AxisV();
  const vtkIdType nu = block.NU(), planeSize = nu * block.NV();
  const uint32_t* planes = solid.Planes.data();
  const vtkIdType nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const auto id = static_cast<Value>(tallies.Ids[l]);
  for (vtkIdType k = kb; k < ke; ++k)
  {
    for (vtkIdType j = box[2]; j <= box[3]; ++j)
    {
      vtkIdType local[3] = { 0, j - solid.Extent[2], k - solid.Extent[4] };
      const vtkIdType row = ((k - extent[4]) * ny + (j - extent[2])) * nx - extent[0];
      for (vtkIdType i = box[0]; i <= box[1]; ++i)
      {
        local[0] = i - solid.Extent[0];
        const vtkIdType slice = local[axis];
        const uint32_t word = planes[(slice >> 5) * planeSize + local[av] * nu + local[au]];
        if (!((word >> (slice & 31)) & 1u))
        {
          continue;
        }
        if (out[row + i])
        {
          --mine[tallies.Slot(out[row + i])];
          mine.back() += claims[row + i] == 1;
        }
        claims[row + i] = static_cast<unsigned char>(out[row + i] ? 2 : 1);
        out[row + i] = id;
        ++mine[l + 1];
      }
    }
  }
}

template <typename ArrayT>
vtkIdType PaintAs(const vtkSlicemapGrid& grid, const int extent[6],
  const std::vector<vtkSlicemapLabelOverlap::Solid>& solids, const std::vector<size_t>& order,
  const std::vector<vtkIdType>& ids, unsigned char* claims, std::vector<vtkIdType>& counts,
  vtkSmartPointer<vtkDataArray>& labels)
{
  using Value = typename ArrayT::ValueType;
  const vtkIdType n = static_cast<vtkIdType>(extent[1] - extent[0] + 1) *
    (extent[3] - extent[2] + 1) * (extent[5] - extent[4] + 1);
  vtkSmartPointer<ArrayT> array = ArrayT::SafeDownCast(labels);
  if (!array || array->GetReferenceCount() > 2 || array->GetNumberOfComponents() != 1 ||
    array->GetSize() != n) // (2: `labels` and `array`)
  {
    array = vtkSmartPointer<ArrayT>::New();
  }
  array->SetName("Labels");
  array->SetNumberOfValues(n);
  array->Modified();
  Value* out = array->GetPointer(0);
  Tallies tallies(ids);
  // slabs of z-slices in parallel, each cleared, then painted by every solid
  // in `order`: one loop, where a loop a solid paid a dispatch a solid (1000
  // parts); memset-like fills, as vtkSMPTools::Fill's per-value calls were
  // most of the painting
  const vtkIdType slice = n / (extent[5] - extent[4] + 1);
  vtkSMPTools::For(extent[4], extent[5] + 1,
    [&](vtkIdType kb, vtkIdType ke)
    {
      const vtkIdType first = (kb - extent[4]) * slice, count = (ke - kb) * slice;
      std::fill_n(out + first, count, Value(0));
      std::fill_n(claims + first, count, static_cast<unsigned char>(0));
      std::vector<vtkIdType>& mine = tallies.Mine();
      for (size_t l : order)
      {
        PaintSolid(grid, extent, solids[l], l, kb, ke, out, claims, tallies, mine);
      }
    });
  labels = array;
  return tallies.Sum(n, counts);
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

int LabelType(vtkIdType largest)
{
  return largest <= 255 ? VTK_UNSIGNED_CHAR
                        : (largest <= 65535 ? VTK_UNSIGNED_SHORT : VTK_UNSIGNED_INT);
}

vtkIdType Paint(const vtkSlicemapGrid& grid, const int extent[6], const std::vector<Solid>& solids,
  const std::vector<size_t>& order, const std::vector<vtkIdType>& ids, unsigned char* claims,
  std::vector<vtkIdType>& counts, vtkSmartPointer<vtkDataArray>& labels)
{
  switch (LabelType(ids.empty() ? 0 : ids.back()))
  {
    case VTK_UNSIGNED_CHAR:
      return PaintAs<vtkUnsignedCharArray>(
        grid, extent, solids, order, ids, claims, counts, labels);
    case VTK_UNSIGNED_SHORT:
      return PaintAs<vtkUnsignedShortArray>(
        grid, extent, solids, order, ids, claims, counts, labels);
    default:
      return PaintAs<vtkUnsignedIntArray>(grid, extent, solids, order, ids, claims, counts, labels);
  }
}
}
