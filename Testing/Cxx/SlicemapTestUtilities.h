// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Shared by the C++ tests: test meshes, and the GPU-against-exact comparison
// with its tie rule.
#ifndef SlicemapTestUtilities_h
#define SlicemapTestUtilities_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkImageData;
class vtkPolyData;
class vtkSlicemapVoxelizerBase;

namespace SlicemapTest
{
// "FAILED: what" on std::cerr unless `condition`; the failures are counted.
void Expect(bool condition, const std::string& what);
// The number of failed Expect calls so far in this process.
int Failures();

// A CGAL mesh from the test data folder (-D): "bunny00", "lion", ...
vtkSmartPointer<vtkPolyData> ReadCGALMesh(int argc, char* argv[], const std::string& name);

// Closed generated shapes, triangulated, with watertight (welded) seams.
vtkSmartPointer<vtkPolyData> MakeSphere(double radius, int resolution);
vtkSmartPointer<vtkPolyData> MakeTorus(double ring, double tube, int resolution);
// A box of vtkCubeSource, triangulated: its faces do not share points.
vtkSmartPointer<vtkPolyData> MakeBox(double sx, double sy, double sz);
// Closed shapes moved by a rotation and translation drawn from `seed`.
vtkSmartPointer<vtkPolyData> RandomlyPlaced(vtkPolyData* mesh, unsigned int seed);

struct Comparison
{
  vtkIdType Voxels = 0;
  vtkIdType ExactOccupied = 0;
  vtkIdType GPUOccupied = 0;
  vtkIdType Disagreements = 0; // all voxels where GPU and exact differ
  vtkIdType Ties = 0;          // of those, the ones the tie rule excuses
  vtkIdType NonTies() const { return this->Disagreements - this->Ties; }
};

/**
 * Voxelize `mesh` with `gpu` (its options already set: dims, mode, axis,
 * bounds, grid type) and with the exact reference on the same grid. A
 * disagreement is a tie when the exact value on some grid moved by
 * `tieFraction` of a voxel along one axis (6 moves) equals the GPU's. On the
 * adaptive grid the exact reference uses the GPU's column ranges and the
 * moves along the slicing axis shift every column by `tieFraction` of its own
 * slice.
 */
Comparison CompareWithExact(vtkSlicemapVoxelizerBase* gpu, vtkPolyData* mesh, double tieFraction);

// Count the voxels set in `exact` and in `mine` (`voxels` each) into
// `result`, and its Disagreements: the voxels where the two differ, returned.
std::vector<vtkIdType> CountDisagreements(
  const unsigned char* exact, const unsigned char* mine, vtkIdType voxels, Comparison& result);

// The "Occupancy" scalars of a volume (empty when it has none).
std::vector<unsigned char> Occupancy(vtkImageData* image);

// The exact reference with `like`'s dims, mode, fill rule, axis, FuseAxes, CheckClosed,
// grid type on `bounds` (and, adaptive, on the given column ranges, or its own).
std::vector<unsigned char> Exact(vtkPolyData* mesh, vtkSlicemapVoxelizerBase* like,
  const double bounds[6], vtkDataArray* nearDepths = nullptr, vtkDataArray* farDepths = nullptr);

// Number of voxels set in an "Occupancy" volume.
vtkIdType CountOccupied(vtkImageData* image);

// A case of the backend tests: Mode, FillRule, SlicingAxis and GridType
// (vtkSlicemapVoxelizerBase's values; GridType uniform unless given).
struct Case
{
  const char* Name;
  int Mode;
  int FillRule;
  int Axis;
  int GridType = 0;
};

// `filter` on `mesh` with the case's Mode, FillRule and SlicingAxis, on the
// backend tests' grid of 36 x 40 x 33 voxels (GridType is the caller's).
void ConfigureCase(vtkSlicemapVoxelizerBase* filter, vtkPolyData* mesh, const Case& c);

// The words of a filter's packed slicemap output (empty when it has none).
std::vector<unsigned int> Packed(vtkSlicemapVoxelizerBase* filter);

// Update `algorithm` with an error observer on it and on its executive: the
// error messages it gave, one after the other ("" when none).
std::string UpdateErrors(vtkAlgorithm* algorithm);
}

#endif
