// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Volume fractions (GenerateVolumeFraction) on CGAL's bunny00, armadillo and
// elephant and on a rotated box, under both fill rules: their sum times the
// voxel volume equals vtkMassProperties' volume to 1e-9 relative in double
// (GetFractionVolume()) and to 1e-6 from the float array; every fraction lies
// in [0, 1]; off the exact conservative shell each is exactly the voxel's
// Occupancy (0 or 1); on a fixed-seed sample of shell voxels each equals an
// independent clip of the mesh by the voxel's six planes (vtkClipClosedSurface,
// then vtkMassProperties) to 1e-9. Ties: a box whose faces lie on voxel faces
// gives only 0 and 1; a cube turned 45 degrees whose vertices lie on voxel
// corners gives 0, 1/2 and 1, summing to its volume. Pieces equal the whole.
// Labels (blocks): each voxel has the fraction of its label's own part (label
// 0 the whole input's), under both fill rules and three overlap policies,
// checked against each part voxelized alone and, on a sample, against clips
// of the label's mesh; LabelFractionVolumes are the parts' volumes; disjoint
// parts' fractions sum to each part's volume; pieces equal the whole.
// Bad input (surface and conservative mode, an open mesh or label part, the
// adaptive grid) fails with an error naming the problem and leaves no array.
#include "SlicemapTestUtilities.h"

#include "vtkCleanPolyData.h"
#include "vtkClipClosedSurface.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMassProperties.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Expect;

double MassVolume(vtkPolyData* mesh)
{
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(mesh);
  mass->Update();
  return mass->GetVolume();
}

vtkSmartPointer<vtkPolyData> Transformed(vtkPolyData* mesh, vtkTransform* transform)
{
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetTransform(transform);
  move->SetInputData(mesh);
  move->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  move->Update();
  return move->GetOutput();
}

// A voxelizer of `mesh` on `dims`, bounds by default (or `bounds`).
vtkSmartPointer<vtkSlicemapExactVoxelizer> Voxelizer(
  vtkPolyData* mesh, int n, int mode, int fill, const double* bounds = nullptr)
{
  auto exact = vtkSmartPointer<vtkSlicemapExactVoxelizer>::New();
  exact->SetInputData(mesh);
  exact->SetDimensions(n, n + 3, n - 2);
  if (bounds)
  {
    exact->SetModelBounds(bounds);
    exact->SetDimensions(n, n, n);
  }
  exact->SetMode(mode);
  exact->SetFillRule(fill);
  exact->SetGenerateVolumeFraction(mode == vtkSlicemapExactVoxelizer::SOLID);
  return exact;
}

// The VolumeFraction array of `image` (float or double) as doubles; empty without one.
std::vector<double> Fractions(vtkImageData* image)
{
  vtkDataArray* array = image->GetPointData()->GetArray("VolumeFraction");
  std::vector<double> values(array ? static_cast<size_t>(array->GetNumberOfTuples()) : 0);
  for (size_t v = 0; v < values.size(); ++v)
  {
    values[v] = array->GetTuple1(static_cast<vtkIdType>(v));
  }
  return values;
}

double VoxelVolume(vtkSlicemapExactVoxelizer* exact, double spacing[3], double bounds[6])
{
  exact->GetGridBounds(bounds);
  const int* dims = exact->GetResolvedDimensions();
  for (int a = 0; a < 3; ++a)
  {
    spacing[a] = (bounds[2 * a + 1] - bounds[2 * a]) / dims[a];
  }
  return spacing[0] * spacing[1] * spacing[2];
}

// The fraction of voxel (i, j, k) by clipping `mesh` with its six planes,
// the mesh moved so that the voxel's centre is the origin (so that
// vtkMassProperties' sums stay small).
double ClippedFraction(
  vtkPolyData* mesh, const double bounds[6], const double spacing[3], int i, int j, int k)
{
  const int index[3] = { i, j, k };
  double centre[3];
  for (int a = 0; a < 3; ++a)
  {
    centre[a] = bounds[2 * a] + (index[a] + 0.5) * spacing[a];
  }
  vtkNew<vtkTransform> shift;
  shift->Translate(-centre[0], -centre[1], -centre[2]);
  vtkNew<vtkPlaneCollection> planes;
  for (int a = 0; a < 3; ++a)
  {
    for (double side : { -1.0, 1.0 })
    {
      vtkNew<vtkPlane> plane;
      double origin[3] = { 0, 0, 0 }, normal[3] = { 0, 0, 0 };
      origin[a] = side * 0.5 * spacing[a];
      normal[a] = -side; // vtkClipClosedSurface keeps the side the normal points to
      plane->SetOrigin(origin);
      plane->SetNormal(normal);
      planes->AddItem(plane);
    }
  }
  vtkNew<vtkCleanPolyData> weld; // vtkClipClosedSurface follows edges by point ids
  weld->SetInputData(Transformed(mesh, shift));
  weld->PointMergingOn();
  weld->SetTolerance(0.0);
  vtkNew<vtkClipClosedSurface> clip;
  clip->SetInputConnection(weld->GetOutputPort());
  clip->SetClippingPlanes(planes);
  clip->SetTolerance(1e-12);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clip->GetOutputPort());
  triangles->Update();
  const double volume =
    triangles->GetOutput()->GetNumberOfCells() > 0 ? MassVolume(triangles->GetOutput()) : 0.0;
  return volume / (spacing[0] * spacing[1] * spacing[2]);
}

// The sum, range and off-shell values of `fractions` (of `exact`'s update).
void CheckSum(const std::string& name, vtkPolyData* mesh, vtkSlicemapExactVoxelizer* exact,
  const std::vector<double>& fractions, int n)
{
  double spacing[3], bounds[6];
  const double voxel = VoxelVolume(exact, spacing, bounds);
  const double mass = MassVolume(mesh);
  // the float array's sum
  auto single = Voxelizer(mesh, n, vtkSlicemapExactVoxelizer::SOLID, exact->GetFillRule());
  single->Update();
  double sum = 0.0;
  bool inRange = true;
  for (double f : Fractions(single->GetOutput()))
  {
    sum += f;
  }
  for (double f : fractions)
  {
    inRange = inRange && f >= 0.0 && f <= 1.0;
  }
  std::printf("%-24s vtkMassProperties %.12g, fractions %.12g (%.1e), float array %.1e, "
              "voxel count %.1e, %lld crossing triangles, %.3f s\n",
    name.c_str(), mass, exact->GetFractionVolume(), exact->GetFractionVolume() / mass - 1.0,
    sum * voxel / mass - 1.0, exact->GetSolidVolume() / mass - 1.0,
    static_cast<long long>(exact->GetNumberOfCrossingTriangles()),
    exact->GetStageSeconds("fraction"));
  Expect(std::abs(exact->GetFractionVolume() - mass) <= 1e-9 * mass, name + ": volume to 1e-9");
  Expect(std::abs(sum * voxel - mass) <= 1e-6 * mass, name + ": float array's volume to 1e-6");
  Expect(inRange, name + ": fractions in [0, 1]");
  // off the exact conservative shell: exactly the voxel's occupancy
  auto shell = Voxelizer(mesh, n, vtkSlicemapExactVoxelizer::CONSERVATIVE, exact->GetFillRule());
  shell->Update();
  const std::vector<unsigned char> onShell = SlicemapTest::Occupancy(shell->GetOutput());
  const std::vector<unsigned char> solid = SlicemapTest::Occupancy(exact->GetOutput());
  vtkIdType wrong = 0;
  for (size_t v = 0; v < fractions.size(); ++v)
  {
    wrong += !onShell[v] && fractions[v] != solid[v];
  }
  Expect(wrong == 0 && onShell.size() == fractions.size(),
    name + ": off the shell, fraction = Occupancy (" + std::to_string(wrong) + " differ)");
}

// A fixed-seed sample of partly filled voxels against ClippedFraction.
void CheckClips(const std::string& name, vtkPolyData* mesh, vtkSlicemapExactVoxelizer* exact,
  const std::vector<double>& fractions, int samples)
{
  double spacing[3], bounds[6];
  VoxelVolume(exact, spacing, bounds);
  const int* dims = exact->GetResolvedDimensions();
  std::vector<vtkIdType> partial;
  for (size_t v = 0; v < fractions.size(); ++v)
  {
    if (fractions[v] > 0.0 && fractions[v] < 1.0)
    {
      partial.push_back(static_cast<vtkIdType>(v));
    }
  }
  std::mt19937 random(26);
  std::shuffle(partial.begin(), partial.end(), random);
  partial.resize(std::min<size_t>(partial.size(), samples));
  double worst = 0.0;
  for (vtkIdType v : partial)
  {
    const int i = static_cast<int>(v % dims[0]);
    const int j = static_cast<int>((v / dims[0]) % dims[1]);
    const int k = static_cast<int>(v / (static_cast<vtkIdType>(dims[0]) * dims[1]));
    const double reference = ClippedFraction(mesh, bounds, spacing, i, j, k);
    worst = std::max(worst, std::abs(reference - fractions[v]));
  }
  std::printf("%-24s %zu shell voxels against clips: largest difference %.2e\n", name.c_str(),
    partial.size(), worst);
  Expect(!partial.empty() && worst <= 1e-9, name + ": shell voxels equal their clips to 1e-9");
}

void CheckMesh(const std::string& name, vtkPolyData* mesh, int n, int samples)
{
  for (int fill : { vtkSlicemapExactVoxelizer::NONZERO, vtkSlicemapExactVoxelizer::PARITY })
  {
    auto exact = Voxelizer(mesh, n, vtkSlicemapExactVoxelizer::SOLID, fill);
    exact->SetVolumeFractionPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    exact->Update();
    const std::vector<double> fractions = Fractions(exact->GetOutput());
    const std::string what = name + (fill == vtkSlicemapExactVoxelizer::PARITY ? " parity" : "");
    CheckSum(what, mesh, exact, fractions, n);
    if (fill == vtkSlicemapExactVoxelizer::NONZERO)
    {
      CheckClips(what, mesh, exact, fractions, samples);
    }
  }
}
}

namespace
{
// Ties on an 8^3 grid over [-1, 1]^3 (voxels of 1/4): a box whose faces lie on
// voxel faces, and a cube turned 45 degrees about z whose vertices lie on
// voxel corners (the linear map (x, y) -> ((x - y) / 2, (x + y) / 2) of the
// unit cube, exact in double: vertices (+-1/2, 0), (0, +-1/2)).
void CheckTies()
{
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  vtkNew<vtkTransform> turn;
  const double matrix[16] = { 0.5, -0.5, 0, 0, 0.5, 0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  turn->SetMatrix(matrix);
  const struct
  {
    const char* Name;
    vtkSmartPointer<vtkPolyData> Mesh;
    double Volume;
    std::vector<double> Values; // the only fractions allowed
  } cases[] = {
    { "box on voxel faces", SlicemapTest::MakeBox(1.0, 0.5, 1.5), 0.75, { 0.0, 1.0 } },
    { "cube on voxel corners", Transformed(SlicemapTest::MakeBox(1.0, 1.0, 1.0), turn), 0.5,
      { 0.0, 0.5, 1.0 } },
  };
  for (const auto& c : cases)
  {
    for (int fill : { vtkSlicemapExactVoxelizer::NONZERO, vtkSlicemapExactVoxelizer::PARITY })
    {
      auto exact = Voxelizer(c.Mesh, 8, vtkSlicemapExactVoxelizer::SOLID, fill, bounds);
      exact->Update();
      vtkIdType other = 0;
      double sum = 0.0;
      for (double f : Fractions(exact->GetOutput()))
      {
        sum += f;
        other += std::none_of(c.Values.begin(), c.Values.end(),
          [f](double allowed) { return std::abs(f - allowed) <= 1e-12; });
      }
      std::printf("%-24s volume %.15g (%.15g), %lld other values\n", c.Name,
        exact->GetFractionVolume(), c.Volume, static_cast<long long>(other));
      Expect(std::abs(exact->GetFractionVolume() - c.Volume) <= 1e-12 &&
          std::abs(sum / 64.0 - c.Volume) <= 1e-6 && other == 0,
        std::string(c.Name) + ": ties sum correctly");
    }
  }
}

// A piece (an update extent) equals the same voxels of the whole volume.
void CheckPieces(vtkPolyData* mesh)
{
  auto whole = Voxelizer(mesh, 40, vtkSlicemapExactVoxelizer::SOLID, 1);
  whole->Update();
  const std::vector<double> all = Fractions(whole->GetOutput());
  const int* dims = whole->GetResolvedDimensions();
  const int extent[6] = { 3, 30, 10, 41, 7, 25 };
  auto piece = Voxelizer(mesh, 40, vtkSlicemapExactVoxelizer::SOLID, 1);
  piece->UpdateExtent(extent);
  const std::vector<double> part = Fractions(piece->GetOutput());
  bool same = part.size() == static_cast<size_t>(28 * 32 * 19);
  size_t v = 0;
  for (int k = extent[4]; same && k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        same = same && part[v++] == all[(static_cast<size_t>(k) * dims[1] + j) * dims[0] + i];
      }
    }
  }
  Expect(same, "a piece's fractions equal the whole volume's");
}

// Each refused option: an error naming it, and no VolumeFraction array.
void CheckRefusals(vtkPolyData* mesh, vtkPolyData* open)
{
  const struct
  {
    const char* What;
    const char* Expected;
    vtkPolyData* Mesh;
    int Mode;
    int Grid;
    int Labels;
  } cases[] = {
    { "surface mode", "needs solid mode", mesh, vtkSlicemapExactVoxelizer::SURFACE, 0, 0 },
    { "conservative mode", "needs solid mode", mesh, vtkSlicemapExactVoxelizer::CONSERVATIVE, 0,
      0 },
    { "an open mesh", "open edges", open, vtkSlicemapExactVoxelizer::SOLID, 0, 0 },
    { "an open mesh, Mode Auto", "needs a closed mesh", open, vtkSlicemapExactVoxelizer::AUTO_MODE,
      0, 0 },
    { "the adaptive grid", "uniform grid", mesh, vtkSlicemapExactVoxelizer::SOLID, 1, 0 },
  };
  for (const auto& c : cases)
  {
    auto exact =
      Voxelizer(c.Mesh, 24, vtkSlicemapExactVoxelizer::SOLID, vtkSlicemapExactVoxelizer::NONZERO);
    exact->SetMode(c.Mode);
    exact->SetGridType(c.Grid);
    exact->SetLabelSource(c.Labels);
    exact->GenerateVolumeFractionOn();
    const std::string errors = SlicemapTest::UpdateErrors(exact);
    const size_t message = errors.find("GenerateVolumeFraction");
    std::printf("%-24s refused: %s\n", c.What,
      errors.substr(message, errors.find('\n', message) - message).c_str());
    Expect(errors.find(c.Expected) != std::string::npos &&
        !exact->GetOutput()->GetPointData()->GetArray("VolumeFraction") &&
        exact->GetFractionVolume() == -1.0,
      std::string("refused: ") + c.What);
  }
}
}

namespace
{
// Labels: the parts as blocks, on a grid over `bounds` shared by every run.
vtkSmartPointer<vtkSlicemapExactVoxelizer> LabelVoxelizer(
  vtkDataObject* input, int n, int fill, int policy, const double bounds[6])
{
  auto exact = vtkSmartPointer<vtkSlicemapExactVoxelizer>::New();
  exact->SetInputData(input);
  exact->SetModelBounds(bounds);
  exact->SetDimensions(n, n + 3, n - 2);
  exact->SetMode(vtkSlicemapExactVoxelizer::SOLID);
  exact->SetFillRule(fill);
  exact->SetLabelSource(vtkSlicemapExactVoxelizer::LABELS_BLOCKS);
  exact->SetOverlapPolicy(policy);
  exact->GenerateVolumeFractionOn();
  exact->SetVolumeFractionPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  return exact;
}

std::vector<vtkIdType> LabelValues(vtkImageData* image)
{
  vtkDataArray* array = image->GetPointData()->GetArray("Labels");
  std::vector<vtkIdType> values(static_cast<size_t>(array->GetNumberOfTuples()));
  for (size_t v = 0; v < values.size(); ++v)
  {
    values[v] = static_cast<vtkIdType>(array->GetTuple1(static_cast<vtkIdType>(v)));
  }
  return values;
}

vtkSmartPointer<vtkMultiBlockDataSet> Blocks(const std::vector<vtkSmartPointer<vtkPolyData>>& parts)
{
  auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  for (size_t b = 0; b < parts.size(); ++b)
  {
    blocks->SetBlock(static_cast<unsigned int>(b), parts[b]);
  }
  return blocks;
}

// The unlabelled fractions of `input` (a part, or all of them) on the grid.
std::vector<double> Unlabelled(vtkDataObject* input, int n, int fill, const double bounds[6])
{
  auto exact = LabelVoxelizer(input, n, fill, vtkSlicemapExactVoxelizer::OVERLAP_LAST, bounds);
  exact->SetLabelSource(vtkSlicemapExactVoxelizer::LABELS_NONE);
  exact->Update();
  return Fractions(exact->GetOutput());
}

// A fixed-seed sample of partly filled labelled voxels against an
// independent clip of their own label's mesh (ClippedFraction).
void CheckLabelClips(const std::string& name,
  const std::vector<vtkSmartPointer<vtkPolyData>>& parts, vtkSlicemapExactVoxelizer* exact,
  const std::vector<double>& fractions, const std::vector<vtkIdType>& labels, int samples)
{
  std::vector<vtkIdType> partial;
  for (size_t v = 0; v < fractions.size(); ++v)
  {
    if (labels[v] > 0 && fractions[v] > 0.0 && fractions[v] < 1.0)
    {
      partial.push_back(static_cast<vtkIdType>(v));
    }
  }
  std::mt19937 random(26);
  std::shuffle(partial.begin(), partial.end(), random);
  partial.resize(std::min<size_t>(partial.size(), samples));
  double spacing[3], grid[6];
  VoxelVolume(exact, spacing, grid);
  const int* dims = exact->GetResolvedDimensions();
  double clipped = 0.0;
  for (vtkIdType v : partial)
  {
    const int i = static_cast<int>(v % dims[0]);
    const int j = static_cast<int>((v / dims[0]) % dims[1]);
    const int k = static_cast<int>(v / (static_cast<vtkIdType>(dims[0]) * dims[1]));
    clipped = std::max(clipped,
      std::abs(ClippedFraction(parts[labels[v] - 1], grid, spacing, i, j, k) - fractions[v]));
  }
  Expect(!partial.empty() && clipped <= 1e-9, name + ": labelled voxels equal their clips");
}

// Label fractions of `parts` (blocks 1, 2, ...): each voxel the fraction of
// its label's part alone, those of label 0 the whole input's (to 1e-12, the
// same triangles in another order); LabelFractionVolumes each part's
// vtkMassProperties volume to 1e-9; all in [0, 1]; a fixed-seed sample of
// partly filled labelled voxels against a clip of their label's mesh.
void CheckLabelCase(const std::string& name, const std::vector<vtkSmartPointer<vtkPolyData>>& parts,
  int n, int fill, int policy, int samples)
{
  const auto blocks = Blocks(parts);
  double bounds[6];
  blocks->GetBounds(bounds);
  for (int a = 0; a < 3; ++a)
  {
    const double pad = 0.05 * (bounds[2 * a + 1] - bounds[2 * a]);
    bounds[2 * a] -= pad;
    bounds[2 * a + 1] += pad;
  }
  auto exact = LabelVoxelizer(blocks, n, fill, policy, bounds);
  exact->Update();
  vtkImageData* image = exact->GetOutput();
  const std::vector<double> fractions = Fractions(image);
  const std::vector<vtkIdType> labels = LabelValues(image);
  std::vector<std::vector<double>> alone;
  for (const auto& part : parts)
  {
    alone.push_back(Unlabelled(part, n, fill, bounds));
  }
  const std::vector<double> whole = Unlabelled(blocks, n, fill, bounds);
  double worst = 0.0, mass = 0.0, worstVolume = 0.0;
  vtkIdType shared = 0, outOfRange = 0;
  for (size_t v = 0; v < fractions.size(); ++v)
  {
    const double want = labels[v] > 0 ? alone[labels[v] - 1][v] : whole[v];
    worst = std::max(worst, std::abs(fractions[v] - want));
    outOfRange += !(fractions[v] >= 0.0 && fractions[v] <= 1.0);
    vtkIdType reaching = 0;
    for (const auto& part : alone)
    {
      reaching += part[v] > 0.0;
    }
    shared += labels[v] == 0 && reaching > 1;
  }
  vtkDataArray* volumes = image->GetFieldData()->GetArray("LabelFractionVolumes");
  for (size_t l = 0; l < parts.size(); ++l)
  {
    const double part = MassVolume(parts[l]);
    mass += part;
    worstVolume = std::max(worstVolume, std::abs(volumes->GetTuple1(l) / part - 1.0));
  }
  std::printf("%-24s %lld contested, %lld label-0 voxels reached by two parts; largest "
              "difference %.1e from each label's own fractions, part volumes %.1e, %.3f s\n",
    name.c_str(), static_cast<long long>(exact->GetNumberOfContestedVoxels()),
    static_cast<long long>(shared), worst, worstVolume, exact->GetStageSeconds("fraction"));
  Expect(worst <= 1e-12, name + ": each voxel the fraction of its label (label 0: the whole's)");
  Expect(outOfRange == 0, name + ": fractions in [0, 1]");
  Expect(
    volumes->GetNumberOfTuples() == static_cast<vtkIdType>(parts.size()) && worstVolume <= 1e-9,
    name + ": LabelFractionVolumes are the parts' volumes to 1e-9");
  CheckLabelClips(name, parts, exact, fractions, labels, samples);
  if (policy == vtkSlicemapExactVoxelizer::OVERLAP_LAST)
  {
    Expect(exact->GetNumberOfContestedVoxels() > 0 && shared > 0,
      name + ": the parts share voxels (contested, and label 0 reached by two)");
  }
}

// Disjoint parts: the sum of each label's voxels and of the label-0 voxels
// within its bounds (a voxel wider) is its volume, to 1e-9 in double and
// 1e-6 from the float array; GetFractionVolume() the parts' total.
void CheckDisjointLabels(const std::vector<vtkSmartPointer<vtkPolyData>>& parts, int n)
{
  const auto blocks = Blocks(parts);
  double bounds[6];
  blocks->GetBounds(bounds);
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] -= 0.1;
    bounds[2 * a + 1] += 0.1;
  }
  for (int precision : { vtkAlgorithm::DOUBLE_PRECISION, vtkAlgorithm::SINGLE_PRECISION })
  {
    auto exact = LabelVoxelizer(blocks, n, vtkSlicemapExactVoxelizer::NONZERO,
      vtkSlicemapExactVoxelizer::OVERLAP_LAST, bounds);
    exact->SetVolumeFractionPrecision(precision);
    exact->Update();
    const std::vector<double> fractions = Fractions(exact->GetOutput());
    const std::vector<vtkIdType> labels = LabelValues(exact->GetOutput());
    double spacing[3], grid[6];
    const double voxel = VoxelVolume(exact, spacing, grid);
    const int* dims = exact->GetResolvedDimensions();
    const double tolerance = precision == vtkAlgorithm::DOUBLE_PRECISION ? 1e-9 : 1e-6;
    double total = 0.0;
    for (size_t l = 0; l < parts.size(); ++l)
    {
      double b[6];
      parts[l]->GetBounds(b);
      int lo[3], hi[3];
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = static_cast<int>(std::floor((b[2 * a] - grid[2 * a]) / spacing[a])) - 1;
        hi[a] = static_cast<int>(std::floor((b[2 * a + 1] - grid[2 * a]) / spacing[a])) + 1;
      }
      double sum = 0.0;
      for (size_t v = 0; v < fractions.size(); ++v)
      {
        const int ijk[3] = { static_cast<int>(v % dims[0]), static_cast<int>(v / dims[0] % dims[1]),
          static_cast<int>(v / dims[0] / dims[1]) };
        bool near = true;
        for (int a = 0; a < 3; ++a)
        {
          near = near && ijk[a] >= lo[a] && ijk[a] <= hi[a];
        }
        sum += labels[v] == static_cast<vtkIdType>(l + 1) || (labels[v] == 0 && near) ? fractions[v]
                                                                                      : 0.0;
      }
      const double mass = MassVolume(parts[l]);
      total += mass;
      std::printf("disjoint label %zu (%s)      vtkMassProperties %.12g, fractions %.12g (%.1e)\n",
        l + 1, precision == vtkAlgorithm::DOUBLE_PRECISION ? "double" : "float", mass, sum * voxel,
        sum * voxel / mass - 1.0);
      Expect(std::abs(sum * voxel - mass) <= tolerance * mass,
        "disjoint labels: each label's fractions sum to its volume");
    }
    Expect(std::abs(exact->GetFractionVolume() - total) <= 1e-9 * total,
      "disjoint labels: GetFractionVolume() is the parts' volume to 1e-9");
  }
}

// A piece of a label volume equals the same voxels of the whole one (to
// rounding, 1e-13: each part is swept over its block within the piece).
void CheckLabelPieces(const std::string& name,
  const std::vector<vtkSmartPointer<vtkPolyData>>& parts, int n, const int extent[6])
{
  const auto blocks = Blocks(parts);
  double bounds[6];
  blocks->GetBounds(bounds);
  auto whole = LabelVoxelizer(blocks, n, vtkSlicemapExactVoxelizer::NONZERO,
    vtkSlicemapExactVoxelizer::OVERLAP_FIRST, bounds);
  whole->Update();
  const std::vector<double> all = Fractions(whole->GetOutput());
  const int* dims = whole->GetResolvedDimensions();
  auto piece = LabelVoxelizer(blocks, n, vtkSlicemapExactVoxelizer::NONZERO,
    vtkSlicemapExactVoxelizer::OVERLAP_FIRST, bounds);
  piece->UpdateExtent(extent);
  const std::vector<double> part = Fractions(piece->GetOutput());
  bool same = part.size() ==
    static_cast<size_t>(extent[1] - extent[0] + 1) * (extent[3] - extent[2] + 1) *
      (extent[5] - extent[4] + 1);
  size_t v = 0;
  double worst = 0.0;
  for (int k = extent[4]; same && k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        // (to rounding: a part's columns are summed from the piece's first slice)
        worst = std::max(
          worst, std::abs(part[v++] - all[(static_cast<size_t>(k) * dims[1] + j) * dims[0] + i]));
      }
    }
  }
  std::printf("%-24s a piece against the whole: largest difference %.1e\n", name.c_str(), worst);
  Expect(same && worst <= 1e-13, name + ": a piece's label fractions equal the whole's to 1e-13");
}

// A label whose part is open: an error naming it, and no array.
void CheckLabelRefusal(vtkPolyData* mesh, vtkPolyData* open)
{
  const auto blocks = Blocks({ mesh, open });
  double bounds[6];
  blocks->GetBounds(bounds);
  auto exact = LabelVoxelizer(blocks, 24, vtkSlicemapExactVoxelizer::NONZERO,
    vtkSlicemapExactVoxelizer::OVERLAP_LAST, bounds);
  const std::string errors = SlicemapTest::UpdateErrors(exact);
  const size_t message = errors.find("GenerateVolumeFraction");
  std::printf("%-24s refused: %s\n", "a label's open part",
    message == std::string::npos
      ? "(no error)"
      : errors.substr(message, errors.find('\n', message) - message).c_str());
  Expect(errors.find("label 2's part") != std::string::npos &&
      !exact->GetOutput()->GetPointData()->GetArray("VolumeFraction") &&
      exact->GetFractionVolume() == -1.0,
    "refused: a label's open part");
}

void CheckLabels(vtkPolyData* bunny, vtkPolyData* open)
{
  double b[6];
  bunny->GetBounds(b);
  const double size = b[1] - b[0];
  vtkNew<vtkTransform> overlap, apart;
  overlap->Translate(b[1] - 0.2 * size, 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
  overlap->RotateWXYZ(31.0, 1.0, 2.0, 3.0);
  apart->Translate(b[1] + 0.6 * size, b[2], b[4]);
  apart->RotateWXYZ(31.0, 1.0, 2.0, 3.0);
  const auto sphere = SlicemapTest::MakeSphere(0.35 * size, 24);
  const auto box = SlicemapTest::MakeBox(0.4 * size, 0.3 * size, 0.25 * size);
  const std::vector<vtkSmartPointer<vtkPolyData>> overlapping = { bunny,
    Transformed(sphere, overlap) };
  for (int fill : { vtkSlicemapExactVoxelizer::NONZERO, vtkSlicemapExactVoxelizer::PARITY })
  {
    for (int policy : { vtkSlicemapExactVoxelizer::OVERLAP_LAST,
           vtkSlicemapExactVoxelizer::OVERLAP_FIRST, vtkSlicemapExactVoxelizer::OVERLAP_SMALLEST })
    {
      const char* policies[] = { "last", "first", "smallest" };
      CheckLabelCase(std::string("labels ") +
          (fill == vtkSlicemapExactVoxelizer::PARITY ? "parity " : "nonzero ") + policies[policy],
        overlapping, 48, fill, policy, 20);
    }
  }
  // a small sphere on the bunny's +x tip: the label-0 voxels both reach lie
  // in few of the 32 x 32 tiles of columns (swept with the triangles near them)
  double tip[3] = { -VTK_DOUBLE_MAX, 0, 0 };
  for (vtkIdType p = 0; p < bunny->GetNumberOfPoints(); ++p)
  {
    double x[3];
    bunny->GetPoint(p, x);
    if (x[0] > tip[0])
    {
      std::copy(x, x + 3, tip);
    }
  }
  vtkNew<vtkTransform> atTip;
  atTip->Translate(tip);
  const std::vector<vtkSmartPointer<vtkPolyData>> touching = { bunny,
    Transformed(SlicemapTest::MakeSphere(0.08 * size, 24), atTip) };
  for (int fill : { vtkSlicemapExactVoxelizer::NONZERO, vtkSlicemapExactVoxelizer::PARITY })
  {
    CheckLabelCase(std::string("labels at a tip ") +
        (fill == vtkSlicemapExactVoxelizer::PARITY ? "parity" : "nonzero"),
      touching, 120, fill, vtkSlicemapExactVoxelizer::OVERLAP_LAST, 20);
  }
  CheckDisjointLabels({ bunny, Transformed(box, apart) }, 56);
  const int piece[6] = { 3, 30, 10, 41, 7, 25 };
  CheckLabelPieces("overlapping", overlapping, 40, piece);
  const int tipPiece[6] = { 50, 119, 0, 122, 0, 117 }; // the bunny reaches beyond it
  CheckLabelPieces("at a tip", touching, 120, tipPiece);
  CheckLabelRefusal(bunny, open);
}
}

int TestSlicemapVolumeFraction(int argc, char* argv[])
{
  const auto bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  CheckMesh("bunny00", bunny, 64, 40);
  CheckMesh("armadillo", SlicemapTest::ReadCGALMesh(argc, argv, "armadillo"), 48, 30);
  CheckMesh("elephant", SlicemapTest::ReadCGALMesh(argc, argv, "elephant"), 48, 30);
  vtkNew<vtkTransform> rotation;
  rotation->RotateWXYZ(31.0, 1.0, 2.0, 3.0);
  CheckMesh("rotated box", Transformed(SlicemapTest::MakeBox(1.0, 0.7, 0.4), rotation), 20, 30);
  CheckTies();
  CheckPieces(bunny);
  const auto holes = SlicemapTest::ReadCGALMesh(argc, argv, "holes");
  CheckRefusals(bunny, holes);
  CheckLabels(bunny, holes);
  return SlicemapTest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
