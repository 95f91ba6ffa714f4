// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlicemapTestUtilities.h"

#include "vtkCleanPolyData.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapOFFReader.h"
#include "vtkSlicemapVoxelizerBase.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"
#include "vtkTestUtilities.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <iostream>
#include <vector>

namespace SlicemapTest
{
vtkSmartPointer<vtkPolyData> ReadCGALMesh(int argc, char* argv[], const std::string& name)
{
  const std::string file = "meshes/" + name + ".off";
  char* path = vtkTestUtilities::ExpandDataFileName(argc, argv, file.c_str());
  vtkNew<vtkSlicemapOFFReader> reader;
  reader->SetFileName(path);
  reader->Update();
  delete[] path;
  vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
  if (mesh->GetNumberOfCells() == 0)
  {
    std::cerr << "Could not read the test mesh " << file << "\n";
  }
  return mesh;
}

namespace
{
vtkSmartPointer<vtkPolyData> Weld(vtkAlgorithmOutput* port)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(port);
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->SetTolerance(1e-7);
  clean->ConvertPolysToLinesOff(); // keep the seams' degenerate triangles: no holes
  clean->ConvertLinesToPointsOff();
  clean->Update();
  return clean->GetOutput();
}
}

vtkSmartPointer<vtkPolyData> MakeSphere(double radius, int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(2 * resolution);
  sphere->SetPhiResolution(resolution);
  return Weld(sphere->GetOutputPort());
}

vtkSmartPointer<vtkPolyData> MakeBox(double sx, double sy, double sz)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(sx);
  cube->SetYLength(sy);
  cube->SetZLength(sz);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(cube->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}

vtkSmartPointer<vtkPolyData> MakeTorus(double ring, double tube, int resolution)
{
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(ring);
  torus->SetCrossSectionRadius(tube);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(2 * resolution);
  source->SetVResolution(resolution);
  source->GenerateNormalsOff();
  source->GenerateTextureCoordinatesOff();
  return Weld(source->GetOutputPort());
}

vtkSmartPointer<vtkPolyData> RandomlyPlaced(vtkPolyData* mesh, unsigned int seed)
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(seed);
  auto next = [&](double lo, double hi)
  {
    random->Next();
    return random->GetRangeValue(lo, hi);
  };
  vtkNew<vtkTransform> transform;
  transform->Translate(next(-2, 2), next(-2, 2), next(-2, 2));
  transform->RotateWXYZ(next(0, 360), next(-1, 1), next(-1, 1), next(0.1, 1));
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(mesh);
  move->SetTransform(transform);
  move->Update();
  return move->GetOutput();
}

vtkIdType CountOccupied(vtkImageData* image)
{
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  vtkIdType count = 0;
  for (vtkIdType i = 0; scalars && i < scalars->GetNumberOfValues(); ++i)
  {
    count += scalars->GetValue(i) != 0;
  }
  return count;
}

std::vector<unsigned char> Occupancy(vtkImageData* image)
{
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!scalars)
  {
    return {};
  }
  return std::vector<unsigned char>(
    scalars->GetPointer(0), scalars->GetPointer(0) + scalars->GetNumberOfValues());
}

std::vector<unsigned char> Exact(vtkPolyData* mesh, vtkSlicemapVoxelizerBase* like,
  const double bounds[6], vtkDataArray* nearDepths, vtkDataArray* farDepths)
{
  vtkNew<vtkSlicemapExactVoxelizer> exact;
  exact->SetGridType(like->GetGridType());
  exact->SetColumnRanges(nearDepths, farDepths);
  exact->SetInputData(mesh);
  exact->SetDimensions(like->GetResolvedDimensions()); // as `like` resolved them for `mesh`
  exact->SetMode(like->GetResolvedMode());
  exact->SetFillRule(like->GetResolvedFillRule());
  exact->SetSlicingAxis(like->GetSlicingAxis());
  exact->SetFuseAxes(like->GetFuseAxes());
  exact->SetCheckClosed(like->GetCheckClosed());
  exact->SetModelBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  exact->Update();
  return Occupancy(exact->GetOutput());
}

namespace
{
// The exact reference on the grid of `gpu` moved by `sign` * `tieFraction` of
// a voxel along `axis`. On the adaptive grid (column ranges given) a move
// along the slicing axis moves each column's slices by that fraction of its
// own slice.
std::vector<unsigned char> ExactOnMovedGrid(vtkSlicemapVoxelizerBase* gpu, vtkPolyData* mesh,
  const double bounds[6], vtkDataArray* nearDepths, vtkDataArray* farDepths, int axis, double sign,
  double tieFraction)
{
  const int* dims = gpu->GetResolvedDimensions();
  double moved[6];
  std::copy(bounds, bounds + 6, moved);
  if (!nearDepths || axis != gpu->GetSlicingAxis())
  {
    const double shift = tieFraction * (bounds[2 * axis + 1] - bounds[2 * axis]) / dims[axis];
    moved[2 * axis] += sign * shift;
    moved[2 * axis + 1] += sign * shift;
    return Exact(mesh, gpu, moved, nearDepths, farDepths);
  }
  vtkNew<vtkDoubleArray> movedNear, movedFar;
  const vtkIdType columns = nearDepths->GetNumberOfTuples();
  const int ns = dims[axis];
  movedNear->SetNumberOfValues(columns);
  movedFar->SetNumberOfValues(columns);
  for (vtkIdType c = 0; c < columns; ++c)
  {
    const double n = nearDepths->GetTuple1(c), f = farDepths->GetTuple1(c);
    const double delta = sign * tieFraction * (f - n) / ns;
    movedNear->SetValue(c, n + delta);
    movedFar->SetValue(c, f + delta);
  }
  return Exact(mesh, gpu, moved, movedNear, movedFar);
}

// Of the `differing` voxels of `mine`, the number the tie rule excuses: the
// exact answer on a grid moved along one axis (6 moves) is the GPU's.
vtkIdType CountTies(vtkSlicemapVoxelizerBase* gpu, vtkPolyData* mesh, const double bounds[6],
  vtkDataArray* nearDepths, vtkDataArray* farDepths, const unsigned char* mine,
  const std::vector<vtkIdType>& differing, double tieFraction)
{
  std::vector<char> excused(differing.size(), 0);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (double sign : { -1.0, 1.0 })
    {
      const std::vector<unsigned char> other =
        ExactOnMovedGrid(gpu, mesh, bounds, nearDepths, farDepths, axis, sign, tieFraction);
      for (size_t d = 0; d < differing.size(); ++d)
      {
        const vtkIdType i = differing[d];
        if (!other.empty() && (other[i] != 0) == (mine[i] != 0))
        {
          excused[d] = 1;
        }
      }
    }
  }
  vtkIdType ties = 0;
  for (char e : excused)
  {
    ties += e;
  }
  return ties;
}
}

std::vector<vtkIdType> CountDisagreements(
  const unsigned char* exact, const unsigned char* mine, vtkIdType voxels, Comparison& result)
{
  std::vector<vtkIdType> differing;
  for (vtkIdType i = 0; i < voxels; ++i)
  {
    result.ExactOccupied += exact[i] != 0;
    result.GPUOccupied += mine[i] != 0;
    if ((exact[i] != 0) != (mine[i] != 0))
    {
      differing.push_back(i);
    }
  }
  result.Disagreements = static_cast<vtkIdType>(differing.size());
  return differing;
}

Comparison CompareWithExact(vtkSlicemapVoxelizerBase* gpu, vtkPolyData* mesh, double tieFraction)
{
  Comparison result;
  gpu->SetInputData(mesh);
  gpu->Update();
  auto* scalars =
    vtkUnsignedCharArray::SafeDownCast(gpu->GetOutput()->GetPointData()->GetScalars());
  if (!scalars)
  {
    result.Disagreements = -1;
    return result;
  }
  double bounds[6];
  gpu->GetGridBounds(bounds);
  // Adaptive grid: the exact reference on the GPU's own column ranges (they
  // are compared with the exact ranges separately); a depth tie is a crossing
  // within tieFraction of a slice of a face or center of its column.
  const bool adaptive = gpu->GetGridType() == vtkSlicemapVoxelizerBase::ADAPTIVE_GRID;
  vtkDataArray* nearDepths =
    adaptive ? gpu->GetOutput()->GetFieldData()->GetArray("ColumnNear") : nullptr;
  vtkDataArray* farDepths =
    adaptive ? gpu->GetOutput()->GetFieldData()->GetArray("ColumnFar") : nullptr;
  const std::vector<unsigned char> exact = Exact(mesh, gpu, bounds, nearDepths, farDepths);
  const unsigned char* mine = scalars->GetPointer(0);
  result.Voxels = scalars->GetNumberOfValues();
  if (static_cast<vtkIdType>(exact.size()) != result.Voxels)
  {
    result.Disagreements = -1;
    return result;
  }
  const std::vector<vtkIdType> differing =
    CountDisagreements(exact.data(), mine, result.Voxels, result);
  if (!differing.empty())
  {
    result.Ties = CountTies(gpu, mesh, bounds, nearDepths, farDepths, mine, differing, tieFraction);
  }
  return result;
}

namespace
{
int failures = 0;
}

void Expect(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

int Failures()
{
  return failures;
}

void ConfigureCase(vtkSlicemapVoxelizerBase* filter, vtkPolyData* mesh, const Case& c)
{
  filter->SetInputData(mesh);
  filter->SetDimensions(36, 40, 33);
  filter->SetMode(c.Mode);
  filter->SetFillRule(c.FillRule);
  filter->SetSlicingAxis(c.Axis);
}

std::vector<unsigned int> Packed(vtkSlicemapVoxelizerBase* filter)
{
  vtkDataArray* words = filter->GetPackedOutput()->GetPointData()->GetScalars();
  std::vector<unsigned int> values;
  for (vtkIdType i = 0; words && i < words->GetNumberOfTuples(); ++i)
  {
    values.push_back(static_cast<unsigned int>(words->GetTuple1(i)));
  }
  return values;
}

std::string UpdateErrors(vtkAlgorithm* algorithm)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  algorithm->AddObserver(vtkCommand::ErrorEvent, observer);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  algorithm->Update();
  algorithm->RemoveObserver(observer);
  algorithm->GetExecutive()->RemoveObserver(observer);
  return observer->GetErrorMessage();
}
}
