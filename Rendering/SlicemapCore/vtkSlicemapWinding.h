// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to RenderingSlicemapCore (not installed): the nonzero fill rule. The
// voxelizing shaders' NONZERO variant appends each fragment's signed crossing
// to a GL buffer (CrossingBuffer); the columns' crossings are then summed on
// the CPU into winding numbers and every slice whose winding is not 0 is set
// (AddWindingBits). Coverage and slice are the XOR pass's, so nonzero keeps
// every tie rule of parity.
#ifndef vtkSlicemapWinding_h
#define vtkSlicemapWinding_h

#include "vtkSlicemapRenderTarget.h" // for Tile
#include "vtkType.h"

#include <cstdint>
#include <vector>

class vtkSlicemapBoundaryWinding;

namespace vtkSlicemapRendering
{
/**
 * The shader storage buffer (binding 0) the NONZERO variant appends to:
 * a count, a pad word, then (x | y << 16, first slice << 1 | ccw) pairs.
 * The count goes on past the capacity, so a draw that overflowed says how
 * much room a second draw needs. Needs OpenGL 4.3 (or
 * ARB_shader_storage_buffer_object); the context must be current.
 */
class CrossingBuffer
{
public:
  CrossingBuffer() = default;
  CrossingBuffer(const CrossingBuffer&) = delete;
  CrossingBuffer& operator=(const CrossingBuffer&) = delete;

  /// Room for at least `crossings` (kept across draws, grown by a quarter
  /// more), the count zeroed, bound to binding point 0.
  void Prepare(vtkIdType crossings);
  /// The crossings the last draw produced (after the draw finished); more
  /// than Capacity() when it overflowed.
  vtkIdType Count();
  vtkIdType Capacity() const { return this->Size; }
  /// The first `count` crossings, mapped for reading until Unmap().
  const uint32_t* Map(vtkIdType count);
  void Unmap();
  /// Unbind from binding point 0.
  void Unbind();
  /// Delete the buffer (context current), or forget it (context gone).
  void Release();
  void Forget();

private:
  unsigned int Buffer = 0;
  vtkIdType Size = 0;
};

/**
 * Set, in the word planes of an nu-wide image of ns-slice columns, every
 * slice of the tile's columns, placed at `destination`, whose winding number
 * (the sum of the signed crossings whose first slice is at or below it) is
 * not 0; with `boundary` (the winding rule; its columns along `axis` are the
 * image's), the sampled slices by vtkSlicemapBoundaryWinding::Inside()
 * instead. `crossings` holds `count` pairs as CrossingBuffer gives them;
 * `order` is scratch.
 */
void AddWindingBits(const uint32_t* crossings, vtkIdType count, const Tile& tile,
  const Tile& destination, vtkIdType nu, int ns, vtkIdType planeSize, std::vector<uint32_t>& order,
  uint32_t* planes, const vtkSlicemapBoundaryWinding* boundary, int axis);
}

#endif
