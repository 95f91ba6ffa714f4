// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapBoundaryCaps on open spheres (holes, a cap cut off along a
// zig-zag of triangles, a crack): the caps close the mesh, so w_mesh = W - c
// with W an integer, to 1e-9 at random points (w_mesh and c as direct double
// sums of the triangles' solid angles); and Sample returns every centre where
// |c| >= 1/2, with c to 1e-9 or nearer to c than any half-integer (what
// deciding |W - c| > 1/2 needs). The open edges found from the components
// check's BoundaryPoints are all the open edges, on damaged, flipped and
// non-manifold meshes.
#include "SlicemapTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapBoundaryCaps.h"
#include "vtkSlicemapComponents.h"
#include "vtkSlicemapGrid.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Expect;
namespace Caps = vtkSlicemapBoundaryCaps;

struct Mesh
{
  vtkNew<vtkPoints> Points;
  std::vector<vtkIdType> Triangles;
};

// A unit-diameter sphere without the triangles `drop` picks (by index and
// centroid).
void OpenSphere(
  Mesh& mesh, int theta, int phi, const std::function<bool(vtkIdType, const double*)>& drop)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputConnection(sphere->GetOutputPort());
  triangulate->Update();
  vtkPolyData* out = triangulate->GetOutput();
  mesh.Points->SetDataTypeToDouble();
  mesh.Points->DeepCopy(out->GetPoints());
  vtkIdType n;
  const vtkIdType* ids;
  auto cells = vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  vtkIdType index = 0;
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell(), ++index)
  {
    cells->GetCurrentCell(n, ids);
    double centroid[3] = { 0, 0, 0 }, x[3];
    for (int k = 0; k < 3; ++k)
    {
      mesh.Points->GetPoint(ids[k], x);
      for (int a = 0; a < 3; ++a)
      {
        centroid[a] += x[a] / 3.0;
      }
    }
    if (!drop(index, centroid))
    {
      mesh.Triangles.insert(mesh.Triangles.end(), ids, ids + 3);
    }
  }
}

// The sum of the winding numbers of `triangles` at p (ids past the points:
// the caps' apexes).
double Winding(const Mesh& mesh, const Caps::Caps& caps, const std::vector<vtkIdType>& triangles,
  const double p[3])
{
  const vtkIdType n = mesh.Points->GetNumberOfPoints();
  double sum = 0.0;
  for (size_t t = 0; t < triangles.size(); t += 3)
  {
    double x[3][3];
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType id = triangles[t + k];
      if (id < n)
      {
        mesh.Points->GetPoint(id, x[k]);
      }
      else
      {
        std::copy_n(&caps.Apexes[3 * (id - n)], 3, x[k]);
      }
    }
    sum += Caps::TriangleWinding(x[0], x[1], x[2], p);
  }
  return sum;
}

void CheckCaps(const Mesh& mesh, const std::string& what)
{
  const Caps::Caps caps = Caps::Build(mesh.Points, mesh.Triangles, nullptr);
  // a triangle an open edge (a loop of three: one), and (long loops) one a
  // chord of their runs' fans
  Expect(caps.Loops > 0 && caps.OpenEdges > 0 &&
      caps.Triangles.size() >= 3 * static_cast<size_t>(caps.OpenEdges - 2 * caps.Loops) &&
      caps.Triangles.size() < 6 * static_cast<size_t>(caps.OpenEdges),
    what + ": " + std::to_string(caps.Loops) + " loops, " + std::to_string(caps.OpenEdges) +
      " open edges");
  std::mt19937 random(24);
  std::uniform_real_distribution<double> coordinate(-0.7, 0.7);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i)
  {
    const double p[3] = { coordinate(random), coordinate(random), coordinate(random) };
    const double closed =
      Winding(mesh, caps, mesh.Triangles, p) + Winding(mesh, caps, caps.Triangles, p);
    worst = std::max(worst, std::abs(closed - std::round(closed)));
  }
  Expect(
    worst <= 1e-9, what + ": mesh + caps not closed, W off an integer by " + std::to_string(worst));

  vtkSlicemapGrid grid;
  for (int a = 0; a < 3; ++a)
  {
    grid.Dims[a] = 32;
    grid.Bounds[2 * a] = -0.6;
    grid.Bounds[2 * a + 1] = 0.6;
  }
  const int extent[6] = { 0, grid.Dims[0] - 1, 0, grid.Dims[1] - 1, 0, grid.Dims[2] - 1 };
  std::map<vtkIdType, double> sampled;
  for (const auto& s : Caps::Sample(mesh.Points, caps, grid, extent, []() { return true; }))
  {
    sampled[s.first] = s.second;
  }
  vtkIdType missing = 0, off = 0;
  for (int k = 0; k < grid.Dims[2]; ++k)
  {
    for (int j = 0; j < grid.Dims[1]; ++j)
    {
      for (int i = 0; i < grid.Dims[0]; ++i)
      {
        const double p[3] = { grid.Center(0, i), grid.Center(1, j), grid.Center(2, k) };
        const double c = Winding(mesh, caps, caps.Triangles, p);
        const auto found = sampled.find(i + grid.Dims[0] * (j + grid.Dims[1] * k));
        missing += found == sampled.end() && std::abs(c) >= 0.5;
        const double error = found == sampled.end() ? 0.0 : std::abs(found->second - c);
        off += error > 1e-9 && error >= std::abs(c - std::floor(c) - 0.5);
      }
    }
  }
  Expect(
    missing == 0, what + ": " + std::to_string(missing) + " centres with |c| >= 1/2 unsampled");
  Expect(off == 0,
    what + ": " + std::to_string(off) +
      " samples off the direct sum by > 1e-9 and across a half-integer");
}

// The caps from the BoundaryPoints of vtkSlicemapComponents::Analyze (after
// its repair) equal those from all the edges of the repaired triangles.
void CheckBoundaryPoints(const Mesh& mesh, const std::string& what)
{
  std::vector<vtkIdType> triangles = mesh.Triangles;
  const vtkSlicemapComponents::Report report =
    vtkSlicemapComponents::Analyze(mesh.Points, triangles, nullptr);
  vtkSlicemapComponents::Reverse(triangles, report);
  const Caps::Caps all = Caps::Build(mesh.Points, triangles, nullptr);
  const Caps::Caps some = Caps::Build(mesh.Points, triangles, nullptr, &report.BoundaryPoints);
  Expect(all.OpenEdges > 0 && some.OpenEdges == all.OpenEdges && some.Loops == all.Loops &&
      some.Triangles == all.Triangles && some.Apexes == all.Apexes,
    what + ": caps from " + std::to_string(report.BoundaryPoints.size()) + " boundary points: " +
      std::to_string(some.OpenEdges) + " open edges, all edges: " + std::to_string(all.OpenEdges));
}

// `mesh` with a share of its triangles flipped (fixed seed).
Mesh Flipped(const Mesh& mesh, double share, unsigned seed)
{
  Mesh out;
  out.Points->DeepCopy(mesh.Points);
  out.Triangles = mesh.Triangles;
  std::mt19937 random(seed);
  std::bernoulli_distribution flip(share);
  for (size_t t = 0; t < out.Triangles.size(); t += 3)
  {
    if (flip(random))
    {
      std::swap(out.Triangles[t + 1], out.Triangles[t + 2]);
    }
  }
  return out;
}
}

int TestSlicemapBoundaryCaps(int, char*[])
{
  {
    Mesh holes; // holes, flips, and edges of four triangles (a flipped copy of a part)
    OpenSphere(holes, 24, 16, [](vtkIdType t, const double*) { return t % 29 == 0; });
    CheckBoundaryPoints(holes, "holes");
    const Mesh flipped = Flipped(holes, 0.3, 24);
    CheckBoundaryPoints(flipped, "holes, 30% flipped");
    Mesh doubled = Flipped(holes, 0.0, 0);
    const size_t half = doubled.Triangles.size() / 2;
    for (size_t t = 0; t < half; t += 3)
    {
      doubled.Triangles.insert(doubled.Triangles.end(),
        { flipped.Triangles[t], flipped.Triangles[t + 2], flipped.Triangles[t + 1] });
    }
    CheckBoundaryPoints(doubled, "holes and a flipped copy of half");
  }
  {
    // A tetrahedron (a, b, c, d) with the face (a, c, b) flipped, and two
    // loose triangles along b -> a: edge ab is used a -> b twice and b -> a
    // twice (balanced) until the repair turns the face back; then it is open
    // twice. a and b have the largest ids: no other edge starts at a.
    Mesh mesh;
    const double x[6][3] = { { 0.5, -1, 0.5 }, { 0.5, -1, -0.5 }, { 0, 1, 0 }, { 0, 0, 1 },
      { 0, 0, 0 }, { 1, 0, 0 } };
    for (const double* p : x)
    {
      mesh.Points->InsertNextPoint(p);
    }
    enum : vtkIdType
    {
      X,
      Y,
      C,
      D,
      A,
      B
    };
    mesh.Triangles = { A, B, C, A, B, D, A, D, C, B, C, D, X, B, A, Y, B, A };
    CheckBoundaryPoints(mesh, "edge of four triangles, open once repaired");
  }
  {
    Mesh mesh; // a cap and every 37th triangle removed
    OpenSphere(
      mesh, 24, 16, [](vtkIdType t, const double* c) { return c[2] > 0.3 || t % 37 == 0; });
    CheckCaps(mesh, "sphere with holes");
  }
  {
    Mesh mesh; // cut by centroids: the loop zig-zags between two rings
    OpenSphere(mesh, 48, 32, [](vtkIdType, const double* c) { return c[2] > 0.1; });
    CheckCaps(mesh, "cap cut off");
  }
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
