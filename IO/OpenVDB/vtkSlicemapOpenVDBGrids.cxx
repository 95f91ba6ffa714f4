// The only translation unit of Slicemap that includes OpenVDB's headers.
#include "vtkSlicemapOpenVDBGrids.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkSmartPointer.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Prune.h>

#include <cmath>
#include <sstream>

namespace
{
const char* const ExtentMinKey = "slicemap_extent_min";
const char* const ExtentMaxKey = "slicemap_extent_max";
const char* const ScalarTypeKey = "slicemap_vtk_scalar_type";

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

// Inverse of TransformOf: exact for scale-and-translate maps.
bool DescribeTransform(const openvdb::math::Transform& xform, vtkSlicemapOpenVDBGrids::Volume& volume,
  std::string& error)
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

namespace vtkSlicemapOpenVDBGrids
{
bool Write(const std::string& fileName, vtkImageData* image, vtkDataArray* scalars,
  const std::string& gridName, int kind, vtkIdType& activeVoxels, std::string& error)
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
  try
  {
    openvdb::initialize();
    const openvdb::CoordBBox box = BoxOf(extent);
    openvdb::GridBase::Ptr grid;
    const void* data = scalars->GetVoidPointer(0);
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(if (kind == FOG_GRID) {
        grid = FromDense<openvdb::FloatGrid>(static_cast<const VTK_TT*>(data), box);
      } else { grid = FromDense<openvdb::BoolGrid>(static_cast<const VTK_TT*>(data), box); });
      default:
        error = std::string("unsupported array type ") + scalars->GetDataTypeAsString();
        return false;
    }
    grid->setName(gridName);
    grid->setTransform(TransformOf(image));
    grid->setGridClass(kind == FOG_GRID ? openvdb::GRID_FOG_VOLUME : openvdb::GRID_UNKNOWN);
    grid->insertMeta(ExtentMinKey, openvdb::Vec3IMetadata(openvdb::Vec3i(extent[0], extent[2], extent[4])));
    grid->insertMeta(ExtentMaxKey, openvdb::Vec3IMetadata(openvdb::Vec3i(extent[1], extent[3], extent[5])));
    grid->insertMeta(ScalarTypeKey, openvdb::Int32Metadata(scalars->GetDataType()));
    activeVoxels = static_cast<vtkIdType>(grid->activeVoxelCount());

    openvdb::MetaMap fileMeta;
    fileMeta.insertMeta("creator", openvdb::StringMetadata("Slicemap"));
    openvdb::io::File file(fileName);
    file.write(openvdb::GridCPtrVec{ grid }, fileMeta);
    file.close();
  }
  catch (const std::exception& exception)
  {
    error = exception.what();
    return false;
  }
  return true;
}

bool Read(const std::string& fileName, const std::string& gridName, Volume& volume,
  std::string& error)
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
}
