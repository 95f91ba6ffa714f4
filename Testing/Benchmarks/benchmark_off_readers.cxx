// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Harness of benchmark_off_readers.py: read one .off file once with one reader and
// print one tab-separated line:
//   ok|fail <TAB> seconds <TAB> peak MiB added <TAB> points <TAB> cells <TAB> message
// READER is one of
//   slicemap       vtkSlicemapOFFReader (its error and warning text as the message)
//   cgal-soup      CGAL::IO::read_polygon_soup into Point_3 and std::vector<std::size_t>
//   cgal-soup-vtk  the same, then copied into a vtkPolyData (what a thin reader would do)
//   cgal-mesh      CGAL::IO::read_OFF into a CGAL::Surface_mesh
// CGAL's message is its return value, anything it printed on std::cerr with
// verbose(true), and any exception that escaped it.
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapOFFReader.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/OFF.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

struct Result
{
  bool Ok = false;
  long long Points = 0;
  long long Cells = 0;
  std::string Message;
};

// A field of /proc/self/status in MiB (VmRSS: now, VmHWM: the peak).
double StatusMiB(const std::string& key)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, key.size(), key) == 0)
    {
      return std::stod(line.substr(key.size() + 1)) / 1024.0;
    }
  }
  return 0.0;
}

std::string OneLine(std::string s)
{
  for (char& c : s)
  {
    c = (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  }
  while (!s.empty() && s.back() == ' ')
  {
    s.pop_back();
  }
  return s;
}

// Error and warning events: their text without VTK's "file, line / class (address): " prefix.
void AppendMessage(vtkObject*, unsigned long, void* clientData, void* callData)
{
  std::string& text = *static_cast<std::string*>(clientData);
  const std::string m = callData ? static_cast<const char*>(callData) : "";
  const size_t p = m.find("): ");
  text += (text.empty() ? "" : " / ") + (p == std::string::npos ? m : m.substr(p + 3));
}

Result ReadSlicemap(const char* file)
{
  Result r;
  vtkNew<vtkSlicemapOFFReader> reader;
  reader->SetFileName(file);
  vtkNew<vtkCallbackCommand> messages;
  messages->SetCallback(AppendMessage);
  messages->SetClientData(&r.Message);
  reader->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->AddObserver(vtkCommand::WarningEvent, messages);
  reader->Update();
  r.Ok = reader->GetErrorCode() == 0 && r.Message.find("Cannot read") == std::string::npos;
  r.Points = reader->GetOutput()->GetNumberOfPoints();
  r.Cells = reader->GetOutput()->GetNumberOfCells();
  return r;
}

// What a thin reader over CGAL would add: the soup copied into VTK's arrays.
vtkSmartPointer<vtkPolyData> ToPolyData(
  const std::vector<Point>& points, const std::vector<std::vector<std::size_t>>& polygons)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  double* x = vtkDoubleArray::FastDownCast(pts->GetData())->GetPointer(0);
  for (const Point& p : points)
  {
    *x++ = p.x();
    *x++ = p.y();
    *x++ = p.z();
  }
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(polygons.size() + 1));
  vtkIdType n = 0, c = 0;
  for (const auto& polygon : polygons)
  {
    offsets->SetValue(c++, n);
    n += static_cast<vtkIdType>(polygon.size());
  }
  offsets->SetValue(c, n);
  connectivity->SetNumberOfValues(n);
  vtkIdType* id = connectivity->GetPointer(0);
  for (const auto& polygon : polygons)
  {
    for (std::size_t i : polygon)
    {
      *id++ = static_cast<vtkIdType>(i);
    }
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(pts);
  mesh->SetPolys(cells);
  return mesh;
}

// The results stay alive until the peak memory is read.
std::vector<Point> SoupPoints;
std::vector<std::vector<std::size_t>> SoupPolygons;
vtkSmartPointer<vtkPolyData> SoupMesh;
CGAL::Surface_mesh<Point> Mesh;

Result ReadCGAL(const std::string& reader, const char* file)
{
  Result r;
  std::ostringstream cerrText;
  std::streambuf* const cerrBuffer = std::cerr.rdbuf(cerrText.rdbuf());
  try
  {
    if (reader == "cgal-mesh")
    {
      r.Ok = CGAL::IO::read_OFF(file, Mesh, CGAL::parameters::verbose(true));
      r.Points = static_cast<long long>(Mesh.number_of_vertices());
      r.Cells = static_cast<long long>(Mesh.number_of_faces());
    }
    else
    {
      r.Ok = CGAL::IO::read_polygon_soup(
        file, SoupPoints, SoupPolygons, CGAL::parameters::verbose(true));
      r.Points = static_cast<long long>(SoupPoints.size());
      r.Cells = static_cast<long long>(SoupPolygons.size());
      if (r.Ok && reader == "cgal-soup-vtk")
      {
        SoupMesh = ToPolyData(SoupPoints, SoupPolygons);
      }
    }
  }
  catch (const std::exception& e)
  {
    cerrText << " exception " << e.what();
  }
  std::cerr.rdbuf(cerrBuffer);
  const std::string printed = OneLine(cerrText.str());
  r.Message = std::string(r.Ok ? "returns true" : "returns false") +
    (printed.empty() ? "" : ";" + (printed[0] == ' ' ? printed : " prints: " + printed));
  return r;
}
}

int main(int argc, char* argv[])
{
  const std::string reader = argc == 3 ? argv[1] : "";
  if (reader != "slicemap" && reader != "cgal-soup" && reader != "cgal-soup-vtk" &&
    reader != "cgal-mesh")
  {
    std::cerr << "usage: benchmark_off_readers slicemap|cgal-soup|cgal-soup-vtk|cgal-mesh FILE\n";
    return 2;
  }
  const double before = StatusMiB("VmRSS");
  const auto start = std::chrono::steady_clock::now();
  const Result r = reader == "slicemap" ? ReadSlicemap(argv[2]) : ReadCGAL(reader, argv[2]);
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  std::printf("%s\t%.4f\t%.1f\t%lld\t%lld\t%s\n", r.Ok ? "ok" : "fail", seconds.count(),
    StatusMiB("VmHWM") - before, r.Points, r.Cells, OneLine(r.Message).c_str());
  return 0;
}
