// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapComponents' orientation repair on generated shapes, triangles
// flipped at random (fixed seeds):
// - a closed sphere and torus with 1%, 30% and 49% of their triangles flipped
//   come back exactly as they were (the flipped ones, and only those, turned
//   back); with 70% flipped the majority wins and the inward result is then
//   reversed, so the triangles come back as well;
// - two components with different flips are repaired each on its own;
// - a Moebius strip (not orientable) is counted and left as given, while an
//   annulus with flipped triangles is repaired;
// - orientation does not propagate across a non-manifold edge;
// - a soup (each triangle its own points) is repaired once welded;
// - a consistent mesh is never touched.
#include "SlicemapTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapComponents.h"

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
namespace Components = vtkSlicemapComponents;

struct Mesh
{
  vtkNew<vtkPoints> Points;
  std::vector<vtkIdType> Triangles;
};

// The triangles of `poly` with three distinct ids (the welded shapes keep
// collapsed triangles at their seams, which belong to no component).
void AddTriangles(Mesh& mesh, vtkPolyData* poly)
{
  const vtkIdType offset = mesh.Points->GetNumberOfPoints();
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    mesh.Points->InsertNextPoint(poly->GetPoint(i));
  }
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* polys = poly->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    if (npts == 3 && ids[0] != ids[1] && ids[1] != ids[2] && ids[2] != ids[0])
    {
      mesh.Triangles.insert(
        mesh.Triangles.end(), { ids[0] + offset, ids[1] + offset, ids[2] + offset });
    }
  }
}

// Flip `fraction` of the triangles [first, last) (a set drawn from `seed` by
// a Fisher-Yates shuffle on std::mt19937's raw output: the same everywhere);
// the flipped ones, sorted, are appended to `flipped`.
void FlipAtRandom(std::vector<vtkIdType>& triangles, vtkIdType first, vtkIdType last,
  double fraction, unsigned int seed, std::vector<vtkIdType>& flipped)
{
  std::vector<vtkIdType> order;
  for (vtkIdType t = first; t < last; ++t)
  {
    order.push_back(t);
  }
  std::mt19937 random(seed);
  for (size_t i = order.size() - 1; i > 0; --i)
  {
    std::swap(order[i], order[random() % (i + 1)]);
  }
  order.resize(static_cast<size_t>(std::lround(fraction * static_cast<double>(last - first))));
  std::sort(order.begin(), order.end());
  for (vtkIdType t : order)
  {
    std::swap(triangles[3 * t + 1], triangles[3 * t + 2]);
  }
  flipped.insert(flipped.end(), order.begin(), order.end());
}

double Area(vtkPoints* points, const vtkIdType* t)
{
  double a[3], b[3], c[3];
  points->GetPoint(t[0], a);
  points->GetPoint(t[1], b);
  points->GetPoint(t[2], c);
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

// The share of the area of triangles [first, last) in `flipped`.
double FlippedShare(
  const Mesh& mesh, vtkIdType first, vtkIdType last, const std::vector<vtkIdType>& flipped)
{
  double all = 0, part = 0;
  for (vtkIdType t = first; t < last; ++t)
  {
    all += Area(mesh.Points, mesh.Triangles.data() + 3 * t);
  }
  for (vtkIdType t : flipped)
  {
    part += t >= first && t < last ? Area(mesh.Points, mesh.Triangles.data() + 3 * t) : 0.0;
  }
  return part / all;
}

vtkIdType NumberOfTriangles(const Mesh& mesh)
{
  return static_cast<vtkIdType>(mesh.Triangles.size() / 3);
}

// Analyze (welded through `canonical` when given), Reverse, and expect the
// counts and the original triangles back.
Components::Report Repair(const Mesh& mesh, std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>* canonical, const std::string& what)
{
  const Components::Report r = Components::Analyze(mesh.Points, triangles, canonical);
  Components::Reverse(triangles, r);
  Expect(triangles == mesh.Triangles, what + ": the original triangles back");
  return r;
}

void TestClosed(const char* name, vtkPolyData* shape)
{
  Mesh mesh;
  AddTriangles(mesh, shape);
  const vtkIdType n = NumberOfTriangles(mesh);
  std::vector<vtkIdType> same = mesh.Triangles;
  const Components::Report consistent = Repair(mesh, same, nullptr, name);
  Expect(consistent.Inconsistent == 0 && consistent.ToFlip.empty() && consistent.Repaired == 0,
    std::string(name) + ": consistent as given, nothing flipped");
  for (double fraction : { 0.01, 0.30, 0.49, 0.70 })
  {
    const std::string what = std::string(name) + ", " +
      std::to_string(static_cast<int>(100 * fraction + 0.5)) + "% flipped";
    std::vector<vtkIdType> triangles = mesh.Triangles, flipped;
    FlipAtRandom(triangles, 0, n, fraction, 2026, flipped);
    const bool minority = fraction < 0.5;
    Expect((FlippedShare(mesh, 0, n, flipped) < 0.5) == minority,
      what + ": the flipped triangles' share of the area is on the expected side of 1/2");
    const Components::Report r = Repair(mesh, triangles, nullptr, what);
    Expect(r.Components == 1 && r.Inconsistent == 1 && r.Repaired == 1 && r.NonOrientable == 0,
      what + ": one inconsistent component, repaired");
    const vtkIdType expected = minority ? static_cast<vtkIdType>(flipped.size())
                                        : n - static_cast<vtkIdType>(flipped.size());
    Expect(static_cast<vtkIdType>(r.ToFlip.size()) == expected,
      what + ": " + std::to_string(r.ToFlip.size()) + " triangles flipped");
    Expect(minority ? r.ToFlip == flipped : r.Inward == 1 && r.Reversed == 1,
      what +
        (minority ? ": exactly the flipped ones turned back"
                  : ": the majority wins, and the inward result is reversed"));
    Expect(r.Edges.Open == 0 && r.Edges.NonManifold == 0, what + ": closed");
  }
}

void TestTwoComponents()
{
  Mesh mesh;
  AddTriangles(mesh, SlicemapTest::MakeSphere(1.0, 16));
  const vtkIdType sphere = NumberOfTriangles(mesh);
  AddTriangles(mesh, SlicemapTest::RandomlyPlaced(SlicemapTest::MakeTorus(1.0, 0.3, 16), 5));
  const vtkIdType all = NumberOfTriangles(mesh);
  std::vector<vtkIdType> triangles = mesh.Triangles, flipped;
  FlipAtRandom(triangles, 0, sphere, 0.1, 7, flipped);
  FlipAtRandom(triangles, sphere, all, 0.4, 8, flipped);
  const Components::Report r = Repair(mesh, triangles, nullptr, "a sphere and a torus");
  Expect(r.Components == 2 && r.Inconsistent == 2 && r.Repaired == 2 && r.ToFlip == flipped,
    "a sphere (10% flipped) and a torus (40%): both repaired, each on its own");
}

// A strip of `segments` quads around a circle of radius 2, its cross line
// turning by `twist` half turns on the way (1: a Moebius strip).
void AddStrip(Mesh& mesh, int segments, int twist)
{
  const vtkIdType first = mesh.Points->GetNumberOfPoints();
  for (int i = 0; i < segments; ++i)
  {
    const double u = 2 * M_PI * i / segments, half = twist * u / 2;
    for (double s : { -0.5, 0.5 })
    {
      const double r = 2 + s * std::cos(half);
      mesh.Points->InsertNextPoint(r * std::cos(u), r * std::sin(u), s * std::sin(half));
    }
  }
  for (int i = 0; i < segments; ++i)
  {
    const vtkIdType a = first + 2 * i, b = a + 1;
    vtkIdType c = first + 2 * ((i + 1) % segments), d = c + 1;
    if (i == segments - 1 && twist % 2 == 1)
    {
      std::swap(c, d); // the cross line comes back reversed
    }
    mesh.Triangles.insert(mesh.Triangles.end(), { a, c, d, a, d, b });
  }
}

void TestStrips()
{
  Mesh moebius;
  AddStrip(moebius, 40, 1);
  std::vector<vtkIdType> triangles = moebius.Triangles;
  const Components::Report r = Repair(moebius, triangles, nullptr, "a Moebius strip");
  Expect(r.Components == 1 && r.Inconsistent == 1 && r.NonOrientable == 1 && r.Repaired == 0 &&
      r.ToFlip.empty(),
    "a Moebius strip: inconsistent, not orientable, left as given");
  Expect(r.Edges.Open == 2 * 40, "a Moebius strip: one boundary of 80 edges");

  Mesh annulus;
  AddStrip(annulus, 40, 2);
  std::vector<vtkIdType> flipped;
  triangles = annulus.Triangles;
  FlipAtRandom(triangles, 0, NumberOfTriangles(annulus), 0.25, 3, flipped);
  const Components::Report a = Repair(annulus, triangles, nullptr, "an annulus");
  Expect(a.Inconsistent == 1 && a.Repaired == 1 && a.NonOrientable == 0 && a.ToFlip == flipped,
    "an open annulus (a full twist), 25% flipped: repaired");
}

void TestNonManifold()
{
  // Two tetrahedra sharing the edge 0-1 (used four times): the small one
  // faces inward, the big one has one face flipped. Orientation does not
  // cross the shared edge, so only that face is turned back.
  Mesh mesh;
  const double corners[6][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, -0.5, 0 },
    { 0, 0, -0.5 } };
  for (const auto& c : corners)
  {
    mesh.Points->InsertNextPoint(c);
  }
  mesh.Triangles = { 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, // outward
    0, 1, 4, 0, 5, 1, 0, 4, 5, 1, 5, 4 };                // inward
  std::vector<vtkIdType> triangles = mesh.Triangles;
  std::swap(triangles[4], triangles[5]); // the big one's face 0 1 3 turned
  const Components::Report r = Repair(mesh, triangles, nullptr, "two tetrahedra on one edge");
  Expect(r.Edges.NonManifold == 1 && r.Inconsistent == 1 && r.Repaired == 1 &&
      r.ToFlip == std::vector<vtkIdType>{ 1 } && r.Inward == 0,
    "two tetrahedra on one edge: the big one repaired, the inward one untouched");
}

void TestSoup()
{
  Mesh welded;
  AddTriangles(welded, SlicemapTest::MakeSphere(1.0, 16));
  Mesh soup; // each triangle its own three points
  for (vtkIdType id : welded.Triangles)
  {
    soup.Triangles.push_back(soup.Points->InsertNextPoint(welded.Points->GetPoint(id)));
  }
  std::vector<vtkIdType> triangles = soup.Triangles, flipped;
  FlipAtRandom(triangles, 0, NumberOfTriangles(soup), 0.3, 11, flipped);
  const Components::Report unwelded = Components::Analyze(soup.Points, triangles, nullptr);
  Expect(unwelded.Components == NumberOfTriangles(soup) && unwelded.Inconsistent == 0,
    "a soup, unwelded: every triangle its own consistent component");
  const std::vector<vtkIdType> canonical = Components::WeldedIds(soup.Points);
  const Components::Report r = Repair(soup, triangles, &canonical, "a soup, welded");
  Expect(r.Components == 1 && r.Inconsistent == 1 && r.Repaired == 1 && r.ToFlip == flipped,
    "a soup, 30% flipped, welded: repaired");
}
}

int TestSlicemapOrientationRepair(int, char*[])
{
  TestClosed("sphere", SlicemapTest::MakeSphere(1.0, 24));
  TestClosed("torus", SlicemapTest::RandomlyPlaced(SlicemapTest::MakeTorus(1.0, 0.4, 24), 3));
  TestTwoComponents();
  TestStrips();
  TestNonManifold();
  TestSoup();
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
