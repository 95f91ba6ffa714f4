// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The only translation unit of Slicemap that includes OpenVDB's headers.
#include "vtkSlicemapOpenVDBGrids.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapTileSink.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtk_jsoncpp.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tools/SignedFloodFill.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <utility>

namespace
{
const char* const ExtentMinKey = "slicemap_extent_min";
const char* const ExtentMaxKey = "slicemap_extent_max";
const char* const ScalarTypeKey = "slicemap_vtk_scalar_type";
const char* const LabelTableKey = "slicemap_labels";

openvdb::CoordBBox BoxOf(const int extent[6])
{
  return openvdb::CoordBBox(openvdb::Coord(extent[0], extent[2], extent[4]),
    openvdb::Coord(extent[1], extent[3], extent[5]));
}

// Dense VTK memory (x fastest) to a sparse grid; a voxel is active iff its
// value is not 0 (the background). Multi-threaded, leaf by leaf.
template <typename GridT, typename T>
typename GridT::Ptr FromDense(const T* data, const openvdb::CoordBBox& box)
{
  using ValueT = typename GridT::ValueType;
  openvdb::tools::Dense<T, openvdb::tools::LayoutXYZ> dense(box, const_cast<T*>(data));
  typename GridT::Ptr grid = GridT::create(ValueT(0));
  openvdb::tools::copyFromDense(dense, *grid, ValueT(0));
  openvdb::tools::prune(grid->tree());
  return grid;
}

openvdb::math::Transform::Ptr TransformOf(vtkImageData* image)
{
  const double* origin = image->GetOrigin();
  const double* spacing = image->GetSpacing();
  const double* d = image->GetDirectionMatrix()->GetData(); // row major: d[3 * row + column]
  bool identity = true;
  for (int i = 0; i < 9; ++i)
  {
    identity = identity && d[i] == ((i % 4 == 0) ? 1.0 : 0.0);
  }
  if (identity)
  {
    // Not Transform(MapBase::Ptr): it re-derives the map from a decomposed
    // matrix and loses bits. Scaling the identity, then translating, stores
    // spacing and origin as given (a ScaleTranslateMap, or its uniform kind).
    openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(1.0);
    xform->preScale(openvdb::Vec3d(spacing[0], spacing[1], spacing[2]));
    xform->postTranslate(openvdb::Vec3d(origin[0], origin[1], origin[2]));
    return xform;
  }
  // OpenVDB applies maps to row vectors: world = index * M.
  openvdb::Mat4d m = openvdb::Mat4d::identity();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m(r, c) = d[3 * c + r] * spacing[r];
    }
    m(3, r) = origin[r];
  }
  return openvdb::math::Transform::createLinearTransform(m);
}

// Name, transform, class and Slicemap's metadata on `grid` (the label table
// when there is one), then the file.
void Save(const std::string& fileName, const openvdb::GridBase::Ptr& written,
  const std::string& gridName, int kind, vtkImageData* image, int scalarType,
  const std::string& labelTable)
{
  openvdb::GridBase& grid = *written;
  int extent[6];
  image->GetExtent(extent);
  grid.setName(gridName);
  grid.setTransform(TransformOf(image));
  grid.setGridClass(kind == vtkSlicemapOpenVDBGrids::FOG_GRID
      ? openvdb::GRID_FOG_VOLUME
      : (kind == vtkSlicemapOpenVDBGrids::LEVEL_SET ? openvdb::GRID_LEVEL_SET
                                                    : openvdb::GRID_UNKNOWN));
  grid.insertMeta(
    ExtentMinKey, openvdb::Vec3IMetadata(openvdb::Vec3i(extent[0], extent[2], extent[4])));
  grid.insertMeta(
    ExtentMaxKey, openvdb::Vec3IMetadata(openvdb::Vec3i(extent[1], extent[3], extent[5])));
  grid.insertMeta(ScalarTypeKey, openvdb::Int32Metadata(scalarType));
  if (!labelTable.empty())
  {
    grid.insertMeta(LabelTableKey, openvdb::StringMetadata(labelTable));
  }
  openvdb::MetaMap fileMeta;
  fileMeta.insertMeta("creator", openvdb::StringMetadata("Slicemap"));
  openvdb::io::File file(fileName);
  file.write(openvdb::GridCPtrVec{ written }, fileMeta); // a copy would re-derive the transform
  file.close();
}

// Inverse of TransformOf: exact for scale-and-translate maps.
bool DescribeTransform(const openvdb::math::Transform& xform,
  vtkSlicemapOpenVDBGrids::Volume& volume, std::string& error)
{
  if (!xform.isLinear())
  {
    error = "the grid's transform (" + xform.mapType() +
      ") is not linear; only linear transforms map onto vtkImageData";
    return false;
  }
  const openvdb::Mat4d m = xform.baseMap()->getAffineMap()->getConstMat4();
  bool diagonal = true;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      diagonal = diagonal && (r == c || m(r, c) == 0.0);
    }
  }
  for (int r = 0; r < 3; ++r)
  {
    volume.Origin[r] = m(3, r);
    if (diagonal)
    {
      volume.Spacing[r] = m(r, r);
      continue;
    }
    const double length = std::sqrt(m(r, 0) * m(r, 0) + m(r, 1) * m(r, 1) + m(r, 2) * m(r, 2));
    if (!(length > 0.0))
    {
      error = "the grid's transform is singular";
      return false;
    }
    volume.Spacing[r] = length;
    for (int c = 0; c < 3; ++c)
    {
      volume.Direction[3 * c + r] = m(r, c) / length;
    }
  }
  return true;
}

template <typename GridT>
int NaturalType();
template <>
int NaturalType<openvdb::BoolGrid>()
{
  return VTK_UNSIGNED_CHAR;
}
template <>
int NaturalType<openvdb::FloatGrid>()
{
  return VTK_FLOAT;
}
template <>
int NaturalType<openvdb::DoubleGrid>()
{
  return VTK_DOUBLE;
}
template <>
int NaturalType<openvdb::Int32Grid>()
{
  return VTK_INT;
}
template <>
int NaturalType<openvdb::Int64Grid>()
{
  return VTK_LONG_LONG;
}

// Bits b of `byte` spread to bits 8b (a byte of slices along y, where a
// leaf's mask keeps z fastest, then y).
struct BitSpread
{
  uint64_t Table[256];
  BitSpread()
  {
    for (int b = 0; b < 256; ++b)
    {
      this->Table[b] = 0;
      for (int i = 0; i < 8; ++i)
      {
        this->Table[b] |= static_cast<uint64_t>((b >> i) & 1) << (8 * i);
      }
    }
  }
};
const BitSpread Spread;

using LeafMask = openvdb::util::NodeMask<3>;

// The width in voxels of a level-1 node (128 in the 5-4-3 trees), whose
// children are the leaves: a wholly set cube of it is one tile of a level-2
// node.
constexpr int RegionWidth = openvdb::BoolTree::RootNodeType::ChildNodeType::ChildNodeType::DIM;

// One 8^3 block of a tile: the leaf's origin (index space) and its mask.
struct Block
{
  openvdb::Coord Origin;
  LeafMask Mask;
};

// The blocks of a square of a tile: partly set (leaves) and wholly set (tiles).
struct Blocks
{
  std::vector<Block> Leaves;
  std::vector<openvdb::Coord> Full;
};

// A grid built from packed slicemap tiles (see NewTileGrid). Voxel (u, v, s)
// of the column space is index (x, y, z) of the grid by the slicing axis, as
// in vtkSlicemapGrid; a byte of a column's word (8 slices) is one row of a
// leaf's mask, set with a shift or a table lookup.
template <typename GridT>
class TileGrid : public vtkSlicemapTileSink
{
public:
  using ValueT = typename GridT::ValueType;
  using TreeT = typename GridT::TreeType;
  using LeafT = typename TreeT::LeafNodeType;

  explicit TileGrid(int kind)
    : Kind(kind)
  {
  }

  bool BeginGrid(const vtkSlicemapGrid& grid, std::string&) override
  {
    this->Grid = grid;
    this->Result = GridT::create(ValueT(0));
    return true;
  }

  // The tile in squares of 128 x 128 columns (a level-1 node's width), in
  // parallel: each square builds a tree of its own, where a wholly set 128^3
  // region is one tile (not 4,096 tiles of 8^3 added in turn by one
  // accessor); the trees are then merged, their nodes moved.
  bool AddTile(
    int u0, int v0, int width, int height, const uint32_t* words, std::string& error) override
  {
    try
    {
      const int uFirst = u0 / RegionWidth, vFirst = v0 / RegionWidth;
      const int uSquares = (u0 + width - 1) / RegionWidth - uFirst + 1;
      const int vSquares = (v0 + height - 1) / RegionWidth - vFirst + 1;
      std::vector<typename TreeT::Ptr> trees(static_cast<size_t>(uSquares) * vSquares);
      vtkSMPTools::For(0, static_cast<vtkIdType>(trees.size()),
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType i = begin; i < end; ++i)
          {
            const int uSquare = (uFirst + static_cast<int>(i % uSquares)) * RegionWidth;
            const int vSquare = (vFirst + static_cast<int>(i / uSquares)) * RegionWidth;
            trees[i] = this->BuildSquare(u0, v0, width, height, words, uSquare, vSquare);
          }
        });
      for (const auto& tree : trees)
      {
        this->Result->tree().merge(*tree, openvdb::MERGE_ACTIVE_STATES);
      }
    }
    catch (const std::exception& exception)
    {
      error = exception.what();
      return false;
    }
    return true;
  }

  vtkSlicemapGrid Grid;
  typename GridT::Ptr Result;
  int Kind;

private:
  // Index-space origin of the block at column (u, v), slice s.
  openvdb::Coord Index(int u, int v, int s) const
  {
    const int axis = this->Grid.Axis;
    return axis == 2 ? openvdb::Coord(u, v, s)
                     : (axis == 1 ? openvdb::Coord(u, s, v) : openvdb::Coord(s, u, v));
  }

  // Byte `byte` of slices of column (du, dv) of a block into its mask words
  // (mask word x & 7 holds bits (y & 7) * 8 + (z & 7)).
  void Place(uint32_t byte, int du, int dv, uint64_t mask[8]) const
  {
    const int axis = this->Grid.Axis;
    if (axis == 2)
    {
      mask[du] |= static_cast<uint64_t>(byte) << (8 * dv);
    }
    else if (axis == 1)
    {
      mask[du] |= Spread.Table[byte] << dv;
    }
    else
    {
      for (; byte; byte &= byte - 1)
      {
        mask[__builtin_ctz(byte)] |= uint64_t(1) << (8 * du + dv);
      }
    }
  }

  // The blocks of one row of blocks (columns v in [vBlock, vBlock + 8)) of a
  // tile, over its columns u in [uBegin, uEnd).
  void ScanRow(int u0, int v0, int width, int height, const uint32_t* words, int vBlock, int uBegin,
    int uEnd, Blocks& local) const
  {
    const vtkIdType planeSize = static_cast<vtkIdType>(width) * height;
    const vtkIdType wordsPerColumn = this->Grid.WordsPerColumn();
    const int vLo = std::max(vBlock, v0), vHi = std::min(vBlock + 8, v0 + height);
    // plane by plane, each plane's rows read in order (not column by column:
    // a column's words lie a plane apart)
    for (vtkIdType w = 0; w < wordsPerColumn; ++w)
    {
      for (int uBlock = uBegin / 8 * 8; uBlock < uEnd; uBlock += 8)
      {
        const int uLo = std::max(uBlock, uBegin), uHi = std::min(uBlock + 8, uEnd);
        const bool whole = uHi - uLo == 8 && vHi - vLo == 8;
        uint32_t any = 0, all = ~0u;
        uint32_t column[8][8] = {};
        for (int v = vLo; v < vHi; ++v)
        {
          const uint32_t* row = words + w * planeSize + static_cast<vtkIdType>(v - v0) * width;
          for (int u = uLo; u < uHi; ++u)
          {
            const uint32_t word = row[u - u0];
            column[v - vBlock][u - uBlock] = word;
            any |= word;
            all &= word;
          }
        }
        if (any != 0)
        {
          this->AddBlocks(column, whole ? all : 0u, uBlock, vBlock, static_cast<int>(w), local);
        }
      }
    }
  }

  // The four blocks of slices of one word of an 8 x 8 block of columns;
  // `all` has the bytes set in every column.
  void AddBlocks(
    const uint32_t column[8][8], uint32_t all, int uBlock, int vBlock, int w, Blocks& local) const
  {
    for (int b = 0; b < 4; ++b)
    {
      const int s = 32 * w + 8 * b;
      if (s >= this->Grid.NS())
      {
        return;
      }
      if (((all >> (8 * b)) & 0xFFu) == 0xFFu && s + 8 <= this->Grid.NS())
      {
        local.Full.push_back(this->Index(uBlock, vBlock, s));
        continue;
      }
      uint64_t mask[8] = {};
      bool set = false;
      for (int dv = 0; dv < 8; ++dv)
      {
        for (int du = 0; du < 8; ++du)
        {
          const uint32_t byte = (column[dv][du] >> (8 * b)) & 0xFFu;
          if (byte)
          {
            this->Place(byte, du, dv, mask);
            set = true;
          }
        }
      }
      if (set)
      {
        Block block;
        block.Origin = this->Index(uBlock, vBlock, s);
        for (int x = 0; x < 8; ++x)
        {
          block.Mask.getWord<uint64_t>(x) = mask[x];
        }
        local.Leaves.push_back(block);
      }
    }
  }

  // The tree of the tile's columns in the square [uSquare, uSquare + 128) x
  // [vSquare, vSquare + 128): leaves OR-ed (a block a tile border crosses
  // comes in parts), wholly set blocks as active tiles, 128^3 ones of them
  // as one tile.
  typename TreeT::Ptr BuildSquare(
    int u0, int v0, int width, int height, const uint32_t* words, int uSquare, int vSquare) const
  {
    Blocks blocks;
    const int uBegin = std::max(uSquare, u0), uEnd = std::min(uSquare + RegionWidth, u0 + width);
    const int vEnd = std::min(vSquare + RegionWidth, v0 + height);
    for (int vBlock = std::max(vSquare, v0) / 8 * 8; vBlock < vEnd; vBlock += 8)
    {
      this->ScanRow(u0, v0, width, height, words, vBlock, uBegin, uEnd, blocks);
    }
    auto tree = std::make_shared<TreeT>(ValueT(0));
    openvdb::tree::ValueAccessor<TreeT> access(*tree);
    // wholly set blocks of each 128^3 region of the square, by its slices
    const int axis = this->Grid.Axis;
    std::vector<int> full(this->Grid.NS() / RegionWidth + 1, 0);
    for (const openvdb::Coord& origin : blocks.Full)
    {
      ++full[origin[axis] / RegionWidth];
    }
    constexpr int blocksPerRegion = (RegionWidth / 8) * (RegionWidth / 8) * (RegionWidth / 8);
    for (const openvdb::Coord& origin : blocks.Full)
    {
      int& count = full[origin[axis] / RegionWidth];
      if (count < blocksPerRegion)
      {
        access.addTile(1, origin, ValueT(1), true);
      }
      else if (count == blocksPerRegion) // the region's first block: its tile, once
      {
        access.addTile(2, this->Index(uSquare, vSquare, origin[axis] / RegionWidth * RegionWidth),
          ValueT(1), true);
        ++count;
      }
    }
    for (const Block& block : blocks.Leaves)
    {
      LeafT* leaf = access.touchLeaf(block.Origin);
      LeafMask mask = leaf->getValueMask();
      mask |= block.Mask;
      leaf->setValueMask(mask);
      SetValues(*leaf, block.Mask);
    }
    return tree;
  }

  // The value of every voxel a block set: true (a bool leaf's values are its
  // active voxels), or 1 (fog).
  static void SetValues(openvdb::BoolTree::LeafNodeType& leaf, const LeafMask&)
  {
    leaf.buffer() = openvdb::BoolTree::LeafNodeType::Buffer(leaf.getValueMask());
  }
  static void SetValues(openvdb::FloatTree::LeafNodeType& leaf, const LeafMask& added)
  {
    for (auto on = added.beginOn(); on; ++on)
    {
      leaf.setValueOnly(on.pos(), 1.0f);
    }
  }
};

// Values over the box into a new array of the grid's natural VTK type.
template <typename GridT>
vtkSmartPointer<vtkDataArray> ToDense(const openvdb::GridBase& base, const openvdb::CoordBBox& box)
{
  using ValueT = typename GridT::ValueType;
  using DenseValueT = typename std::conditional<std::is_same<ValueT, bool>::value, unsigned char,
    typename std::conditional<std::is_same<ValueT, openvdb::Int64>::value, long long,
      ValueT>::type>::type;
  vtkSmartPointer<vtkDataArray> array =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(NaturalType<GridT>()));
  if (!array->Allocate(static_cast<vtkIdType>(box.volume())))
  {
    return nullptr;
  }
  array->SetNumberOfTuples(static_cast<vtkIdType>(box.volume()));
  openvdb::tools::Dense<DenseValueT, openvdb::tools::LayoutXYZ> dense(
    box, static_cast<DenseValueT*>(array->GetVoidPointer(0)));
  openvdb::tools::copyToDense(static_cast<const GridT&>(base), dense);
  return array;
}

// The grid `gridName` (the file's first when empty) of `fileName`, as `name`,
// with the file's grid names in `volume`; null (with `error`) when none.
openvdb::GridBase::Ptr ReadGrid(const std::string& fileName, const std::string& gridName,
  vtkSlicemapOpenVDBGrids::Volume& volume, std::string& name, std::string& error)
{
  openvdb::io::File file(fileName);
  file.open();
  for (auto name = file.beginName(); name != file.endName(); ++name)
  {
    volume.GridNames.push_back(name.gridName());
  }
  if (volume.GridNames.empty())
  {
    error = "the file holds no grids";
    return nullptr;
  }
  name = gridName.empty() ? volume.GridNames.front() : gridName;
  if (!file.hasGrid(name))
  {
    error = "the file has no grid named '" + name + "' (it has:";
    for (const auto& n : volume.GridNames)
    {
      error += " '" + n + "'";
    }
    error += ")";
    return nullptr;
  }
  openvdb::GridBase::Ptr grid = file.readGrid(name);
  file.close();
  return grid;
}

// The VTK scalar type of the grid's values; false for an unsupported grid type.
bool DescribeValues(const openvdb::GridBase& grid, const std::string& name,
  vtkSlicemapOpenVDBGrids::Volume& volume, std::string& error)
{
  if (grid.isType<openvdb::BoolGrid>())
  {
    volume.ScalarType = NaturalType<openvdb::BoolGrid>();
  }
  else if (grid.isType<openvdb::FloatGrid>())
  {
    volume.ScalarType = NaturalType<openvdb::FloatGrid>();
  }
  else if (grid.isType<openvdb::DoubleGrid>())
  {
    volume.ScalarType = NaturalType<openvdb::DoubleGrid>();
  }
  else if (grid.isType<openvdb::Int32Grid>())
  {
    volume.ScalarType = NaturalType<openvdb::Int32Grid>();
  }
  else if (grid.isType<openvdb::Int64Grid>())
  {
    volume.ScalarType = NaturalType<openvdb::Int64Grid>();
  }
  else
  {
    error = "grid '" + name + "' holds " + grid.valueType() +
      " values; supported are bool, float, double, int32 and int64";
    return false;
  }
  return true;
}

// The extent (and scalar type) Slicemap wrote, or the active voxels' bounding
// box of a grid from elsewhere; false when that is empty.
bool DescribeExtent(const openvdb::GridBase& grid, const std::string& name,
  vtkSlicemapOpenVDBGrids::Volume& volume, std::string& error)
{
  auto lo = grid.getMetadata<openvdb::Vec3IMetadata>(ExtentMinKey);
  auto hi = grid.getMetadata<openvdb::Vec3IMetadata>(ExtentMaxKey);
  auto type = grid.getMetadata<openvdb::Int32Metadata>(ScalarTypeKey);
  openvdb::CoordBBox box;
  if (lo && hi)
  {
    box = openvdb::CoordBBox(openvdb::Coord(lo->value()), openvdb::Coord(hi->value()));
    volume.WrittenBySlicemap = true;
  }
  else
  {
    box = grid.evalActiveVoxelBoundingBox();
  }
  if (box.empty())
  {
    error = "grid '" + name + "' has no active voxels, so no extent to read";
    return false;
  }
  if (type)
  {
    vtkSmartPointer<vtkDataArray> probe =
      vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type->value()));
    if (probe)
    {
      volume.ScalarType = type->value();
    }
  }
  volume.Extent[0] = box.min().x();
  volume.Extent[1] = box.max().x();
  volume.Extent[2] = box.min().y();
  volume.Extent[3] = box.max().y();
  volume.Extent[4] = box.min().z();
  volume.Extent[5] = box.max().z();
  return true;
}
}

namespace
{
// A label grid holds int32 values: integer scalars, none negative nor past 2^31 - 1.
bool CheckLabels(vtkDataArray* scalars, std::string& error)
{
  const int type = scalars->GetDataType();
  if (type == VTK_FLOAT || type == VTK_DOUBLE)
  {
    error = std::string("a label grid holds integers, not ") + scalars->GetDataTypeAsString();
    return false;
  }
  double range[2];
  scalars->GetRange(range, 0);
  if (scalars->GetNumberOfTuples() > 0 && (range[0] < 0.0 || range[1] > VTK_INT_MAX))
  {
    std::ostringstream text;
    text << "labels in [" << range[0] << ", " << range[1] << "] do not fit a label grid's [0, "
         << VTK_INT_MAX << "]";
    error = text.str();
    return false;
  }
  return true;
}

// The grid of `kind` holding `scalars` over `box`; null (with `error`) for a
// type VTK's templates do not cover.
// The voxels of dense `data` (x fastest over `box`) that `keep` takes, set
// active in `grid` at their values: block rows of 8^3 in parallel, each into a
// tree of its own, merged (their nodes moved).
template <typename T, typename Keep>
void AddActive(const T* data, const openvdb::CoordBBox& box, Keep keep, openvdb::FloatGrid& grid)
{
  const openvdb::Coord size = box.dim();
  const int rowsY = (size.y() + 7) / 8, rowsZ = (size.z() + 7) / 8;
  std::vector<openvdb::FloatTree::Ptr> trees(static_cast<size_t>(rowsY) * rowsZ);
  const float background = grid.background();
  vtkSMPTools::For(0, static_cast<vtkIdType>(trees.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType r = begin; r < end; ++r)
      {
        auto tree = std::make_shared<openvdb::FloatTree>(background);
        openvdb::tree::ValueAccessor<openvdb::FloatTree> access(*tree);
        const int y0 = static_cast<int>(r % rowsY) * 8, z0 = static_cast<int>(r / rowsY) * 8;
        for (int z = z0; z < std::min(z0 + 8, size.z()); ++z)
        {
          for (int y = y0; y < std::min(y0 + 8, size.y()); ++y)
          {
            const T* row = data + (static_cast<vtkIdType>(z) * size.y() + y) * size.x();
            for (int x = 0; x < size.x(); ++x)
            {
              if (keep(row[x]))
              {
                access.setValueOn(box.min().offsetBy(x, y, z), static_cast<float>(row[x]));
              }
            }
          }
        }
        trees[r] = tree;
      }
    });
  for (const auto& tree : trees)
  {
    grid.tree().merge(*tree, openvdb::MERGE_ACTIVE_STATES);
  }
}

// The voxels nearer than the background of a narrow-band level set whose
// band was added by AddActive: the others, inactive, at -background inside
// and +background outside, by the band's signs.
void FinishLevelSet(openvdb::FloatGrid& grid)
{
  openvdb::tools::signedFloodFill(grid.tree());
  openvdb::tools::pruneLevelSet(grid.tree());
}

// Dense distances (x fastest over `box`) as a narrow-band level set of
// `background`.
template <typename T>
openvdb::FloatGrid::Ptr LevelSetFromDense(
  const T* data, const openvdb::CoordBBox& box, float background)
{
  openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(background);
  AddActive(
    data, box, [background](T value) { return std::fabs(value) < background; }, *grid);
  FinishLevelSet(*grid);
  return grid;
}

// A level set of `scalars`, its background their largest |value|.
openvdb::GridBase::Ptr DensifyLevelSet(
  vtkDataArray* scalars, const openvdb::CoordBBox& box, std::string& error)
{
  const std::string name = scalars->GetName() ? scalars->GetName() : "";
  if (scalars->GetDataType() != VTK_FLOAT && scalars->GetDataType() != VTK_DOUBLE)
  {
    error = "a level set needs signed distances in a float or double array; '" + name + "' is " +
      scalars->GetDataTypeAsString();
    return nullptr;
  }
  double range[2];
  scalars->GetRange(range);
  const float background = static_cast<float>(std::max(std::fabs(range[0]), std::fabs(range[1])));
  if (!(background > 0.0f) || !std::isfinite(background))
  {
    error = "a level set needs finite distances, not all 0; '" + name + "' ranges over [" +
      std::to_string(range[0]) + ", " + std::to_string(range[1]) + "]";
    return nullptr;
  }
  const void* data = scalars->GetVoidPointer(0);
  return scalars->GetDataType() == VTK_FLOAT
    ? LevelSetFromDense(static_cast<const float*>(data), box, background)
    : LevelSetFromDense(static_cast<const double*>(data), box, background);
}

openvdb::GridBase::Ptr Densify(
  vtkDataArray* scalars, int kind, const openvdb::CoordBBox& box, std::string& error)
{
  if (kind == vtkSlicemapOpenVDBGrids::LEVEL_SET)
  {
    return DensifyLevelSet(scalars, box, error);
  }
  openvdb::GridBase::Ptr grid;
  const void* data = scalars->GetVoidPointer(0);
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(
      if (kind == vtkSlicemapOpenVDBGrids::FOG_GRID) {
        grid = FromDense<openvdb::FloatGrid>(static_cast<const VTK_TT*>(data), box);
      } else if (kind == vtkSlicemapOpenVDBGrids::LABEL_GRID) {
        grid = FromDense<openvdb::Int32Grid>(static_cast<const VTK_TT*>(data), box);
      } else { grid = FromDense<openvdb::BoolGrid>(static_cast<const VTK_TT*>(data), box); });
    default:
      error = std::string("unsupported array type ") + scalars->GetDataTypeAsString();
  }
  return grid;
}
}

namespace
{
// Dense VTK memory (x fastest) over `box` into `grid`, as FromDense.
template <typename T>
void CopyInto(T* data, const openvdb::CoordBBox& box, openvdb::Int32Grid& grid)
{
  openvdb::tools::Dense<T, openvdb::tools::LayoutXYZ> dense(box, data);
  openvdb::tools::copyFromDense(dense, grid, 0);
}

// A label grid built from a voxelizer's slabs of labels (see NewTileGrid):
// each slab copied into the one Int32Grid as the dense path copies the whole.
class LabelGrid : public vtkSlicemapTileSink
{
public:
  bool BeginGrid(const vtkSlicemapGrid& grid, std::string&) override
  {
    this->Grid = grid;
    this->Result = openvdb::Int32Grid::create(0);
    return true;
  }

  bool AddTile(int, int, int, int, const uint32_t*, std::string& error) override
  {
    error = "a label grid takes labels, not packed tiles";
    return false;
  }

  bool AcceptsLabels() const override { return true; }

  bool AddLabels(const int extent[6], vtkDataArray* labels, std::string& error) override
  {
    if (!this->Result || !CheckLabels(labels, error))
    {
      error = this->Result ? error : "no grid was begun";
      return false;
    }
    try
    {
      const openvdb::CoordBBox box = BoxOf(extent);
      void* data = labels->GetVoidPointer(0);
      switch (labels->GetDataType())
      {
        vtkTemplateMacro(CopyInto(static_cast<VTK_TT*>(data), box, *this->Result));
      }
    }
    catch (const std::exception& exception)
    {
      error = exception.what();
      return false;
    }
    this->ScalarType = labels->GetDataType();
    return true;
  }

  vtkSlicemapGrid Grid;
  openvdb::Int32Grid::Ptr Result;
  int ScalarType = VTK_UNSIGNED_CHAR;
};

// A level set or fog grid built from a voxelizer's values, box by box (see
// NewTileGrid): a level set's voxels nearer than the band's clamp, a fog's
// voxels not 0, as the dense path takes them.
class ValueGrid : public vtkSlicemapTileSink
{
public:
  ValueGrid(int kind, const std::string& name)
    : Kind(kind)
    , Name(name)
  {
  }

  bool BeginGrid(const vtkSlicemapGrid& grid, std::string&) override
  {
    this->Grid = grid;
    this->Result = nullptr;
    return true;
  }

  bool AddTile(int, int, int, int, const uint32_t*, std::string& error) override
  {
    error = "a " + this->Name + " grid takes values, not packed tiles";
    return false;
  }

  const char* ValuesName() const override { return this->Name.c_str(); }

  bool AddValues(
    const int extent[6], vtkDataArray* values, double clamp, std::string& error) override
  {
    const openvdb::CoordBBox box = BoxOf(extent);
    if (!values || values->GetDataType() != VTK_FLOAT || values->GetNumberOfComponents() != 1 ||
      values->GetNumberOfTuples() != static_cast<vtkIdType>(box.volume()))
    {
      error = "the values are not one float a voxel of the extent";
      return false;
    }
    const bool levelSet = this->Kind == vtkSlicemapOpenVDBGrids::LEVEL_SET;
    const auto background = static_cast<float>(levelSet ? clamp : 0.0);
    try
    {
      if (!this->Result)
      {
        this->Result = openvdb::FloatGrid::create(background);
      }
      const float* data = static_cast<vtkFloatArray*>(values)->GetPointer(0);
      if (levelSet)
      {
        AddActive(
          data, box, [background](float v) { return std::fabs(v) < background; }, *this->Result);
      }
      else
      {
        AddActive(
          data, box, [](float v) { return v != 0.0f; }, *this->Result);
      }
    }
    catch (const std::exception& exception)
    {
      error = exception.what();
      return false;
    }
    return true;
  }

  vtkSlicemapGrid Grid;
  openvdb::FloatGrid::Ptr Result;
  int Kind;
  std::string Name;
};
}

namespace vtkSlicemapOpenVDBGrids
{
bool Write(const std::string& fileName, vtkImageData* image, vtkDataArray* scalars,
  const std::string& gridName, int kind, const std::string& labelTable, vtkIdType& activeVoxels,
  std::string& error)
{
  int extent[6];
  image->GetExtent(extent);
  if (extent[0] > extent[1] || extent[2] > extent[3] || extent[4] > extent[5])
  {
    error = "the image is empty";
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    error = "the array '" + std::string(scalars->GetName() ? scalars->GetName() : "") + "' has " +
      std::to_string(scalars->GetNumberOfComponents()) + " components; a grid holds one";
    return false;
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    error = "the array has " + std::to_string(scalars->GetNumberOfTuples()) +
      " values but the image has " + std::to_string(image->GetNumberOfPoints()) + " points";
    return false;
  }
  const double* spacing = image->GetSpacing();
  const double* origin = image->GetOrigin();
  for (int a = 0; a < 3; ++a)
  {
    if (!(spacing[a] != 0.0) || !std::isfinite(spacing[a]) || !std::isfinite(origin[a]))
    {
      std::ostringstream text;
      text << "the image's spacing (" << spacing[0] << ", " << spacing[1] << ", " << spacing[2]
           << ") and origin must be finite and the spacing non-zero";
      error = text.str();
      return false;
    }
  }
  if (kind == LABEL_GRID && !CheckLabels(scalars, error))
  {
    return false;
  }
  try
  {
    openvdb::initialize();
    openvdb::GridBase::Ptr grid = Densify(scalars, kind, BoxOf(extent), error);
    if (!grid)
    {
      return false;
    }
    activeVoxels = static_cast<vtkIdType>(grid->activeVoxelCount());
    Save(fileName, grid, gridName, kind, image, scalars->GetDataType(), labelTable);
  }
  catch (const std::exception& exception)
  {
    error = exception.what();
    return false;
  }
  return true;
}

std::string LabelTableJSON(vtkFieldData* fields)
{
  vtkDataArray* ids = fields ? fields->GetArray("LabelIds") : nullptr;
  if (!ids)
  {
    return std::string();
  }
  auto* names = vtkStringArray::SafeDownCast(fields->GetAbstractArray("LabelNames"));
  vtkDataArray* counts = fields->GetArray("LabelVoxelCounts");
  vtkDataArray* volumes = fields->GetArray("LabelVolumes");
  vtkDataArray* contested = fields->GetArray("ContestedVoxels");
  Json::Value table(Json::objectValue), labels(Json::arrayValue);
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
  {
    Json::Value label(Json::objectValue);
    const auto id = static_cast<Json::Int64>(ids->GetTuple1(i));
    label["id"] = id;
    label["name"] = names ? names->GetValue(i) : "label " + std::to_string(id);
    label["voxels"] =
      counts ? Json::Value(static_cast<Json::Int64>(counts->GetTuple1(i))) : Json::Value();
    label["volume"] = volumes ? Json::Value(volumes->GetTuple1(i)) : Json::Value();
    labels.append(label);
  }
  table["labels"] = labels;
  table["contested_voxels"] =
    contested ? Json::Value(static_cast<Json::Int64>(contested->GetTuple1(0))) : Json::Value();
  Json::StreamWriterBuilder builder;
  builder["indentation"] = "";
  return Json::writeString(builder, table);
}

bool AddLabelTable(const std::string& json, vtkFieldData* fields, std::string& error)
{
  Json::Value table;
  std::string parseErrors;
  Json::CharReaderBuilder builder;
  std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  if (!reader->parse(json.data(), json.data() + json.size(), &table, &parseErrors) ||
    !table.isObject() || !table["labels"].isArray())
  {
    error = "its label table is not a JSON object with a \"labels\" list: " + parseErrors;
    return false;
  }
  vtkNew<vtkIntArray> ids;
  vtkNew<vtkStringArray> names;
  vtkNew<vtkIdTypeArray> counts, contested;
  vtkNew<vtkDoubleArray> volumes;
  ids->SetName("LabelIds");
  names->SetName("LabelNames");
  counts->SetName("LabelVoxelCounts");
  volumes->SetName("LabelVolumes");
  contested->SetName("ContestedVoxels");
  bool counted = true, measured = true;
  for (const Json::Value& label : table["labels"])
  {
    if (!label.isObject() || !label["id"].isIntegral())
    {
      error = "a label of its label table has no integer \"id\"";
      return false;
    }
    ids->InsertNextValue(label["id"].asInt());
    names->InsertNextValue(
      label["name"].isString() ? label["name"].asString() : "label " + label["id"].asString());
    counted = counted && label["voxels"].isIntegral();
    measured = measured && label["volume"].isNumeric();
    counts->InsertNextValue(counted ? static_cast<vtkIdType>(label["voxels"].asInt64()) : 0);
    volumes->InsertNextValue(measured ? label["volume"].asDouble() : 0.0);
  }
  fields->AddArray(ids);
  fields->AddArray(names);
  if (counted)
  {
    fields->AddArray(counts);
  }
  if (measured)
  {
    fields->AddArray(volumes);
  }
  if (table["contested_voxels"].isIntegral())
  {
    contested->InsertNextValue(static_cast<vtkIdType>(table["contested_voxels"].asInt64()));
    fields->AddArray(contested);
  }
  return true;
}

bool Read(
  const std::string& fileName, const std::string& gridName, Volume& volume, std::string& error)
{
  volume = Volume();
  try
  {
    openvdb::initialize();
    std::string name;
    openvdb::GridBase::Ptr grid = ReadGrid(fileName, gridName, volume, name, error);
    if (!grid)
    {
      return false;
    }
    volume.Name = grid->getName();
    volume.GridType = grid->valueType();
    if (!DescribeValues(*grid, name, volume, error) ||
      !DescribeTransform(grid->transform(), volume, error) ||
      !DescribeExtent(*grid, name, volume, error))
    {
      return false;
    }
    volume.ActiveVoxels = static_cast<vtkIdType>(grid->activeVoxelCount());
    if (auto table = grid->getMetadata<openvdb::StringMetadata>(LabelTableKey))
    {
      volume.LabelTable = table->value();
    }
    volume.Grid = grid;
  }
  catch (const std::exception& exception)
  {
    error = exception.what();
    return false;
  }
  return true;
}

vtkSmartPointer<vtkDataArray> Values(const Volume& volume, std::string& error)
{
  const auto* grid = static_cast<const openvdb::GridBase*>(volume.Grid.get());
  if (!grid)
  {
    error = "no grid is loaded";
    return nullptr;
  }
  vtkSmartPointer<vtkDataArray> values;
  try
  {
    const openvdb::CoordBBox box = BoxOf(volume.Extent);
    if (grid->isType<openvdb::BoolGrid>())
    {
      values = ToDense<openvdb::BoolGrid>(*grid, box);
    }
    else if (grid->isType<openvdb::FloatGrid>())
    {
      values = ToDense<openvdb::FloatGrid>(*grid, box);
    }
    else if (grid->isType<openvdb::DoubleGrid>())
    {
      values = ToDense<openvdb::DoubleGrid>(*grid, box);
    }
    else if (grid->isType<openvdb::Int32Grid>())
    {
      values = ToDense<openvdb::Int32Grid>(*grid, box);
    }
    else
    {
      values = ToDense<openvdb::Int64Grid>(*grid, box);
    }
  }
  catch (const std::exception& exception)
  {
    error = exception.what();
    return nullptr;
  }
  if (!values)
  {
    error = "cannot allocate " + std::to_string(BoxOf(volume.Extent).volume()) + " values";
    return nullptr;
  }
  if (values->GetDataType() != volume.ScalarType)
  {
    vtkSmartPointer<vtkDataArray> converted =
      vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(volume.ScalarType));
    converted->DeepCopy(values);
    values = converted;
  }
  values->SetName(volume.Name.c_str());
  return values;
}

std::unique_ptr<vtkSlicemapTileSink> NewTileGrid(int kind, const std::string& valuesName)
{
  openvdb::initialize();
  if (kind == LEVEL_SET || (kind == FOG_GRID && !valuesName.empty()))
  {
    return std::unique_ptr<vtkSlicemapTileSink>(
      new ValueGrid(kind, kind == LEVEL_SET ? "SignedDistance" : valuesName));
  }
  if (kind == LABEL_GRID)
  {
    return std::unique_ptr<vtkSlicemapTileSink>(new LabelGrid());
  }
  if (kind == FOG_GRID)
  {
    return std::unique_ptr<vtkSlicemapTileSink>(new TileGrid<openvdb::FloatGrid>(kind));
  }
  return std::unique_ptr<vtkSlicemapTileSink>(new TileGrid<openvdb::BoolGrid>(kind));
}

namespace
{
template <typename BuiltT>
bool WriteBuilt(BuiltT& built, int kind, int scalarType, const std::string& fileName,
  const std::string& gridName, const std::string& labelTable, vtkIdType& activeVoxels,
  std::string& error)
{
  if (!built.Result)
  {
    error = "no grid was built (the voxelizer sent no tiles)";
    return false;
  }
  vtkNew<vtkImageData> geometry;
  int extent[6];
  double origin[3], spacing[3];
  built.Grid.GetImageGeometry(extent, origin, spacing);
  geometry->SetExtent(extent);
  geometry->SetOrigin(origin);
  geometry->SetSpacing(spacing);
  try
  {
    openvdb::tools::prune(built.Result->tree());
    activeVoxels = static_cast<vtkIdType>(built.Result->activeVoxelCount());
    Save(fileName, built.Result, gridName, kind, geometry, scalarType, labelTable);
  }
  catch (const std::exception& exception)
  {
    error = exception.what();
    return false;
  }
  return true;
}
}

bool WriteTileGrid(vtkSlicemapTileSink* sink, const std::string& fileName,
  const std::string& gridName, const std::string& labelTable, vtkIdType& activeVoxels,
  std::string& error)
{
  if (auto* labels = dynamic_cast<LabelGrid*>(sink))
  {
    return WriteBuilt(
      *labels, LABEL_GRID, labels->ScalarType, fileName, gridName, labelTable, activeVoxels, error);
  }
  if (auto* values = dynamic_cast<ValueGrid*>(sink))
  {
    if (values->Result && values->Kind == LEVEL_SET)
    {
      FinishLevelSet(*values->Result);
    }
    return WriteBuilt(
      *values, values->Kind, VTK_FLOAT, fileName, gridName, "", activeVoxels, error);
  }
  if (auto* fog = dynamic_cast<TileGrid<openvdb::FloatGrid>*>(sink))
  {
    return WriteBuilt(
      *fog, fog->Kind, VTK_UNSIGNED_CHAR, fileName, gridName, "", activeVoxels, error);
  }
  if (auto* mask = dynamic_cast<TileGrid<openvdb::BoolGrid>*>(sink))
  {
    return WriteBuilt(
      *mask, mask->Kind, VTK_UNSIGNED_CHAR, fileName, gridName, "", activeVoxels, error);
  }
  error = "the sink is not a grid of NewTileGrid()";
  return false;
}
}
