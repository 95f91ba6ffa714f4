// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapOFFReader on a real file (CGAL's bunny00.off), on the variants of
// the format it reads (prefixed headers, counts on the header line, comments,
// CR line ends, a byte order mark, faces of one and two vertices), and on the
// bad-file battery: each malformed file gets an error naming its problem (and
// its line), an empty output, and no allocation beyond what the file can hold.
#include "SlicemapIOTestChecks.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapOFFReader.h"
#include "vtkTestErrorObserver.h"
#include "vtkTestUtilities.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
SlicemapIOTest::Checks Check;

struct Read
{
  std::string Error;
  std::string Warning;
  vtkIdType Points = 0, Verts = 0, Lines = 0, Polys = 0;
  double LastPoint[3] = { 0, 0, 0 };
};

// Take the reader's errors and warnings, and its executive's errors (VTK's test
// driver fails a test that prints an error).
void Observe(vtkSlicemapOFFReader* reader, vtkTest::ErrorObserver* observer)
{
  for (unsigned long event : { vtkCommand::ErrorEvent, vtkCommand::WarningEvent })
  {
    reader->AddObserver(event, observer);
  }
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
}

Read ReadFile(const std::string& path)
{
  vtkNew<vtkSlicemapOFFReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkTest::ErrorObserver> observer;
  Observe(reader, observer);
  reader->Update();
  Read r;
  r.Error = observer->GetErrorMessage();
  r.Warning = observer->GetWarningMessage();
  vtkPolyData* out = reader->GetOutput();
  r.Points = out->GetNumberOfPoints();
  r.Verts = out->GetNumberOfVerts();
  r.Lines = out->GetNumberOfLines();
  r.Polys = out->GetNumberOfPolys();
  if (r.Points > 0)
  {
    out->GetPoint(r.Points - 1, r.LastPoint);
  }
  return r;
}

std::string Write(const std::string& path, const std::string& contents)
{
  std::ofstream(path, std::ios::binary) << contents;
  return path;
}

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

void TestRealMesh(int argc, char* argv[])
{
  char* path = vtkTestUtilities::ExpandDataFileName(argc, argv, "meshes/bunny00.off");
  const Read r = ReadFile(path);
  Check(vtkSlicemapOFFReader::CanReadFile(path) == 1, "CanReadFile(bunny00.off)");
  delete[] path;
  Check(r.Error.empty() && r.Warning.empty(), "bunny00.off reads cleanly: " + r.Error);
  Check(r.Points == 37706 && r.Polys == 75408 && r.Lines == 0 && r.Verts == 0,
    "bunny00.off: 37706 points, 75408 triangles; got " + std::to_string(r.Points) + ", " +
      std::to_string(r.Polys));
}

void TestVariants(const std::string& tmp)
{
  struct Case
  {
    const char* Name;
    std::string Text;
    vtkIdType Points, Verts, Lines, Polys;
  };
  const std::string tri = "0 0 0\n1 0 0\n0 1 0.25\n";
  const Case cases[] = {
    { "plain", "OFF\n3 1 0\n" + tri + "3 0 1 2\n", 3, 0, 0, 1 },
    { "counts-on-header-line", "OFF 3 1 0\n" + tri + "3 0 1 2\n", 3, 0, 0, 1 },
    { "no-edge-count", "OFF\n3 1\n" + tri + "3 0 1 2\n", 3, 0, 0, 1 },
    { "comments-crlf",
      "# c\r\nOFF # k\r\n\r\n3 1 0 # n\r\n0 0 0\r\n1 0 0 # v\r\n0 1 0.25\r\n"
      "# f\r\n3 0 1 2\r\n",
      3, 0, 0, 1 },
    { "cr", "OFF\r3 1 0\r0 0 0\r1 0 0\r0 1 0.25\r3 0 1 2", 3, 0, 0, 1 },
    { "bom", "\xEF\xBB\xBFOFF\n3 1 0\n" + tri + "3 0 1 2\n", 3, 0, 0, 1 },
    { "coff-face-colour",
      "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 1 0\n0 1 0.25 7\n"
      "3 0 1 2 1 0 0\n",
      3, 0, 0, 1 },
    { "stcnoff",
      "STCNOFF\n3 1 0\n0 0 0 0 0 1 9 0.5 0.5\n1 0 0 0 0 1 9 0 0\n"
      "0 1 0.25 0 0 1 9 1 1\n3 0 1 2\n",
      3, 0, 0, 1 },
    { "cell-kinds", "OFF\n3 4 0\n" + tri + "1 0\n2 0 1\n3 0 1 2\n4 0 1 2 0\n", 3, 1, 1, 2 },
    { "points-only", "OFF\n3 0 0\n" + tri, 3, 0, 0, 0 },
    { "empty-mesh", "OFF\n0 0 0\n", 0, 0, 0, 0 },
  };
  for (const Case& c : cases)
  {
    const std::string path = Write(tmp + c.Name + ".off", c.Text);
    const Read r = ReadFile(path);
    const std::string what = std::string(c.Name) + ": ";
    Check(r.Error.empty() && r.Warning.empty(), what + "reads cleanly: " + r.Error + r.Warning);
    Check(r.Points == c.Points && r.Verts == c.Verts && r.Lines == c.Lines && r.Polys == c.Polys,
      what + "cell counts " + std::to_string(r.Points) + " " + std::to_string(r.Verts) + " " +
        std::to_string(r.Lines) + " " + std::to_string(r.Polys));
    Check(c.Points < 3 || r.LastPoint[2] == 0.25, what + "last point read");
    Check(vtkSlicemapOFFReader::CanReadFile(path.c_str()) == 1, what + "CanReadFile");
  }
  // non-finite coordinates are read: the voxelizer refuses them, naming them
  const Read nan =
    ReadFile(Write(tmp + "nan.off", "OFF\n3 1 0\n0 0 0\n1 0 0\nnan 1 inf\n3 0 1 2\n"));
  Check(nan.Error.empty() && std::isnan(nan.LastPoint[0]) && std::isinf(nan.LastPoint[2]),
    "nan and inf coordinates read as such: " + nan.Error);
  // data after the last face: read, with a warning naming the line
  const Read extra = ReadFile(Write(tmp + "extra.off", "OFF\n3 1 0\n" + tri + "3 0 1 2\nextra\n"));
  Check(extra.Error.empty() && extra.Polys == 1 &&
      Contains(extra.Warning, "ignoring data after the last face, from line 7"),
    "trailing data warns: '" + extra.Warning + "'");
}

// The bad-file battery: { name, contents, what the error must say }.
std::vector<std::array<std::string, 3>> BadFiles()
{
  const std::string tri = "0 0 0\n1 0 0\n0 1 0\n";
  return {
    { "empty", "", "file is empty" },
    { "comments-only", "# nothing\n\n", "no OFF header" },
    { "garbage", "this is not a mesh\n",
      "not an OFF file: expected a header keyword [ST][C][N]OFF, found 'this' at line 1" },
    { "binary-garbage", std::string("\x01\x02\xff\x00\x7f OFF", 10),
      "found '?????"
      "' at line 1" }, // (split: "??'" is a trigraph)
    { "header-typo", "OFFF\n3 1 0\n", "found 'OFFF'" },
    { "4off", "4OFF\n3 1 0\n", "homogeneous 4D coordinates, 4OFF) is not supported" },
    { "noff", "nOFF\n3\n3 1 0\n", "(n-dimensional nOFF) is not supported" },
    { "binary-off", std::string("OFF BINARY\n\0\0\0\3", 15),
      "binary OFF files are not supported (header 'OFF BINARY' at line 1)" },
    { "no-counts", "OFF\n", "file ends after the header keyword" },
    { "one-count", "OFF\n3\n", "header counts incomplete" },
    { "negative-count", "OFF\n-3 1 0\n", "negative vertex count -3 at line 2" },
    { "fractional-count", "OFF\n3.5 1 0\n",
      "token '3.5' where the header vertex count (an integer) was expected at line 2" },
    { "huge-count", "OFF\n99999999999999999999 1 0\n", "out of range in the header vertex count" },
    { "extra-count", "OFF\n3 1 0 5\n" + tri + "3 0 1 2\n",
      "unexpected token '5' after the header" },
    { "absurd-vertices", "OFF\n1000000000000 1 0\n0 0 0\n", "can possibly hold" },
    { "absurd-faces", "OFF\n3 2000000000 0\n" + tri + "3 0 1 2\n", "can possibly hold" },
    { "truncated-vertices", "OFF\n4 1 0\n" + tri + std::string(10, '\n'),
      "truncated vertex list: the header declares 4 vertices but the file ends after 3 "
      "vertices" },
    { "two-coordinates", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n",
      "vertex 1 has only 2 of its 3 coordinates at line 4" },
    { "bad-coordinate", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",
      "non-numeric token 'x' in coordinate y of vertex 1 at line 4" },
    { "overflow", "OFF\n3 1 0\n0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n",
      "number '1e999' out of range in coordinate x of vertex 1" },
    { "bad-extra", "OFF\n3 1 0\n0 0 0 q\n1 0 0\n0 1 0\n3 0 1 2\n",
      "non-numeric token 'q' in vertex 0" },
    { "noff-missing-normal", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0\n0 1 0 0 0 1\n3 0 1 2\n",
      "vertex 1 has 0 values after x y z, but a NOFF file needs at least 3" },
    { "truncated-faces", "OFF\n3 3 0\n" + tri + "3 0 1 2\n\n\n\n\n\n",
      "truncated face list: the header declares 3 faces but the file ends after 1 faces" },
    { "truncated-face", "OFF\n3 1 0\n" + tri + "3 0 1\n",
      "truncated face 0: it lists 2 of its 3 vertex indices at line 6" },
    { "zero-vertex-face", "OFF\n3 1 0\n" + tri + "0\n", "face 0 has an invalid vertex count 0" },
    { "huge-face", "OFF\n3 1 0\n" + tri + "1000000000 0 1 2\n", "lists 3 of its 1000000000" },
    { "bad-face-count", "OFF\n3 1 0\n" + tri + "three 0 1 2\n",
      "token 'three' where the vertex count of face 0 (an integer)" },
    { "index-out-of-range", "OFF\n3 1 0\n" + tri + "3 0 1 7\n",
      "face 0: vertex index 7 out of range [0, 2] at line 6" },
    { "negative-index", "OFF\n3 1 0\n" + tri + "3 0 -1 2\n", "vertex index -1 out of range" },
    { "fractional-index", "OFF\n3 1 0\n" + tri + "3 0 1.5 2\n",
      "token '1.5' where vertex index 1 of face 0 (an integer) was expected" },
    { "bad-face-colour", "OFF\n3 1 0\n" + tri + "3 0 1 2 red\n",
      "non-numeric token 'red' in the colour of face 0" },
  };
}

void TestBadFiles(const std::string& dir, const std::string& tmp)
{
  for (const auto& c : BadFiles())
  {
    const std::string path = Write(tmp + "bad-" + c[0] + ".off", c[1]);
    const Read r = ReadFile(path);
    Check(Contains(r.Error, "Cannot read OFF file '" + path + "': ") && Contains(r.Error, c[2]),
      c[0] + ": '" + r.Error + "' should say '" + c[2] + "'");
    Check(r.Points == 0 && r.Polys == 0, c[0] + ": the output is empty");
  }
  Check(Contains(ReadFile(tmp + "does-not-exist.off").Error, "file does not exist"),
    "a missing file is named");
  Check(Contains(ReadFile(dir).Error, "is a directory, not a file"), "a directory is named");
  Check(vtkSlicemapOFFReader::CanReadFile((tmp + "bad-garbage.off").c_str()) == 0 &&
      vtkSlicemapOFFReader::CanReadFile((tmp + "bad-binary-off.off").c_str()) == 0 &&
      vtkSlicemapOFFReader::CanReadFile((tmp + "does-not-exist.off").c_str()) == 0 &&
      vtkSlicemapOFFReader::CanReadFile(nullptr) == 0,
    "CanReadFile refuses garbage, binary OFF, missing files");
  vtkNew<vtkSlicemapOFFReader> unnamed;
  vtkNew<vtkTest::ErrorObserver> observer;
  Observe(unnamed, observer);
  unnamed->Update();
  Check(Contains(observer->GetErrorMessage(), "A FileName must be specified"), "no file name");
}
}

int TestSlicemapOFFReader(int argc, char* argv[])
{
  char* tempDir =
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary");
  const std::string dir = tempDir;
  const std::string tmp = dir + "/TestSlicemapOFFReader-";
  delete[] tempDir;
  TestRealMesh(argc, argv);
  TestVariants(tmp);
  TestBadFiles(dir, tmp);
  return Check.Report();
}
