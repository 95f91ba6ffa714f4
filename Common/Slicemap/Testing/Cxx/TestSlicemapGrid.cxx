// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapGrid on its own: the bit layout of the packed word planes (each
// voxel's bit where the header says, word boundaries at slices 31 | 32),
// Pack and Unpack round trips along each axis on odd sizes, the padding past
// the last slice, the set-bit count, and blocks (SubGrid, ColumnExtent,
// CopySlices from whole columns at offsets across word edges).
#include "SlicemapTestUtilities.h"

#include "vtkSlicemapGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Expect;

std::string Name(const vtkSlicemapGrid& g)
{
  return std::to_string(g.Dims[0]) + "x" + std::to_string(g.Dims[1]) + "x" +
    std::to_string(g.Dims[2]) + " axis " + std::to_string(g.Axis);
}

vtkSlicemapGrid MakeGrid(int nx, int ny, int nz, int axis)
{
  vtkSlicemapGrid g;
  g.Dims[0] = nx;
  g.Dims[1] = ny;
  g.Dims[2] = nz;
  g.Axis = axis;
  return g;
}

// The word and bit of column (u, v), slice s, as the header lays them out.
bool Bit(const vtkSlicemapGrid& g, const uint32_t* planes, vtkIdType u, vtkIdType v, vtkIdType s)
{
  const vtkIdType word = ((s / 32) * g.NV() + v) * g.NU() + u;
  return ((planes[word] >> (s % 32)) & 1u) != 0;
}

// Voxel (x, y, z) of the x-fastest image as (u, v, s) of the grid.
void ToColumn(const vtkSlicemapGrid& g, const int xyz[3], vtkIdType& u, vtkIdType& v, vtkIdType& s)
{
  u = xyz[g.AxisU()];
  v = xyz[g.AxisV()];
  s = xyz[g.Axis];
}

// Every bit past the last slice of the top word plane is 0.
bool PaddingClear(const vtkSlicemapGrid& g, const uint32_t* planes)
{
  const int used = g.NS() % 32;
  if (used == 0)
  {
    return true;
  }
  const vtkIdType planeSize = static_cast<vtkIdType>(g.NU()) * g.NV();
  const uint32_t* top = planes + (g.WordsPerColumn() - 1) * planeSize;
  for (vtkIdType i = 0; i < planeSize; ++i)
  {
    if (top[i] >> used)
    {
      return false;
    }
  }
  return true;
}

// Random voxels (values 0, 1, 7 and 255: nonzero is set) packed: each bit
// where the layout puts it, the padding clear, the count right, and Unpack
// giving back 0/1.
void TestRoundTrip(const vtkSlicemapGrid& g, std::mt19937& random)
{
  const std::string name = Name(g);
  const vtkIdType n = g.NumberOfVoxels();
  std::vector<unsigned char> voxels(n);
  const unsigned char values[4] = { 0, 1, 7, 255 };
  vtkIdType set = 0;
  for (auto& voxel : voxels)
  {
    voxel = values[random() % 4];
    set += voxel != 0;
  }
  std::vector<uint32_t> planes(g.NumberOfPlaneWords(), 0xDEADBEEFu);
  g.Pack(voxels.data(), planes.data());
  bool layout = true;
  int xyz[3];
  vtkIdType i = 0;
  for (xyz[2] = 0; xyz[2] < g.Dims[2]; ++xyz[2])
  {
    for (xyz[1] = 0; xyz[1] < g.Dims[1]; ++xyz[1])
    {
      for (xyz[0] = 0; xyz[0] < g.Dims[0]; ++xyz[0], ++i)
      {
        vtkIdType u, v, s;
        ToColumn(g, xyz, u, v, s);
        layout = layout && Bit(g, planes.data(), u, v, s) == (voxels[i] != 0);
      }
    }
  }
  Expect(layout, name + ": every voxel's bit at planes[(w * nv + v) * nu + u], bit s % 32");
  Expect(PaddingClear(g, planes.data()), name + ": Pack leaves the bits past the last slice 0");
  Expect(vtkSlicemapGrid::CountSetBits(planes.data(), g.NumberOfPlaneWords()) == set,
    name + ": CountSetBits counts the set voxels");
  std::vector<unsigned char> back(n, 9);
  g.Unpack(planes.data(), back.data());
  bool same = true;
  for (vtkIdType k = 0; k < n; ++k)
  {
    same = same && back[k] == (voxels[k] != 0 ? 1 : 0);
  }
  Expect(same, name + ": Unpack(Pack(voxels)) is the voxels as 0/1");
}

// One voxel set at slices either side of the word edges: one word, one bit.
void TestSingleBits()
{
  for (int axis = 0; axis < 3; ++axis)
  {
    int dims[3] = { 3, 4, 5 };
    dims[axis] = 65;
    const vtkSlicemapGrid g = MakeGrid(dims[0], dims[1], dims[2], axis);
    Expect(g.WordsPerColumn() == 3, Name(g) + ": 65 slices take 3 words");
    for (int s : { 0, 1, 31, 32, 33, 63, 64 })
    {
      int xyz[3] = { 1, 2, 3 };
      xyz[axis] = s;
      std::vector<unsigned char> voxels(g.NumberOfVoxels(), 0);
      voxels[(static_cast<vtkIdType>(xyz[2]) * dims[1] + xyz[1]) * dims[0] + xyz[0]] = 1;
      std::vector<uint32_t> planes(g.NumberOfPlaneWords());
      g.Pack(voxels.data(), planes.data());
      vtkIdType u, v, slice;
      ToColumn(g, xyz, u, v, slice);
      const vtkIdType word = ((slice / 32) * g.NV() + v) * g.NU() + u;
      bool alone = planes[word] == (1u << (s % 32));
      for (vtkIdType k = 0; k < static_cast<vtkIdType>(planes.size()); ++k)
      {
        alone = alone && (k == word || planes[k] == 0);
      }
      Expect(alone,
        Name(g) + ": slice " + std::to_string(s) + " is word " + std::to_string(word) + " bit " +
          std::to_string(s % 32) + " alone");
    }
  }
}

void TestClearPadding()
{
  for (int ns : { 1, 31, 32, 33, 64, 97 })
  {
    const vtkSlicemapGrid g = MakeGrid(3, 2, ns, 2);
    std::vector<uint32_t> planes(g.NumberOfPlaneWords(), 0xFFFFFFFFu);
    g.ClearPadding(planes.data());
    Expect(vtkSlicemapGrid::CountSetBits(planes.data(), g.NumberOfPlaneWords()) == 6 * ns,
      "ClearPadding of " + std::to_string(ns) + " slices keeps 6 x " + std::to_string(ns) +
        " bits");
    Expect(PaddingClear(g, planes.data()), "ClearPadding of " + std::to_string(ns) + " slices");
  }
}

// A 10 x 8 x 6 grid over (0, 10, -4, 4, 0, 3), sliced along y.
vtkSlicemapGrid GeometryGrid()
{
  vtkSlicemapGrid g = MakeGrid(10, 8, 6, 1);
  const double bounds[6] = { 0, 10, -4, 4, 0, 3 };
  std::copy(bounds, bounds + 6, g.Bounds);
  return g;
}

void TestGeometry()
{
  const vtkSlicemapGrid g = GeometryGrid();
  Expect(g.AxisU() == 0 && g.AxisV() == 2 && g.NU() == 10 && g.NV() == 6 && g.NS() == 8,
    "Y slices: columns (x, z), 8 slices");
  Expect(g.Spacing(2) == 0.5 && g.Center(2, 0) == 0.25 && g.Center(1, 7) == 3.5,
    "spacing 0.5 along z, voxel centers at min + (i + 0.5) spacing");
  int extent[6];
  double origin[3], spacing[3];
  g.GetImageGeometry(extent, origin, spacing);
  Expect(extent[1] == 9 && extent[3] == 7 && extent[5] == 5 && origin[0] == 0.5 &&
      origin[1] == -3.5 && origin[2] == 0.25 && spacing[1] == 1,
    "the image's points are the voxel centers");
}

void TestSubGrid()
{
  const vtkSlicemapGrid g = GeometryGrid();
  const int block[6] = { 2, 5, 1, 1, 0, 5 };
  const vtkSlicemapGrid sub = g.SubGrid(block);
  Expect(sub.Dims[0] == 4 && sub.Dims[1] == 1 && sub.Dims[2] == 6 && sub.Axis == 1,
    "SubGrid: the extent's sizes, the same axis");
  Expect(sub.Bounds[0] == 2 && sub.Bounds[1] == 6 && sub.Bounds[2] == -3 && sub.Bounds[3] == -2 &&
      sub.Bounds[4] == 0 && sub.Bounds[5] == 3,
    "SubGrid: the extent's faces as bounds");
  int columns[6];
  g.ColumnExtent(block, columns);
  Expect(columns[0] == 2 && columns[1] == 5 && columns[2] == 0 && columns[3] == 7 &&
      columns[4] == 0 && columns[5] == 5,
    "ColumnExtent: every slice of the extent's columns");
}

// Slices first .. first + count - 1 of whole columns (the grid's own planes)
// into a block's planes: bit for bit, the padding clear.
void TestCopySlices(std::mt19937& random)
{
  const vtkSlicemapGrid whole = MakeGrid(3, 2, 100, 2);
  std::vector<unsigned char> voxels(whole.NumberOfVoxels());
  for (auto& voxel : voxels)
  {
    voxel = static_cast<unsigned char>(random() % 2);
  }
  std::vector<uint32_t> columns(whole.NumberOfPlaneWords());
  whole.Pack(voxels.data(), columns.data());
  const int cases[][2] = { { 0, 100 }, { 5, 40 }, { 31, 2 }, { 32, 32 }, { 33, 67 }, { 60, 33 },
    { 95, 5 } };
  for (const auto& c : cases)
  {
    const int extent[6] = { 0, 2, 0, 1, c[0], c[0] + c[1] - 1 };
    const vtkSlicemapGrid block = whole.SubGrid(extent);
    std::vector<uint32_t> planes(block.NumberOfPlaneWords(), 0xFFFFFFFFu);
    block.CopySlices(columns.data(), whole.WordsPerColumn(), c[0], planes.data());
    bool same = true;
    for (vtkIdType v = 0; v < 2; ++v)
    {
      for (vtkIdType u = 0; u < 3; ++u)
      {
        for (vtkIdType s = 0; s < c[1]; ++s)
        {
          same = same &&
            Bit(block, planes.data(), u, v, s) == Bit(whole, columns.data(), u, v, s + c[0]);
        }
      }
    }
    const std::string name =
      "CopySlices from " + std::to_string(c[0]) + ", " + std::to_string(c[1]) + " slices";
    Expect(same, name + ": the columns' bits");
    Expect(PaddingClear(block, planes.data()), name + ": padding 0");
  }
}
}

// Column space keeps each value's side of every center and face: on random
// decimal grids, values on, one double and one float away from each lattice
// point, in float arithmetic as the GPU does it: floor(f + 0.5) counts the
// centers at or below x, floor(f) the faces above the first at or below it.
void TestColumnCoordinate(std::mt19937& random)
{
  for (int trial = 0; trial < 200; ++trial)
  {
    vtkSlicemapGrid g = MakeGrid(static_cast<int>(1 + random() % 3000), 1, 1, 2);
    g.Bounds[0] = static_cast<int>(random() % 20001) / 1000.0 - 10.0;
    g.Bounds[1] = g.Bounds[0] + static_cast<int>(1 + random() % 9999) / 1000.0;
    const double spacing = g.Spacing(0);
    for (int k = 0; k < 64; ++k)
    {
      const int i = static_cast<int>(random() % g.Dims[0]);
      const bool center = (random() % 2) != 0;
      const double point = center ? g.Center(0, i) : g.Bounds[0] + i * spacing;
      const double values[5] = { point, std::nextafter(point, -1e300), std::nextafter(point, 1e300),
        static_cast<float>(point), std::nextafterf(static_cast<float>(point), -1e30f) };
      for (double x : values)
      {
        const volatile float f = g.ColumnCoordinate(0, x);
        const volatile float shifted = f + (center ? 0.5f : 0.0f);
        const int below = static_cast<int>(std::floor(shifted));
        // the lattice points at or below x: i + 1 when x >= point, else i
        const int expected = x >= point ? i + 1 : i;
        Expect(below == (center ? expected : expected - 1),
          std::string(center ? "center " : "face ") + std::to_string(i) + " of " + Name(g) +
            ": x - point = " + std::to_string((x - point) / spacing) + " voxels, column " +
            std::to_string(f));
      }
    }
  }
}

int TestSlicemapGrid(int, char*[])
{
  std::mt19937 random(20261221);
  const int sizes[][3] = { { 5, 7, 33 }, { 3, 2, 32 }, { 4, 3, 64 }, { 6, 5, 1 }, { 2, 3, 97 },
    { 1, 1, 31 } };
  for (const auto& size : sizes)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      // the slicing axis takes the size that crosses word edges
      int dims[3] = { size[0], size[1], size[1] };
      dims[axis] = size[2];
      dims[axis == 0 ? 1 : 0] = size[0];
      TestRoundTrip(MakeGrid(dims[0], dims[1], dims[2], axis), random);
    }
  }
  TestSingleBits();
  TestClearPadding();
  TestGeometry();
  TestSubGrid();
  TestCopySlices(random);
  TestColumnCoordinate(random);
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
