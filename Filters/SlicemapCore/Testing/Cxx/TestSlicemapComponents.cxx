// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapComponents on small hand-built meshes of tetrahedra: components
// by shared points, open, non-manifold and inconsistently oriented edges,
// inward components reversed when they lie in no other and kept as cavities
// when they do, degenerate triangles, and point welding by coordinates.
#include "SlicemapTestUtilities.h"

#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSlicemapComponents.h"

#include <cstdlib>
#include <set>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Expect;
namespace Components = vtkSlicemapComponents;

/**
 * A tetrahedron (0, 0, 0), (s, 0, 0), (0, s, 0), (0, 0, s) moved to `at`:
 * its 4 triangles facing out (or in), appended to `triangles`; with
 * `facePoints` each triangle has points of its own (12, equal in threes).
 */
void AddTetra(vtkPoints* points, std::vector<vtkIdType>& triangles, const double at[3], double s,
  bool inward, bool facePoints = false)
{
  const double corners[4][3] = { { at[0], at[1], at[2] }, { at[0] + s, at[1], at[2] },
    { at[0], at[1] + s, at[2] }, { at[0], at[1], at[2] + s } };
  const int faces[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
  vtkIdType ids[4];
  for (int c = 0; c < 4 && !facePoints; ++c)
  {
    ids[c] = points->InsertNextPoint(corners[c]);
  }
  for (const auto& face : faces)
  {
    vtkIdType t[3];
    for (int k = 0; k < 3; ++k)
    {
      t[k] = facePoints ? points->InsertNextPoint(corners[face[k]]) : ids[face[k]];
    }
    triangles.insert(triangles.end(), { t[0], inward ? t[2] : t[1], inward ? t[1] : t[2] });
  }
}

void ExpectReport(const Components::Report& r, vtkIdType components, vtkIdType inconsistent,
  vtkIdType inward, vtkIdType reversed, vtkIdType open, vtkIdType nonManifold,
  const std::string& what)
{
  Expect(r.Components == components, what + ": " + std::to_string(r.Components) + " components");
  Expect(
    r.Inconsistent == inconsistent, what + ": " + std::to_string(r.Inconsistent) + " inconsistent");
  Expect(r.Inward == inward, what + ": " + std::to_string(r.Inward) + " inward");
  Expect(r.Reversed == reversed, what + ": " + std::to_string(r.Reversed) + " reversed");
  Expect(r.Edges.Open == open, what + ": " + std::to_string(r.Edges.Open) + " open edges");
  Expect(r.Edges.NonManifold == nonManifold,
    what + ": " + std::to_string(r.Edges.NonManifold) + " non-manifold edges");
  Expect(static_cast<vtkIdType>(r.ToReverse.size()) == 4 * reversed,
    what + ": the reversed components' triangles listed");
}

const double Origin[3] = { 0, 0, 0 };

void TestOutward()
{
  vtkNew<vtkPoints> points;
  std::vector<vtkIdType> triangles;
  const double apart[3] = { 5, 0, 0 };
  AddTetra(points, triangles, Origin, 1, false);
  AddTetra(points, triangles, apart, 1, false);
  ExpectReport(
    Components::Analyze(points, triangles, nullptr), 2, 0, 0, 0, 0, 0, "two outward tetrahedra");
  triangles.insert(triangles.end(), { 0, 0, 1 }); // degenerate: in no component
  ExpectReport(Components::Analyze(points, triangles, nullptr), 2, 0, 0, 0, 0, 0,
    "two outward tetrahedra and a degenerate triangle");
}

void TestInwardReversed()
{
  vtkNew<vtkPoints> points;
  std::vector<vtkIdType> triangles;
  AddTetra(points, triangles, Origin, 1, true);
  const std::vector<vtkIdType> given = triangles;
  const Components::Report r = Components::Analyze(points, triangles, nullptr);
  ExpectReport(r, 1, 0, 1, 1, 0, 0, "an inward tetrahedron alone");
  Expect(r.ToReverse == std::vector<vtkIdType>({ 0, 1, 2, 3 }), "all four triangles to reverse");
  Components::Reverse(triangles, r);
  Expect(triangles[0] == given[0] && triangles[1] == given[2] && triangles[2] == given[1],
    "Reverse swaps a triangle's last two ids");
  ExpectReport(Components::Analyze(points, triangles, nullptr), 1, 0, 0, 0, 0, 0,
    "the inward tetrahedron reversed");
}

void TestCavity()
{
  vtkNew<vtkPoints> points;
  std::vector<vtkIdType> triangles;
  const double inside[3] = { 1, 1, 1 }, outside[3] = { 20, 0, 0 };
  AddTetra(points, triangles, Origin, 10, false);
  AddTetra(points, triangles, inside, 1, true);
  ExpectReport(Components::Analyze(points, triangles, nullptr), 2, 0, 1, 0, 0, 0,
    "an inward tetrahedron inside an outward one (a cavity)");
  AddTetra(points, triangles, outside, 1, true);
  const Components::Report r = Components::Analyze(points, triangles, nullptr);
  ExpectReport(r, 3, 0, 2, 1, 0, 0, "a cavity and an inward tetrahedron outside");
  Expect(
    r.ToReverse == std::vector<vtkIdType>({ 8, 9, 10, 11 }), "only the one outside is reversed");
}

void TestInconsistentAndOpen()
{
  vtkNew<vtkPoints> points;
  std::vector<vtkIdType> triangles;
  AddTetra(points, triangles, Origin, 1, false);
  std::swap(triangles[10], triangles[11]); // the slanted face turned in
  ExpectReport(Components::Analyze(points, triangles, nullptr), 1, 1, 0, 0, 0, 0,
    "a tetrahedron with one face turned");
  triangles.resize(9); // without that face
  ExpectReport(Components::Analyze(points, triangles, nullptr), 1, 0, 0, 0, 3, 0,
    "a tetrahedron without a face");
  const Components::EdgeCounts edges = Components::CountEdges(triangles, nullptr, 4);
  Expect(edges.Open == 3 && edges.NonManifold == 0, "CountEdges: 3 open edges");
}

void TestNonManifold()
{
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 5; ++i)
  {
    points->InsertNextPoint(i == 1, i == 2 || i == 3, i == 4 || i == 3 ? 1 : 0);
  }
  // three triangles on the edge 0-1: it is used three times (odd, so also
  // open), the six other edges once
  const std::vector<vtkIdType> fan = { 0, 1, 2, 1, 0, 3, 0, 1, 4 };
  const Components::EdgeCounts edges = Components::CountEdges(fan, nullptr, 5);
  Expect(edges.Open == 7 && edges.NonManifold == 1,
    "three triangles on one edge: " + std::to_string(edges.Open) + " open, " +
      std::to_string(edges.NonManifold) + " non-manifold");
  ExpectReport(
    Components::Analyze(points, fan, nullptr), 1, 0, 0, 0, 7, 1, "three triangles on one edge");
}

void TestWelding()
{
  vtkNew<vtkPoints> points;
  std::vector<vtkIdType> triangles;
  AddTetra(points, triangles, Origin, 1, true, true);
  const std::vector<vtkIdType> canonical = Components::WeldedIds(points);
  bool smallest = canonical.size() == 12;
  std::set<vtkIdType> distinct;
  for (vtkIdType i = 0; smallest && i < 12; ++i)
  {
    double p[3], q[3];
    points->GetPoint(i, p);
    points->GetPoint(canonical[i], q);
    smallest = canonical[i] <= i && p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
    for (vtkIdType j = 0; smallest && j < canonical[i]; ++j)
    {
      points->GetPoint(j, q);
      smallest = !(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]);
    }
    distinct.insert(canonical[i]);
  }
  Expect(smallest, "WeldedIds: each point's smallest equal id");
  Expect(distinct.size() == 4, "WeldedIds: 12 points at 4 places");
  ExpectReport(Components::Analyze(points, triangles, nullptr), 4, 0, 0, 0, 12, 0,
    "an inward tetrahedron of unshared points, unwelded");
  ExpectReport(Components::Analyze(points, triangles, &canonical), 1, 0, 1, 1, 0, 0,
    "an inward tetrahedron of unshared points, welded");
  const Components::EdgeCounts edges = Components::CountEdges(triangles, &canonical, 12);
  Expect(edges.Open == 0 && edges.NonManifold == 0, "CountEdges, welded: closed");
}
}

int TestSlicemapComponents(int, char*[])
{
  TestOutward();
  TestInwardReversed();
  TestCavity();
  TestInconsistentAndOpen();
  TestNonManifold();
  TestWelding();
  return SlicemapTest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
