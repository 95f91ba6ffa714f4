// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The blocker counts the transmittance shading uses, evaluated on the GPU by
// the shader's own function (vtkSlicemapTransmittancePass::ComputeBlockerCounts),
// against exact ray crossings (double-precision ray-triangle tests on a
// vtkCellLocator's candidates; vtkOBBTree misses hits on large triangles) from the light to sample
// points on CGAL's lion and bunny over a ground plane, for a directional and a spot light. The
// shader counts the set bits in the slices before K = floor(z - Bias) of the point's column; the
// exact count is the number of distinct slices holding a crossing along that column before K (a
// surface slicemap merges crossings within one slice: the quantization). Ties (excused): a crossing
// within 1/100 slice of a slice face, or a count that changes when the column
// moves by 1/100 column. Then the same in extinction mode, where the slicemap
// is solid and the shader counts filled slices: against the slices whose
// centers an odd number of exact crossings precede, on the (closed) bunny.
// Then hair (polylines, cast as ribbons of the pass's LineWidth facing each
// light) on a sphere, with 1100 slices (two of the core's passes), against
// the same ribbons built here. And with per-texel slice fitting
// (AdaptiveSlices, surface): against the distinct slices of each column's own
// grid between its nearest and farthest exact crossing (ties: within 1/100 of
// those slices, widened by the GPU's float range), and in extinction mode
// (solid, the bunny) against that grid's slices whose centers an odd number
// of exact crossings precede. Every other sample must agree exactly, and
// ties must be rare.
#include "SlicemapRenderTestWindow.h"
#include "SlicemapTestUtilities.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellLocator.h"
#include "vtkCommand.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSlicemapTransmittancePass.h"
#include "vtkTestErrorObserver.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace
{
// world point of column-space (u, v, s)
void ColumnToWorld(vtkMatrix4x4* inverse, double u, double v, double s, double world[3])
{
  const double h[4] = { u, v, s, 1.0 };
  double p[4];
  inverse->MultiplyPoint(h, p);
  for (int k = 0; k < 3; ++k)
  {
    world[k] = p[k] / p[3];
  }
}

// Slice coordinates of the crossings of the column through (u, v) between
// slice coordinates -1 and ns + 1, exactly (double Moller-Trumbore on the
// candidate triangles of a cell locator).
std::vector<double> Crossings(vtkCellLocator* locator, vtkPolyData* mesh, vtkMatrix4x4* toColumn,
  vtkMatrix4x4* inverse, double u, double v, double ns)
{
  double a[3], b[3], dir[3];
  ColumnToWorld(inverse, u, v, -1.0, a);
  ColumnToWorld(inverse, u, v, ns + 1.0, b);
  for (int k = 0; k < 3; ++k)
  {
    dir[k] = b[k] - a[k];
  }
  vtkNew<vtkIdList> cells;
  locator->FindCellsAlongLine(a, b, 1e-6, cells);
  std::vector<double> result;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cells->GetNumberOfIds(); ++c)
  {
    mesh->GetCellPoints(cells->GetId(c), ids);
    double p0[3], p1[3], p2[3];
    mesh->GetPoint(ids->GetId(0), p0);
    for (vtkIdType k = 1; k + 1 < ids->GetNumberOfIds(); ++k)
    {
      mesh->GetPoint(ids->GetId(k), p1);
      mesh->GetPoint(ids->GetId(k + 1), p2);
      double e1[3], e2[3], pv[3], tv[3], qv[3];
      for (int i = 0; i < 3; ++i)
      {
        e1[i] = p1[i] - p0[i];
        e2[i] = p2[i] - p0[i];
        tv[i] = a[i] - p0[i];
      }
      vtkMath::Cross(dir, e2, pv);
      const double det = vtkMath::Dot(e1, pv);
      if (det == 0.0)
      {
        continue; // parallel to the column
      }
      const double bu = vtkMath::Dot(tv, pv) / det;
      vtkMath::Cross(tv, e1, qv);
      const double bv = vtkMath::Dot(dir, qv) / det;
      const double t = vtkMath::Dot(e2, qv) / det;
      if (bu < 0 || bv < 0 || bu + bv > 1 || t < 0 || t > 1)
      {
        continue;
      }
      double x[4] = { a[0] + t * dir[0], a[1] + t * dir[1], a[2] + t * dir[2], 1.0 }, h[4];
      toColumn->MultiplyPoint(x, h);
      result.push_back(h[2] / h[3]);
    }
  }
  return result;
}

// What a surface slicemap holds before slice k: the distinct slices with a
// crossing (crossings in one slice set one bit).
int DistinctSlicesBefore(const std::vector<double>& crossings, double k)
{
  std::set<long> slices;
  for (double s : crossings)
  {
    if (s < k)
    {
      slices.insert(static_cast<long>(std::floor(s)));
    }
  }
  return static_cast<int>(slices.size());
}

// What a solid slicemap holds before slice k: the slices whose centers an odd
// number of crossings precede (inside a closed surface).
int FilledSlicesBefore(const std::vector<double>& crossings, double k)
{
  int filled = 0;
  for (int slice = 0; slice < static_cast<int>(k); ++slice)
  {
    int before = 0;
    for (double s : crossings)
    {
      before += s < slice + 0.5;
    }
    filled += before % 2;
  }
  return filled;
}

// A fitted column (AdaptiveSlices): its slice coordinates s mapped to the
// column's own slices between its nearest and farthest crossing, as the
// range pass and the adaptive bake place them.
struct FittedColumn
{
  double Near = 0, Length = 0;
  int Slices = 0;
  explicit FittedColumn(const std::vector<double>& crossings, int ns)
    : Slices(ns)
  {
    if (!crossings.empty())
    {
      Near = *std::min_element(crossings.begin(), crossings.end());
      Length = *std::max_element(crossings.begin(), crossings.end()) - Near;
    }
  }
  double Local(double s) const { return Length > 0 ? (s - Near) / Length * Slices : 0.0; }
  // the slice of a crossing, [0, ns)
  long SliceOf(double s) const
  {
    return static_cast<long>(std::min<double>(Slices - 1, std::max(0.0, std::floor(Local(s)))));
  }
  // the slice before which a point at s counts, 'bias' slices of the whole map before it
  double Before(double s, double bias) const
  {
    const double t = s - bias;
    if (!(Length > 0))
    {
      return t > Near ? Slices : 0;
    }
    return std::min<double>(Slices, std::max(0.0, std::floor(Local(t))));
  }
};

// What a fitted surface slicemap holds before the slice of a point at s.
int FittedSlicesBefore(const std::vector<double>& crossings, double s, double bias, int ns)
{
  if (crossings.empty())
  {
    return 0;
  }
  const FittedColumn column(crossings, ns);
  const double k = column.Before(s, bias);
  std::set<long> slices;
  for (double c : crossings)
  {
    if (column.SliceOf(c) < k)
    {
      slices.insert(column.SliceOf(c));
    }
  }
  return static_cast<int>(slices.size());
}

// What a fitted solid slicemap holds before the slice of a point at s: the
// column's own slices whose centers an odd number of crossings precede.
int FittedFilledSlicesBefore(const std::vector<double>& crossings, double s, double bias, int ns)
{
  if (crossings.empty())
  {
    return 0;
  }
  const FittedColumn column(crossings, ns);
  std::vector<double> local;
  for (double c : crossings)
  {
    local.push_back(column.Local(c));
  }
  return FilledSlicesBefore(local, column.Before(s, bias));
}

// Within 1/100 slice of a slice face (surface) or center (solid) in a fitted
// column (its slices are shorter: the GPU's float near and far, good to
// about 1e-4 of the map's slices, move them by up to 1e-4 ns / length of its
// own); the nearest and farthest crossings lie on the end faces by
// construction.
bool FittedTie(const std::vector<double>& crossings, bool solid, double s, double bias, int ns)
{
  const FittedColumn column(crossings, ns);
  const double tolerance = 0.01 + (column.Length > 0 ? 1e-4 * ns / column.Length : 0.0);
  bool tie = false;
  for (double x : crossings)
  {
    const double u = column.Local(x), f = solid ? u - 0.5 : u;
    tie = tie || (std::abs(f - std::round(f)) < tolerance && (solid || (u > 0.5 && u < ns - 0.5)));
  }
  const double t = column.Local(s - bias);
  return tie || std::abs(t - std::round(t)) < tolerance ||
    (!(column.Length > 0) && std::abs(s - bias - column.Near) < 0.01);
}

// `samples` column-space points (cu, cv, cs) in the middle half of a map of
// res^2 columns (where the casters are), on column centers, their slice
// coordinates a quarter slice or more from the integers; `points` in world.
void SamplePoints(vtkMatrix4x4* inverse, int res, int ns, int samples, unsigned int seed,
  vtkPoints* points, std::vector<double>& cu, std::vector<double>& cv, std::vector<double>& cs)
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(seed);
  auto next = [&random]()
  {
    random->Next();
    return random->GetValue();
  };
  for (int i = 0; i < samples; ++i)
  {
    cu.push_back(std::floor(res * (0.25 + 0.5 * next())) + 0.5);
    cv.push_back(std::floor(res * (0.25 + 0.5 * next())) + 0.5);
    cs.push_back(std::floor(ns * next()) + 0.25 + 0.5 * next());
    double p[3];
    ColumnToWorld(inverse, cu.back(), cv.back(), cs.back(), p);
    points->InsertNextPoint(p);
  }
}

// The count the slicemap should hold before a point at slice coordinate z
// of a column with these crossings: surface, solid or fitted.
int ExpectedCount(
  const std::vector<double>& c, bool solid, bool fitted, double z, double bias, int ns)
{
  const double k = std::min<double>(ns, std::max(0.0, std::floor(z - bias)));
  if (fitted)
  {
    return solid ? FittedFilledSlicesBefore(c, z, bias, ns) : FittedSlicesBefore(c, z, bias, ns);
  }
  return solid ? FilledSlicesBefore(c, k) : DistinctSlicesBefore(c, k);
}

// A crossing within 1/100 slice of a slice face (surface) or center (solid).
bool CrossingTie(
  const std::vector<double>& crossings, bool solid, bool fitted, double z, double bias, int ns)
{
  if (fitted)
  {
    return FittedTie(crossings, solid, z, bias, ns);
  }
  for (double s : crossings)
  {
    const double f = solid ? s - 0.5 : s;
    if (std::abs(f - std::round(f)) < 0.01)
    {
      return true;
    }
  }
  return false;
}

bool CheckLight(vtkSlicemapTransmittancePass* pass, vtkRenderWindow* window, int index,
  vtkCellLocator* locator, vtkPolyData* mesh, const std::string& name, int samples,
  unsigned int seed)
{
  vtkNew<vtkMatrix4x4> toColumn, inverse;
  if (!pass->GetWorldToColumnMatrix(index, toColumn))
  {
    std::cerr << name << ": no slicemap\n";
    return false;
  }
  vtkMatrix4x4::Invert(toColumn, inverse);
  const int ns = pass->GetNumberOfSlices();
  const double bias = pass->GetBias();
  vtkNew<vtkPoints> points;
  std::vector<double> cu, cv, cs;
  SamplePoints(inverse, pass->GetResolution(), ns, samples, seed, points, cu, cv, cs);
  vtkNew<vtkIntArray> counts;
  if (!pass->ComputeBlockerCounts(window, index, points, counts))
  {
    std::cerr << name << ": ComputeBlockerCounts failed\n";
    return false;
  }
  int agree = 0, ties = 0, wrong = 0, blocked = 0, maxCount = 0;
  for (int i = 0; i < samples; ++i)
  {
    const auto crossings = Crossings(locator, mesh, toColumn, inverse, cu[i], cv[i], ns);
    const bool solid = pass->GetAttenuationMode() == vtkSlicemapTransmittancePass::EXTINCTION;
    const bool fitted = pass->GetAdaptiveSlices();
    const double z = cs[i];
    auto expected = [solid, fitted, z, bias, ns](const std::vector<double>& c)
    { return ExpectedCount(c, solid, fitted, z, bias, ns); };
    const int exact = expected(crossings);
    const int gpu = counts->GetValue(i);
    blocked += exact > 0;
    maxCount = std::max(maxCount, exact);
    if (gpu == exact)
    {
      ++agree;
      continue;
    }
    // a tie: a crossing on a slice face, or a count that changes when the
    // column moves by 1/100
    bool tie = CrossingTie(crossings, solid, fitted, z, bias, ns);
    const double d = 0.01;
    const double moves[4][2] = { { d, 0 }, { -d, 0 }, { 0, d }, { 0, -d } };
    for (const auto& m : moves)
    {
      tie = tie ||
        expected(Crossings(locator, mesh, toColumn, inverse, cu[i] + m[0], cv[i] + m[1], ns)) !=
          exact;
    }
    if (tie)
    {
      ++ties;
    }
    else
    {
      if (wrong < 10)
      {
        std::cerr << name << ": column (" << cu[i] << ", " << cv[i] << ") slice " << cs[i]
                  << ": shader counts " << gpu << ", exact " << exact << "\n";
      }
      ++wrong;
    }
  }
  std::cout << name << ": " << samples << " samples, " << agree << " agree, " << ties << " ties, "
            << wrong << " wrong; " << blocked << " behind blockers, up to " << maxCount
            << " blockers\n";
  if (wrong > 0 || ties > samples / 50 || blocked < samples / 10 || maxCount < 4)
  {
    std::cerr << name << ": FAILED (wrong samples, too many ties, or too few blockers to "
              << "test)\n";
    return false;
  }
  return true;
}

// Per-texel slice fitting: each column's slices between its own nearest and
// farthest crossing (the range pass on the GPU), both lights.
bool CheckFitted(vtkSlicemapTransmittancePass* pass, vtkRenderWindow* window,
  vtkCellLocator* locator, vtkPolyData* mesh)
{
  pass->AdaptiveSlicesOn();
  window->Render();
  bool ok = CheckLight(pass, window, 0, locator, mesh, "directional, fitted", 3000, 23);
  ok = CheckLight(pass, window, 1, locator, mesh, "spot, fitted", 3000, 29) && ok;
  pass->AdaptiveSlicesOff();
  return ok;
}

// Hair: `strands` polylines of `points` points each, rooted on the upper
// part of a sphere (center c, radius r) and growing outwards, bent down by
// gravity and noise (fixed seed).
vtkSmartPointer<vtkPolyData> MakeHair(
  const double c[3], double r, int strands, int points, unsigned int seed)
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(seed);
  auto next = [&random]()
  {
    random->Next();
    return random->GetValue();
  };
  vtkNew<vtkPoints> xyz;
  vtkNew<vtkCellArray> lines;
  for (int s = 0; s < strands; ++s)
  {
    const double z = -0.2 + 1.2 * next(), phi = 2 * vtkMath::Pi() * next();
    const double rho = std::sqrt(std::max(0.0, 1 - std::min(z, 1.0) * std::min(z, 1.0)));
    double d[3] = { rho * std::cos(phi), rho * std::sin(phi), std::min(z, 1.0) };
    double p[3] = { c[0] + r * d[0], c[1] + r * d[1], c[2] + r * d[2] };
    lines->InsertNextCell(points);
    for (int k = 0; k < points; ++k)
    {
      lines->InsertCellPoint(xyz->InsertNextPoint(p));
      for (int i = 0; i < 3; ++i)
      {
        d[i] += 0.3 * (next() - 0.5) - (i == 2 ? 0.12 : 0.0);
      }
      vtkMath::Normalize(d);
      for (int i = 0; i < 3; ++i)
      {
        p[i] += 0.04 * r * d[i];
      }
    }
  }
  vtkNew<vtkPolyData> hair;
  hair->SetPoints(xyz);
  hair->SetLines(lines);
  return hair;
}

// The ribbons the pass makes of `lines` for a light at `eye` (positional)
// or shining along `direction`, as triangles: at point i of a line,
// p_i -/+ width / 2 * s_i, s_i = unit(t_i x l_i), t_i = p_(i+1) - p_(i-1)
// (one-sided at the ends), l_i towards the light; two triangles a segment.
vtkSmartPointer<vtkPolyData> MakeRibbons(
  vtkPolyData* lines, double width, const double eye[3], const double direction[3], bool positional)
{
  vtkNew<vtkPoints> xyz;
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    lines->GetCellPoints(c, ids);
    const vtkIdType n = ids->GetNumberOfIds();
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3], next[3], prev[3], t[3], l[3], side[3];
      lines->GetPoint(ids->GetId(i), p);
      lines->GetPoint(ids->GetId(std::min(i + 1, n - 1)), next);
      lines->GetPoint(ids->GetId(std::max<vtkIdType>(i - 1, 0)), prev);
      for (int k = 0; k < 3; ++k)
      {
        t[k] = next[k] - prev[k];
        l[k] = positional ? eye[k] - p[k] : -direction[k];
      }
      vtkMath::Cross(t, l, side);
      vtkMath::Normalize(side);
      const vtkIdType left = xyz->InsertNextPoint(
        p[0] - 0.5 * width * side[0], p[1] - 0.5 * width * side[1], p[2] - 0.5 * width * side[2]);
      xyz->InsertNextPoint(
        p[0] + 0.5 * width * side[0], p[1] + 0.5 * width * side[1], p[2] + 0.5 * width * side[2]);
      if (i + 1 < n)
      {
        const vtkIdType a[3] = { left, left + 1, left + 2 },
                        b[3] = { left + 1, left + 3, left + 2 };
        triangles->InsertNextCell(3, a);
        triangles->InsertNextCell(3, b);
      }
    }
  }
  vtkNew<vtkPolyData> ribbons;
  ribbons->SetPoints(xyz);
  ribbons->SetPolys(triangles);
  return ribbons;
}

// Hair on a head (a sphere), baked with 1100 slices (two passes of the
// core): the counts against exact crossings of the head and of each
// light's ribbons.
bool CheckHair(vtkRenderWindow* window)
{
  const double center[3] = { 0, 0, 0.5 };
  auto head = SlicemapTest::MakeSphere(0.3, 48);
  vtkNew<vtkTransform> place;
  place->Translate(center);
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(head);
  move->SetTransform(place);
  move->Update();
  auto hair = MakeHair(center, 0.3, 1500, 16, 5);
  vtkNew<vtkRenderer> renderer;
  for (vtkPolyData* pd : { static_cast<vtkPolyData*>(move->GetOutput()), hair.Get() })
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(pd);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
  }
  const double positions[2][3] = { { 0.7, -0.4, 2.0 }, { -1.5, -2.0, 2.5 } };
  for (int j = 0; j < 2; ++j)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(j == 1);
    light->SetConeAngle(35);
    light->SetPosition(positions[j][0], positions[j][1], positions[j][2]);
    light->SetFocalPoint(center);
    renderer->AddLight(light);
  }
  vtkNew<vtkSlicemapTransmittancePass> pass;
  const double width = 0.012;
  pass->SetResolution(256);
  pass->SetNumberOfSlices(1100);
  pass->SetBias(1.0);
  pass->SetLineWidth(width);
  renderer->SetPass(pass);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();
  const vtkIdType ribbonTriangles = 2 * (hair->GetNumberOfPoints() - hair->GetNumberOfCells());
  std::cout << "hair: " << pass->GetNumberOfCasterTriangles() << " triangles (" << ribbonTriangles
            << " of ribbons)\n";
  bool ok = pass->GetNumberOfShadowingLights() == 2 &&
    pass->GetNumberOfCasterTriangles() == move->GetOutput()->GetNumberOfCells() + ribbonTriangles;
  for (int j = 0; j < 2 && ok; ++j)
  {
    double eye[3], focal[3], direction[3];
    pass->GetShadowingLight(j)->GetTransformedPosition(eye);
    pass->GetShadowingLight(j)->GetTransformedFocalPoint(focal);
    vtkMath::Subtract(focal, eye, direction);
    vtkMath::Normalize(direction);
    vtkNew<vtkAppendPolyData> exact;
    exact->AddInputData(move->GetOutput());
    exact->AddInputData(MakeRibbons(hair, width, eye, direction, j == 1));
    exact->Update();
    vtkNew<vtkCellLocator> locator;
    locator->SetDataSet(exact->GetOutput());
    locator->BuildLocator();
    ok = CheckLight(pass, window, j, locator, exact->GetOutput(),
      j == 0 ? "hair, directional" : "hair, spot", 3000, 19 + j);
  }
  window->RemoveRenderer(renderer);
  return ok;
}
// A CGAL mesh scaled to one unit across, standing on z = 0, centred at (x, 0).
vtkSmartPointer<vtkPolyData> Placed(vtkPolyData* mesh, double x)
{
  double b[6];
  mesh->GetBounds(b);
  const double size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  vtkNew<vtkTransform> place;
  place->Translate(x, 0.0, 0.0);
  place->Scale(1.0 / size, 1.0 / size, 1.0 / size);
  place->Translate(-0.5 * (b[0] + b[1]), -0.5 * (b[2] + b[3]), -b[4]);
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(mesh);
  move->SetTransform(place);
  move->Update();
  return move->GetOutput();
}

// Extinction mode: a solid (XOR) slicemap of closed casters, the shader
// counting filled slices, with the map's slices and fitted to each column;
// the bunny alone (the lion and the ground are open), through `mapper`.
bool CheckSolid(int argc, char* argv[], vtkSlicemapTransmittancePass* pass, vtkRenderWindow* window,
  vtkPolyDataMapper* mapper)
{
  vtkSmartPointer<vtkPolyData> solid =
    Placed(SlicemapTest::ReadCGALMesh(argc, argv, "bunny00"), 0.0);
  mapper->SetInputData(solid);
  pass->SetAttenuationModeToExtinction();
  window->Render();
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(solid);
  locator->BuildLocator();
  bool ok = CheckLight(pass, window, 0, locator, solid, "directional, solid", 1500, 13);
  ok = CheckLight(pass, window, 1, locator, solid, "spot, solid", 1500, 17) && ok;
  pass->AdaptiveSlicesOn();
  window->Render();
  ok = CheckLight(pass, window, 0, locator, solid, "directional, solid, fitted", 1500, 31) && ok;
  ok = CheckLight(pass, window, 1, locator, solid, "spot, solid, fitted", 1500, 37) && ok;
  pass->AdaptiveSlicesOff();
  return ok;
}

// A directional sun (orthographic slicemap) and a spot light (perspective).
void AddLights(vtkRenderer* renderer)
{
  vtkNew<vtkLight> sun; // directional: orthographic slicemap
  sun->SetLightTypeToSceneLight();
  sun->SetPositional(false);
  sun->SetPosition(0.7, -0.4, 2.0);
  sun->SetFocalPoint(0, 0, 0);
  renderer->AddLight(sun);
  vtkNew<vtkLight> spot; // spot: perspective slicemap
  spot->SetLightTypeToSceneLight();
  spot->SetPositional(true);
  spot->SetPosition(-1.5, -2.0, 2.5);
  spot->SetFocalPoint(0, 0, 0.3);
  spot->SetConeAngle(35);
  renderer->AddLight(spot);
}

// Bad input: a clear error, no crash.
bool CheckBadInput(vtkSlicemapTransmittancePass* pass, vtkRenderWindow* window)
{
  vtkNew<vtkIntArray> counts;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  vtkNew<vtkTest::ErrorObserver> observer;
  pass->AddObserver(vtkCommand::ErrorEvent, observer);
  const bool badIndex = pass->ComputeBlockerCounts(window, 5, points, counts);
  const std::string indexError = observer->GetErrorMessage();
  observer->Clear();
  const bool badWindow = pass->ComputeBlockerCounts(nullptr, 0, points, counts);
  const std::string windowError = observer->GetErrorMessage();
  pass->RemoveObservers(vtkCommand::ErrorEvent);
  if (badIndex || badWindow || indexError.find("No slicemap 5") == std::string::npos ||
    windowError.find("render window") == std::string::npos)
  {
    std::cerr << "ComputeBlockerCounts accepted a bad light index or window: '" << indexError
              << "', '" << windowError << "'\n";
    return false;
  }
  return true;
}
}

int TestSlicemapTransmittanceCounts(int argc, char* argv[])
{
  vtkSmartPointer<vtkRenderWindow> window = SlicemapRenderTest::MakeWindow(200, 200);
  if (!window)
  {
    return EXIT_FAILURE;
  }

  // lion and bunny side by side over a ground plane: CGAL's meshes, scaled
  // to about one unit and placed by hand
  vtkNew<vtkAppendPolyData> everything;
  vtkNew<vtkRenderer> renderer;
  const char* names[2] = { "lion", "bunny00" };
  for (int m = 0; m < 2; ++m)
  {
    auto mesh = SlicemapTest::ReadCGALMesh(argc, argv, names[m]);
    if (mesh->GetNumberOfCells() == 0)
    {
      return EXIT_FAILURE;
    }
    everything->AddInputData(Placed(mesh, m == 0 ? -0.6 : 0.6));
  }
  vtkNew<vtkPlaneSource> ground;
  ground->SetOrigin(-2, -2, -0.05);
  ground->SetPoint1(2, -2, -0.05);
  ground->SetPoint2(-2, 2, -0.05);
  vtkNew<vtkTriangleFilter> groundTriangles;
  groundTriangles->SetInputConnection(ground->GetOutputPort());
  groundTriangles->Update();
  everything->AddInputData(groundTriangles->GetOutput());
  everything->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(everything->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);

  AddLights(renderer);

  vtkNew<vtkSlicemapTransmittancePass> pass;
  pass->SetResolution(256);
  pass->SetNumberOfSlices(300); // three layers, the last one partly used
  pass->SetBias(1.0);
  renderer->SetPass(pass);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();
  if (pass->GetNumberOfShadowingLights() != 2 || pass->GetNumberOfOpacityGroups() != 1)
  {
    std::cerr << "Expected 2 shadowing lights and 1 opacity group, got "
              << pass->GetNumberOfShadowingLights() << " and " << pass->GetNumberOfOpacityGroups()
              << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "casters: " << pass->GetNumberOfCasterTriangles() << " triangles\n";

  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(everything->GetOutput());
  locator->BuildLocator();
  bool ok = CheckLight(pass, window, 0, locator, everything->GetOutput(), "directional", 3000, 7);
  ok = CheckLight(pass, window, 1, locator, everything->GetOutput(), "spot", 3000, 11) && ok;

  ok = CheckFitted(pass, window, locator, everything->GetOutput()) && ok;

  ok = CheckSolid(argc, argv, pass, window, mapper) && ok;
  ok = CheckHair(window) && ok;

  ok = CheckBadInput(pass, window) && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
