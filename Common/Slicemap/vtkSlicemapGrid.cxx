// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapGrid.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

namespace
{
// Byte b expanded to eight 0/1 bytes, lowest bit first in memory.
struct ByteExpansion
{
  uint64_t Table[256];
  ByteExpansion()
  {
    for (int b = 0; b < 256; ++b)
    {
      uint64_t bytes = 0;
      for (int i = 0; i < 8; ++i)
      {
        bytes |= static_cast<uint64_t>((b >> i) & 1) << (8 * i);
      }
      this->Table[b] = bytes;
    }
  }
};
const ByteExpansion Expansion;

// Bit `bit` of a row of words to one 0/1 byte each. The restrict pointers let
// the compiler vectorize it (an unsigned char store may alias the words).
void ExpandBit(
  const uint32_t* __restrict src, unsigned int bit, vtkIdType count, unsigned char* __restrict dst)
{
  for (vtkIdType u = 0; u < count; ++u)
  {
    dst[u] = static_cast<unsigned char>((src[u] >> bit) & 1u);
  }
}

// Voxel (u, v, s) of a grid slicing along `axis` lands at u * su + v * sv +
// s * ss of the x-fastest image.
void ImageStrides(
  int axis, vtkIdType nu, vtkIdType nv, vtkIdType ns, vtkIdType& su, vtkIdType& sv, vtkIdType& ss)
{
  if (axis == 2)
  {
    su = 1, sv = nu, ss = nu * nv;
  }
  else if (axis == 1)
  {
    su = 1, sv = nu * ns, ss = nu;
  }
  else
  {
    su = ns, sv = ns * nu, ss = 1;
  }
}
}

void vtkSlicemapGrid::Unpack(const uint32_t* planes, unsigned char* voxels) const
{
  const vtkIdType nu = this->NU(), nv = this->NV(), ns = this->NS();
  const vtkIdType words = this->WordsPerColumn();
  const vtkIdType planeSize = nu * nv;
  vtkIdType su, sv, ss;
  ImageStrides(this->Axis, nu, nv, ns, su, sv, ss);

  if (ss == 1)
  {
    // slices are contiguous in the image: expand each word to 32 bytes
    vtkSMPTools::For(0, nv,
      [&](vtkIdType vBegin, vtkIdType vEnd)
      {
        for (vtkIdType v = vBegin; v < vEnd; ++v)
        {
          for (vtkIdType u = 0; u < nu; ++u)
          {
            unsigned char* dst = voxels + v * sv + u * su;
            for (vtkIdType w = 0; w < words; ++w)
            {
              const uint32_t word = planes[w * planeSize + v * nu + u];
              uint64_t expanded[4];
              for (int byte = 0; byte < 4; ++byte)
              {
                expanded[byte] = Expansion.Table[(word >> (8 * byte)) & 0xFFu];
              }
              const vtkIdType count = std::min<vtkIdType>(32, ns - 32 * w);
              std::memcpy(dst + 32 * w, expanded, count);
            }
          }
        }
      });
    return;
  }

  // Rows of u are contiguous in both the planes and the image. Work goes in
  // tiles of one word's 32 slices by RowsPerTile rows, rows expanded in the
  // order that writes the image contiguously: a third faster at 1024^3 than
  // a row's 1024 slices at once (scattered across the volume).
  constexpr vtkIdType RowsPerTile = 64;
  const vtkIdType rowTiles = (nv + RowsPerTile - 1) / RowsPerTile;
  const bool slicesInner = ss < sv;
  vtkSMPTools::For(0, words * rowTiles,
    [&](vtkIdType tileBegin, vtkIdType tileEnd)
    {
      for (vtkIdType tile = tileBegin; tile < tileEnd; ++tile)
      {
        const vtkIdType w = tile / rowTiles;
        const vtkIdType vBegin = (tile % rowTiles) * RowsPerTile;
        const vtkIdType vEnd = std::min(nv, vBegin + RowsPerTile);
        const unsigned int bits = static_cast<unsigned int>(std::min<vtkIdType>(32, ns - 32 * w));
        const uint32_t* wordPlane = planes + w * planeSize;
        unsigned char* firstSlice = voxels + 32 * w * ss;
        const vtkIdType rows = vEnd - vBegin;
        const vtkIdType outerCount = slicesInner ? rows : bits;
        const vtkIdType innerCount = slicesInner ? bits : rows;
        for (vtkIdType outer = 0; outer < outerCount; ++outer)
        {
          for (vtkIdType inner = 0; inner < innerCount; ++inner)
          {
            const vtkIdType v = vBegin + (slicesInner ? outer : inner);
            const unsigned int bit = static_cast<unsigned int>(slicesInner ? inner : outer);
            ExpandBit(wordPlane + v * nu, bit, nu, firstSlice + v * sv + bit * ss);
          }
        }
      }
    });
}

void vtkSlicemapGrid::Pack(const unsigned char* voxels, uint32_t* planes) const
{
  const vtkIdType nu = this->NU(), nv = this->NV(), ns = this->NS();
  const vtkIdType planeSize = nu * nv;
  vtkIdType su, sv, ss;
  ImageStrides(this->Axis, nu, nv, ns, su, sv, ss);
  // each thread owns whole rows v: no two write the same word
  vtkSMPTools::For(0, nv,
    [&](vtkIdType vBegin, vtkIdType vEnd)
    {
      for (vtkIdType v = vBegin; v < vEnd; ++v)
      {
        for (vtkIdType w = 0; w * 32 < ns; ++w)
        {
          uint32_t* row = planes + w * planeSize + v * nu;
          std::fill(row, row + nu, 0u);
          const vtkIdType count = std::min<vtkIdType>(32, ns - 32 * w);
          for (vtkIdType b = 0; b < count; ++b)
          {
            const unsigned char* src = voxels + v * sv + (32 * w + b) * ss;
            for (vtkIdType u = 0; u < nu; ++u)
            {
              row[u] |= static_cast<uint32_t>(src[u * su] != 0) << b;
            }
          }
        }
      }
    });
}

vtkIdType vtkSlicemapGrid::CountSetBits(const uint32_t* words, vtkIdType count)
{
  std::atomic<vtkIdType> total(0);
  vtkSMPTools::For(0, count, 1 << 16,
    [&](vtkIdType begin, vtkIdType end)
    {
      uint64_t bits = 0;
      for (vtkIdType i = begin; i < end; ++i)
      {
        uint32_t x = words[i]; // the population count by halves, nibbles, bytes
        x = x - ((x >> 1) & 0x55555555u);
        x = (x & 0x33333333u) + ((x >> 2) & 0x33333333u);
        x = (x + (x >> 4)) & 0x0F0F0F0Fu;
        x = x + (x >> 8);
        bits += (x + (x >> 16)) & 0x3Fu;
      }
      total += static_cast<vtkIdType>(bits);
    });
  return total;
}

void vtkSlicemapGrid::ClearPadding(uint32_t* planes) const
{
  const int used = this->NS() % 32;
  if (used == 0)
  {
    return;
  }
  const uint32_t keep = (1u << used) - 1u;
  const vtkIdType planeSize = static_cast<vtkIdType>(this->NU()) * this->NV();
  uint32_t* top = planes + (this->WordsPerColumn() - 1) * planeSize;
  for (vtkIdType i = 0; i < planeSize; ++i)
  {
    top[i] &= keep;
  }
}

vtkSlicemapGrid vtkSlicemapGrid::SubGrid(const int extent[6]) const
{
  vtkSlicemapGrid block = *this;
  for (int a = 0; a < 3; ++a)
  {
    const double spacing = this->Spacing(a);
    block.Dims[a] = extent[2 * a + 1] - extent[2 * a] + 1;
    block.Bounds[2 * a] = this->Bounds[2 * a] + extent[2 * a] * spacing;
    block.Bounds[2 * a + 1] = this->Bounds[2 * a] + (extent[2 * a + 1] + 1) * spacing;
  }
  return block;
}

void vtkSlicemapGrid::ColumnExtent(const int extent[6], int columns[6]) const
{
  std::copy(extent, extent + 6, columns);
  columns[2 * this->Axis] = 0;
  columns[2 * this->Axis + 1] = this->NS() - 1;
}

void vtkSlicemapGrid::CopySlices(
  const uint32_t* columns, vtkIdType columnWords, int firstSlice, uint32_t* planes) const
{
  const vtkIdType planeSize = static_cast<vtkIdType>(this->NU()) * this->NV();
  const vtkIdType words = this->WordsPerColumn();
  const vtkIdType skip = firstSlice / 32;
  const unsigned int shift = static_cast<unsigned int>(firstSlice % 32);
  // word w of the block: the bits of source words skip + w and skip + w + 1
  vtkSMPTools::For(0, words,
    [&](vtkIdType wBegin, vtkIdType wEnd)
    {
      for (vtkIdType w = wBegin; w < wEnd; ++w)
      {
        const uint32_t* low = columns + (skip + w) * planeSize;
        const uint32_t* high = skip + w + 1 < columnWords ? low + planeSize : nullptr;
        uint32_t* dst = planes + w * planeSize;
        for (vtkIdType i = 0; i < planeSize; ++i)
        {
          const uint32_t above = (shift && high) ? high[i] << (32 - shift) : 0u;
          dst[i] = (low[i] >> shift) | above;
        }
      }
    });
  this->ClearPadding(planes);
}

float vtkSlicemapGrid::ColumnCoordinate(int a, double x) const
{
  const double lower = this->Bounds[2 * a];
  const float f =
    static_cast<float>((x - lower) * this->Dims[a] / (this->Bounds[2 * a + 1] - lower));
  // beyond 2^22 voxels float has no half voxels: nothing to keep
  if (!(std::fabs(f) < 4194304.0f))
  {
    return f;
  }
  // the nearest center or face (in half voxels: odd for a center)
  const double twice = 2.0 * f;
  const double lattice = 0.5 * static_cast<int>(twice + (twice < 0 ? -0.5 : 0.5));
  // the float step at 2^(e - 1) <= |lattice| + 2 < 2^e: lattice +- step and
  // its sums with lattice points below |lattice| + 2 are floats, exactly, and
  // a float farther from the lattice point stays off it in those sums (most
  // values are: the step is at most (|lattice| + 2) 2^-23)
  const double distance = std::fabs(f - lattice);
  if (distance >= (std::fabs(lattice) + 2.0) * 0x1p-23)
  {
    return f;
  }
  int e = 0;
  std::frexp(std::fabs(lattice) + 2.0, &e);
  const double step = std::ldexp(1.0, e - 24);
  if (distance >= step)
  {
    return f;
  }
  // within a step: the lattice point itself or one step to x's side of it,
  // as x compares with the point in double (Center(a, i): lower + (i + 0.5)
  // * spacing, and a face lower + i * spacing, are this expression)
  const double point = lower + lattice * this->Spacing(a);
  const int side = (x > point) - (x < point);
  return static_cast<float>(lattice + side * step);
}
