// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapWinding.h"

#include "vtkSMPTools.h"
#include "vtkSlicemapBoundaryWinding.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>

namespace vtkSlicemapRendering
{
namespace
{
constexpr GLsizeiptr HeaderBytes = 8; // count and pad, then the pairs

// Set slices [first, last) of column `column` (word planes of planeSize words).
void SetSlices(uint32_t* planes, vtkIdType planeSize, vtkIdType column, int first, int last)
{
  while (first < last)
  {
    const int word = first / 32, bit = first % 32;
    const int bits = std::min(32 - bit, last - first);
    const uint32_t mask = (bits == 32 ? 0xFFFFFFFFu : ((1u << bits) - 1u)) << bit;
    planes[word * planeSize + column] |= mask;
    first += bits;
  }
}

// The signed crossing of a pair's second word (first slice << 1 | ccw):
// counter-clockwise in (u, v), the normal points up the column, so going up
// the column leaves the part there.
int Delta(uint32_t crossing)
{
  return (crossing & 1u) ? -1 : 1;
}

// One column's crossings (first slice << 1 | ccw, sorted): its nonzero slices.
void SweepColumn(const uint32_t* begin, const uint32_t* end, int ns, uint32_t* planes,
  vtkIdType planeSize, vtkIdType column)
{
  int winding = 0;
  for (const uint32_t* c = begin; c != end;)
  {
    const int slice = static_cast<int>(*c >> 1);
    for (; c != end && static_cast<int>(*c >> 1) == slice; ++c)
    {
      winding += Delta(*c);
    }
    const int next = c == end ? ns : static_cast<int>(*c >> 1);
    if (winding != 0)
    {
      SetSlices(planes, planeSize, column, slice, std::min(next, ns));
    }
  }
}
}

void CrossingBuffer::Prepare(vtkIdType crossings)
{
  if (!this->Buffer)
  {
    glGenBuffers(1, &this->Buffer);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Buffer);
  if (crossings > this->Size)
  {
    this->Size = crossings + crossings / 4;
    glBufferData(GL_SHADER_STORAGE_BUFFER, HeaderBytes + 8 * static_cast<GLsizeiptr>(this->Size),
      nullptr, GL_DYNAMIC_READ);
  }
  const GLuint zero[2] = { 0, 0 };
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, HeaderBytes, zero);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, this->Buffer);
}

vtkIdType CrossingBuffer::Count()
{
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  GLuint count = 0;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Buffer);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(count), &count);
  return static_cast<vtkIdType>(count);
}

const uint32_t* CrossingBuffer::Map(vtkIdType count)
{
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Buffer);
  const void* data = glMapBufferRange(
    GL_SHADER_STORAGE_BUFFER, 0, HeaderBytes + 8 * static_cast<GLsizeiptr>(count), GL_MAP_READ_BIT);
  return data ? static_cast<const uint32_t*>(data) + HeaderBytes / 4 : nullptr;
}

void CrossingBuffer::Unmap()
{
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Buffer);
  glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

void CrossingBuffer::Unbind()
{
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

void CrossingBuffer::Release()
{
  if (this->Buffer)
  {
    glDeleteBuffers(1, &this->Buffer);
  }
  this->Forget();
}

void CrossingBuffer::Forget()
{
  this->Buffer = 0;
  this->Size = 0;
}

namespace
{
// The winding rule: the sampled slices of the tile's columns (crossings of
// column c in order[start[c], start[c + 1]), sorted) set by Inside(). The
// frame (u, v, axis) is left-handed for the y axis ((x, z, y)): there the
// crossings' signs are the opposite of the mesh's winding number.
void CorrectSamples(const vtkSlicemapBoundaryWinding& boundary, int axis, const Tile& tile,
  const Tile& destination, vtkIdType nu, int ns, vtkIdType planeSize,
  const std::vector<uint32_t>& order, const std::vector<vtkIdType>& start, uint32_t* planes)
{
  const auto rows = boundary.Rows(axis, tile.Y, tile.Y + tile.Height);
  for (const auto* first = rows.first; first != rows.second;)
  {
    const auto* last = first;
    while (last != rows.second && last->Column == first->Column)
    {
      ++last;
    }
    int u, v;
    boundary.ColumnUV(axis, first->Column, u, v);
    const int x = u - tile.X, y = v - tile.Y;
    if (x >= 0 && x < tile.Width)
    {
      const vtkIdType c = static_cast<vtkIdType>(y) * tile.Width + x;
      const uint32_t* crossing = order.data() + start[c];
      const uint32_t* end = order.data() + start[c + 1];
      const int handedness = axis == 1 ? -1 : 1;
      int winding = 0;
      vtkSlicemapBoundaryWinding::CorrectColumn(first, last, 0, ns,
        planes + (destination.Y + y) * nu + destination.X + x, planeSize,
        [&](int slice)
        {
          for (; crossing != end && static_cast<int>(*crossing >> 1) <= slice; ++crossing)
          {
            winding += handedness * Delta(*crossing);
          }
          return winding;
        });
    }
    first = last;
  }
}
}

void AddWindingBits(const uint32_t* crossings, vtkIdType count, const Tile& tile,
  const Tile& destination, vtkIdType nu, int ns, vtkIdType planeSize, std::vector<uint32_t>& order,
  uint32_t* planes, const vtkSlicemapBoundaryWinding* boundary, int axis)
{
  // counting sort of the crossings by column of the tile
  const vtkIdType columns = static_cast<vtkIdType>(tile.Width) * tile.Height;
  std::vector<vtkIdType> start(columns + 1, 0);
  auto columnOf = [&](uint32_t pixel)
  { return static_cast<vtkIdType>(pixel >> 16) * tile.Width + (pixel & 0xFFFFu); };
  for (vtkIdType i = 0; i < count; ++i)
  {
    ++start[columnOf(crossings[2 * i]) + 1];
  }
  for (vtkIdType c = 0; c < columns; ++c)
  {
    start[c + 1] += start[c];
  }
  order.resize(count);
  std::vector<vtkIdType> fill(start.begin(), start.end() - 1);
  for (vtkIdType i = 0; i < count; ++i)
  {
    order[fill[columnOf(crossings[2 * i])]++] = crossings[2 * i + 1];
  }
  vtkSMPTools::For(0, columns,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType c = begin; c < end; ++c)
      {
        uint32_t* first = order.data() + start[c];
        uint32_t* last = order.data() + start[c + 1];
        if (first == last)
        {
          continue;
        }
        std::sort(first, last);
        const vtkIdType x = c % tile.Width, y = c / tile.Width;
        SweepColumn(
          first, last, ns, planes, planeSize, (destination.Y + y) * nu + destination.X + x);
      }
    });
  if (boundary)
  {
    CorrectSamples(*boundary, axis, tile, destination, nu, ns, planeSize, order, start, planes);
  }
}
}
