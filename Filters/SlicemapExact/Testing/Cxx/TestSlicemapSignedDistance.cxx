// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The signed distance (vtkSlicemapVoxelizerBase::GenerateSignedDistance)
// against CGAL's AABB tree (AABB_triangle_primitive, squared_distance in
// double) at every voxel centre of bunny00 and elephant: its sign is
// Occupancy's everywhere (-0 included), the band's values equal the
// reference to 1e-9 relative (vtkSlicemapSignedDistance in double; the float
// array is that rounded), the others are clamped to the band's half-width;
// band edges and centres exactly on the surface of a box on a power-of-two
// lattice; the whole grid (an upper bound, exact in the band, its error
// measured); the same values for any number of threads, for a piece and for
// z slabs computed by one object; bad
// options refused with an error and no array.
#include "SlicemapTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapSignedDistance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Expect;
using Kernel = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using AABBTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

std::vector<vtkIdType> TriangleIds(vtkPolyData* mesh)
{
  std::vector<vtkIdType> ids;
  auto cells = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* cell;
    cells->GetCurrentCell(n, cell);
    ids.insert(ids.end(), cell, cell + 3);
  }
  return ids;
}

// The exact reference: each voxel centre's distance to the mesh.
class Reference
{
public:
  explicit Reference(vtkPolyData* mesh)
  {
    const std::vector<vtkIdType> ids = TriangleIds(mesh);
    for (size_t t = 0; t < ids.size(); t += 3)
    {
      double p[3][3];
      for (int j = 0; j < 3; ++j)
      {
        mesh->GetPoint(ids[t + j], p[j]);
      }
      const Kernel::Point_3 a(p[0][0], p[0][1], p[0][2]), b(p[1][0], p[1][1], p[1][2]),
        c(p[2][0], p[2][1], p[2][2]);
      if (!Kernel::Triangle_3(a, b, c).is_degenerate())
      {
        this->Faces.emplace_back(a, b, c);
      }
    }
    this->Tree.insert(this->Faces.begin(), this->Faces.end());
    this->Tree.accelerate_distance_queries();
  }
  double Distance(double x, double y, double z) const
  {
    return std::sqrt(this->Tree.squared_distance(Kernel::Point_3(x, y, z)));
  }

private:
  Triangles Faces;
  AABBTree Tree;
};

vtkSmartPointer<vtkSlicemapExactVoxelizer> Voxelizer(vtkPolyData* mesh, int longest, double band)
{
  auto voxelizer = vtkSmartPointer<vtkSlicemapExactVoxelizer>::New();
  voxelizer->SetInputData(mesh);
  voxelizer->SetLongestDimension(longest);
  voxelizer->SetModeToSolid();
  voxelizer->GenerateSignedDistanceOn();
  voxelizer->SetDistanceBand(band);
  return voxelizer;
}

vtkSlicemapGrid GridOf(vtkSlicemapExactVoxelizer* voxelizer)
{
  vtkSlicemapGrid grid;
  voxelizer->GetGridBounds(grid.Bounds);
  voxelizer->GetResolvedDimensions(grid.Dims);
  return grid;
}

// The same object over z slabs of 5 slices (each with its slab's occupancy,
// the triangles sorted once): the whole grid's values.
void CheckSlabs(const std::string& name, const vtkSlicemapSignedDistance& distance,
  const vtkSlicemapGrid& grid, const std::vector<unsigned char>& occupancy, double band,
  const std::vector<double>& whole)
{
  const vtkIdType slice = static_cast<vtkIdType>(grid.Dims[0]) * grid.Dims[1];
  vtkIdType differ = 0;
  for (int z0 = 0; z0 < grid.Dims[2]; z0 += 5)
  {
    const int z1 = std::min(z0 + 4, grid.Dims[2] - 1);
    const int extent[6] = { 0, grid.Dims[0] - 1, 0, grid.Dims[1] - 1, z0, z1 };
    std::vector<double> values((z1 - z0 + 1) * slice);
    distance.Compute(grid, extent, occupancy.data() + z0 * slice, band, values.data());
    for (size_t i = 0; i < values.size(); ++i)
    {
      differ += values[i] != whole[z0 * slice + i];
    }
  }
  Expect(differ == 0, name + ": slabs give the whole grid's values");
}

// Every voxel of `image` against the reference: the sign, the band's values
// (`exact`: vtkSlicemapSignedDistance's doubles) and the clamped ones.
void CheckMesh(const std::string& name, vtkPolyData* mesh, int longest, double band)
{
  auto voxelizer = Voxelizer(mesh, longest, band);
  Expect(SlicemapTest::UpdateErrors(voxelizer).empty(), name + ": updates");
  vtkImageData* image = voxelizer->GetOutput();
  auto* distances = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("SignedDistance"));
  Expect(distances != nullptr, name + ": a float SignedDistance array");
  if (!distances)
  {
    return;
  }
  const std::vector<unsigned char> occupancy = SlicemapTest::Occupancy(image);
  const vtkSlicemapGrid grid = GridOf(voxelizer);
  const double h = vtkSlicemapSignedDistance::VoxelSize(grid);
  const double r = band * h;
  // the same computation in double
  const std::vector<vtkIdType> ids = TriangleIds(mesh);
  vtkSlicemapSignedDistance distance;
  distance.SetTriangles(mesh->GetPoints(), ids.data(), static_cast<vtkIdType>(ids.size() / 3));
  int extent[6] = { 0, grid.Dims[0] - 1, 0, grid.Dims[1] - 1, 0, grid.Dims[2] - 1 };
  std::vector<double> exact(grid.NumberOfVoxels());
  const vtkIdType inBand = distance.Compute(grid, extent, occupancy.data(), band, exact.data());
  Expect(inBand == voxelizer->GetNumberOfBandVoxels(), name + ": the band's voxel count");
  CheckSlabs(name, distance, grid, occupancy, band, exact);
  Reference reference(mesh);
  vtkIdType signs = 0, floats = 0, wrong = 0, clamped = 0, edges = 0, counted = 0;
  double worst = 0.0;
  for (int k = 0; k < grid.Dims[2]; ++k)
  {
    for (int j = 0; j < grid.Dims[1]; ++j)
    {
      for (int i = 0; i < grid.Dims[0]; ++i)
      {
        const vtkIdType v = (static_cast<vtkIdType>(k) * grid.Dims[1] + j) * grid.Dims[0] + i;
        const float value = distances->GetValue(v);
        signs += std::signbit(value) != (occupancy[v] != 0) ||
          std::signbit(exact[v]) != std::signbit(value);
        floats += value != static_cast<float>(exact[v]);
        const double d =
          reference.Distance(grid.Center(0, i), grid.Center(1, j), grid.Center(2, k));
        counted += d < r;
        if (std::fabs(d - r) <= 1e-9 * r)
        {
          ++edges; // on the band's edge: either side
          continue;
        }
        if (d < r)
        {
          const double error = std::fabs(std::fabs(exact[v]) - d) / std::max(d, 1e-6 * h);
          worst = std::max(worst, error);
          wrong += error > 1e-9;
        }
        else
        {
          clamped += 1;
          wrong += std::fabs(exact[v]) != r || std::fabs(value) != static_cast<float>(r);
        }
      }
    }
  }
  std::printf("%s: %lld voxels, %lld in the band (reference %lld, %lld on its edge), %lld "
              "clamped; worst relative error %.3g\n",
    name.c_str(), static_cast<long long>(grid.NumberOfVoxels()), static_cast<long long>(inBand),
    static_cast<long long>(counted), static_cast<long long>(edges), static_cast<long long>(clamped),
    worst);
  Expect(signs == 0, name + ": the sign is Occupancy's at every voxel");
  Expect(floats == 0, name + ": the float array is the double distance rounded");
  Expect(wrong == 0, name + ": " + std::to_string(wrong) + " voxels off the reference");
  Expect(std::llabs(inBand - counted) <= edges, name + ": the band's voxels");
  Expect(inBand > 1000 && clamped > 1000, name + ": a band and voxels beyond it");
}

// A box of half-side 1.125 on a lattice of 0.25 (bounds -2..2, 16 voxels):
// centres at odd multiples of 0.125 lie on its faces (distance 0) and at
// distances 0.25 k exactly; bands of 1 and 2 voxels have centres on their edges.
void CheckLattice()
{
  vtkSmartPointer<vtkPolyData> box = SlicemapTest::MakeBox(2.25, 2.25, 2.25);
  for (double band : { 1.0, 2.0 })
  {
    auto voxelizer = Voxelizer(box, 16, band);
    voxelizer->SetModelBounds(-2, 2, -2, 2, -2, 2);
    voxelizer->SetDimensions(16, 16, 16);
    Expect(SlicemapTest::UpdateErrors(voxelizer).empty(), "lattice: updates");
    vtkImageData* image = voxelizer->GetOutput();
    auto* distances =
      vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("SignedDistance"));
    const std::vector<unsigned char> occupancy = SlicemapTest::Occupancy(image);
    const double r = 0.25 * band;
    vtkIdType wrong = 0, onSurface = 0, onEdge = 0, inBand = 0;
    for (vtkIdType v = 0; v < image->GetNumberOfPoints(); ++v)
    {
      double p[3];
      image->GetPoint(v, p);
      // the box's distance: outside, the norm of the excess; inside, the nearest face
      double outside = 0.0, inside = 1.125;
      for (double x : p)
      {
        const double excess = std::fabs(x) - 1.125;
        outside += excess > 0.0 ? excess * excess : 0.0;
        inside = std::min(inside, -excess);
      }
      const double d = outside > 0.0 ? std::sqrt(outside) : std::max(inside, 0.0);
      const double expected = std::min(d, r);
      const float value = distances->GetValue(v);
      wrong += std::fabs(value) != static_cast<float>(expected) ||
        std::signbit(value) != (occupancy[v] != 0);
      onSurface += d == 0.0;
      onEdge += d == r;
      inBand += d < r;
      if (d == 0.0)
      {
        wrong += value != 0.0F;
      }
    }
    Expect(wrong == 0, "lattice: exact values, the solid's sign (-0 on faces inside)");
    Expect(onSurface > 0 && onEdge > 0, "lattice: centres on the surface and the band's edge");
    Expect(inBand == voxelizer->GetNumberOfBandVoxels(), "lattice: the band excludes its edge");
  }
}

// The whole grid: exact in the propagated band, never below the reference,
// its largest error beyond measured.
void CheckWholeGrid(vtkPolyData* mesh)
{
  auto voxelizer = Voxelizer(mesh, 40, 3.0);
  voxelizer->SetDistanceBandToAll();
  Expect(voxelizer->GetDistanceBandIsAll(), "whole grid: GetDistanceBandIsAll");
  Expect(SlicemapTest::UpdateErrors(voxelizer).empty(), "whole grid: updates");
  vtkImageData* image = voxelizer->GetOutput();
  auto* distances = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("SignedDistance"));
  const vtkSlicemapGrid grid = GridOf(voxelizer);
  const double h = vtkSlicemapSignedDistance::VoxelSize(grid);
  Reference reference(mesh);
  vtkIdType below = 0, bandErrors = 0, off = 0;
  double worst = 0.0;
  for (vtkIdType v = 0; v < image->GetNumberOfPoints(); ++v)
  {
    double p[3];
    image->GetPoint(v, p);
    const double d = reference.Distance(p[0], p[1], p[2]);
    const double value = std::fabs(distances->GetValue(v));
    const double error = (value - d) / h;
    below += error < -1e-6 * std::max(1.0, d / h); // (float rounding of far values)
    if (d < vtkSlicemapSignedDistance::PROPAGATED_BAND * h * (1 - 1e-9))
    {
      bandErrors += std::fabs(value - d) > 1e-6 * std::max(d, h);
    }
    off += error > 1e-6;
    worst = std::max(worst, error);
  }
  std::printf("whole grid: %lld voxels, %lld above the reference by more than 1e-6 voxel, the "
              "largest by %.3g voxel\n",
    static_cast<long long>(image->GetNumberOfPoints()), static_cast<long long>(off), worst);
  Expect(voxelizer->GetNumberOfBandVoxels() == image->GetNumberOfPoints(), "whole grid: all");
  Expect(below == 0, "whole grid: never below the exact distance");
  Expect(bandErrors == 0, "whole grid: exact within the band");
  Expect(worst < 0.2, "whole grid: within 0.2 voxel of the exact distance");
}

// The machine's threads and 1 (in this order: TBB keeps a limit of 1), and a
// piece, give the whole update's values bit for bit.
void CheckDeterminism(vtkPolyData* mesh)
{
  std::vector<float> runs[2];
  const int threads = vtkSMPTools::GetEstimatedNumberOfThreads();
  for (int i = 0; i < 2; ++i)
  {
    if (i == 1)
    {
      vtkSMPTools::Initialize(1);
    }
    auto voxelizer = Voxelizer(mesh, 48, 3.0);
    voxelizer->Update();
    auto* a = vtkFloatArray::SafeDownCast(
      voxelizer->GetOutput()->GetPointData()->GetArray("SignedDistance"));
    runs[i].assign(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues());
  }
  std::printf("determinism: %d threads, then 1\n", threads);
  Expect(runs[0] == runs[1], "the same distances for every number of threads");
  auto whole = Voxelizer(mesh, 48, 3.0);
  whole->Update();
  int dims[3];
  whole->GetResolvedDimensions(dims);
  auto piece = Voxelizer(mesh, 48, 3.0);
  const int extent[6] = { 5, dims[0] - 9, 3, dims[1] / 2, 7, dims[2] - 4 };
  piece->UpdateExtent(extent);
  auto* values =
    vtkFloatArray::SafeDownCast(piece->GetOutput()->GetPointData()->GetArray("SignedDistance"));
  vtkIdType differ = 0;
  vtkIdType v = 0;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i, ++v)
      {
        differ +=
          values->GetValue(v) != runs[0][(static_cast<size_t>(k) * dims[1] + j) * dims[0] + i];
      }
    }
  }
  Expect(v == values->GetNumberOfValues() && differ == 0, "a piece: the whole's values");
}

// Bad options: an error naming the problem, no SignedDistance array.
void CheckRefused(vtkPolyData* mesh)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct BadCase
  {
    const char* What;
    double Band;
    int Mode;
    bool Adaptive;
    const char* Says;
  };
  const BadCase cases[] = {
    { "band 0", 0.0, 1, false, "DistanceBand" },
    { "band -2", -2.0, 1, false, "DistanceBand" },
    { "band NaN", nan, 1, false, "DistanceBand" },
    { "band wider than the grid", 1000.0, 1, false, "diagonal" },
    { "surface mode", 3.0, 0, false, "Mode Solid" },
    { "conservative mode", 3.0, 2, false, "Mode Solid" },
    { "adaptive grid", 3.0, 1, true, "adaptive" },
  };
  for (const BadCase& c : cases)
  {
    auto voxelizer = Voxelizer(mesh, 24, c.Band);
    voxelizer->SetMode(c.Mode);
    voxelizer->SetGridType(c.Adaptive ? vtkSlicemapVoxelizerBase::ADAPTIVE_GRID
                                      : vtkSlicemapVoxelizerBase::UNIFORM_GRID);
    const std::string errors = SlicemapTest::UpdateErrors(voxelizer);
    Expect(errors.find(c.Says) != std::string::npos,
      std::string(c.What) + ": an error saying \"" + c.Says + "\", got: " + errors);
    Expect(!voxelizer->GetOutput()->GetPointData()->GetArray("SignedDistance"),
      std::string(c.What) + ": no SignedDistance array");
  }
  // Mode Auto on a sheet: conservative, no sign
  vtkNew<vtkPolyData> sheet;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0.2);
  vtkNew<vtkCellArray> cells;
  const vtkIdType triangle[3] = { 0, 1, 2 };
  cells->InsertNextCell(3, triangle);
  sheet->SetPoints(points);
  sheet->SetPolys(cells);
  auto voxelizer = Voxelizer(sheet, 16, 3.0);
  voxelizer->SetModeToAuto();
  const std::string errors = SlicemapTest::UpdateErrors(voxelizer);
  Expect(errors.find("Mode Auto chose Conservative") != std::string::npos,
    "a sheet under Mode Auto: refused, got: " + errors);
  Expect(voxelizer->GetOutput()->GetPointData()->GetNumberOfArrays() == 0, "a sheet: no arrays");
}
}

int TestSlicemapSignedDistance(int argc, char* argv[])
{
  vtkSmartPointer<vtkPolyData> bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  vtkSmartPointer<vtkPolyData> elephant = SlicemapTest::ReadCGALMesh(argc, argv, "elephant");
  CheckMesh("bunny00", bunny, 64, 3.0);
  CheckMesh("elephant", elephant, 56, 2.5);
  CheckLattice();
  CheckWholeGrid(bunny);
  CheckDeterminism(elephant);
  CheckRefused(bunny);
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
