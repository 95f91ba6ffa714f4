// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The voxelizer benchmark as one C++ program over the project's libraries, for
// machines without VTK or Python's VTK (scripts/device-bundle.sh carries it
// with its shared libraries; docs/benchmark-device.md has the results).
//
//   benchmark_device [--mesh bunny00.off] [--subdivisions 2] [--sizes 256 512 1024]
//                    [--modes solid surface conservative adaptive] [--repeat 3]
//
// It reads the mesh, Loop-subdivides it, then voxelizes it with
// vtkSlicemapVoxelizer in each mode at each size, --repeat times after one
// warm-up run (the GL context and shaders are made once, outside the timings),
// and prints a Markdown table of the median seconds of every stage the
// voxelizer reports, the GL vendor, renderer and version, and the EGL platform.
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPolyData.h"
#include "vtkSlicemapEGLRenderWindow.h"
#include "vtkSlicemapOFFReader.h"
#include "vtkSlicemapOffscreenWindow.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{
struct Options
{
  std::string Mesh;
  int Subdivisions = 2;
  std::vector<int> Sizes = { 256, 512, 1024 };
  std::vector<std::string> Modes = { "solid", "surface", "conservative", "adaptive" };
  int Repeat = 3;
};

const char* Usage = "usage: benchmark_device [--mesh FILE.off] [--subdivisions N] "
                    "[--sizes N...] [--modes solid|surface|conservative|adaptive...] "
                    "[--repeat N]\n";

// The bunny next to the program: <bundle>/bin/benchmark_device and <bundle>/share/.
std::string DefaultMesh(const char* argv0)
{
  std::string program = argv0;
  const std::size_t slash = program.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : program.substr(0, slash);
  return dir + "/../share/bunny00.off";
}

bool ParseOptions(int argc, char* argv[], Options& options)
{
  options.Mesh = DefaultMesh(argv[0]);
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto collect = [&](auto add)
    {
      bool any = false;
      while (i + 1 < argc && argv[i + 1][0] != '-')
      {
        add(argv[++i]);
        any = true;
      }
      return any;
    };
    if (arg == "--mesh" && i + 1 < argc)
    {
      options.Mesh = argv[++i];
    }
    else if (arg == "--subdivisions" && i + 1 < argc)
    {
      options.Subdivisions = std::atoi(argv[++i]);
    }
    else if (arg == "--repeat" && i + 1 < argc)
    {
      options.Repeat = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--sizes")
    {
      options.Sizes.clear();
      if (!collect([&](const char* s) { options.Sizes.push_back(std::atoi(s)); }))
      {
        return false;
      }
    }
    else if (arg == "--modes")
    {
      options.Modes.clear();
      if (!collect([&](const char* s) { options.Modes.emplace_back(s); }))
      {
        return false;
      }
    }
    else
    {
      return false;
    }
  }
  for (const std::string& mode : options.Modes)
  {
    if (mode != "solid" && mode != "surface" && mode != "conservative" && mode != "adaptive")
    {
      return false;
    }
  }
  return std::all_of(
    options.Sizes.begin(), options.Sizes.end(), [](int n) { return n >= 8 && n <= 4096; });
}

vtkSmartPointer<vtkPolyData> LoadMesh(const Options& options)
{
  vtkNew<vtkSlicemapOFFReader> reader;
  reader->SetFileName(options.Mesh.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPolys() == 0)
  {
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
  if (options.Subdivisions > 0)
  {
    vtkNew<vtkLoopSubdivisionFilter> loop;
    loop->SetInputData(mesh);
    loop->SetNumberOfSubdivisions(options.Subdivisions);
    loop->Update();
    mesh = loop->GetOutput();
  }
  return mesh;
}

// "vendor / renderer / version" of the context, from VTK's capability report.
std::string DescribeContext(vtkRenderWindow* window)
{
  std::map<std::string, std::string> fields;
  std::istringstream report(window->ReportCapabilities());
  std::string line;
  while (std::getline(report, line))
  {
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos)
    {
      const std::size_t value = line.find_first_not_of(' ', colon + 1);
      fields[line.substr(0, colon)] = value == std::string::npos ? "" : line.substr(value);
    }
  }
  std::string platform = "X (GLX)";
  if (auto* egl = vtkSlicemapEGLRenderWindow::SafeDownCast(window))
  {
    platform = std::string("EGL ") + egl->GetPlatform();
  }
  return "GL vendor: " + fields["OpenGL vendor string"] +
    "; renderer: " + fields["OpenGL renderer string"] +
    "; version: " + fields["OpenGL version string"] + "; context: " + platform;
}

void Configure(vtkSlicemapVoxelizer* voxelizer, const std::string& mode, int n)
{
  voxelizer->SetDimensions(n, n, n);
  voxelizer->SetGridTypeToUniform();
  if (mode == "surface")
  {
    voxelizer->SetModeToSurface();
  }
  else if (mode == "conservative")
  {
    voxelizer->SetModeToConservative();
  }
  else
  {
    voxelizer->SetModeToSolid();
    if (mode == "adaptive")
    {
      voxelizer->SetGridTypeToAdaptive();
    }
  }
  voxelizer->Modified();
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// One table row: every stage's median over the repeats, in the voxelizer's order.
bool RunRow(vtkSlicemapVoxelizer* voxelizer, const std::string& mode, int n, int repeat)
{
  Configure(voxelizer, mode, n);
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> stages;
  vtkIdType occupied = 0;
  for (int run = 0; run < repeat; ++run)
  {
    voxelizer->Modified();
    voxelizer->Update();
    if (voxelizer->GetNumberOfStages() == 0 || voxelizer->GetNumberOfOccupiedVoxels() <= 0)
    {
      std::cerr << "benchmark_device: the voxelizer failed (" << mode << ", " << n << "^3)\n";
      return false;
    }
    for (int i = 0; i < voxelizer->GetNumberOfStages(); ++i)
    {
      const std::string name = voxelizer->GetStageName(i);
      if (stages.find(name) == stages.end())
      {
        order.push_back(name);
      }
      stages[name].push_back(voxelizer->GetStageSeconds(i));
    }
    occupied = voxelizer->GetNumberOfOccupiedVoxels();
  }
  const std::vector<double>& total = stages["voxelize"];
  char cell[64];
  std::snprintf(cell, sizeof(cell), "%.3f (%.3f-%.3f)", Median(total),
    *std::min_element(total.begin(), total.end()), *std::max_element(total.begin(), total.end()));
  std::cout << "| " << mode << " | " << n << "^3 | " << cell << " | ";
  const char* separator = "";
  for (const std::string& name : order)
  {
    if (name != "voxelize")
    {
      std::snprintf(cell, sizeof(cell), "%s %.3f", name.c_str(), Median(stages[name]));
      std::cout << separator << cell;
      separator = " / ";
    }
  }
  std::cout << " | " << occupied << " |" << std::endl;
  return true;
}
}

int main(int argc, char* argv[])
{
  Options options;
  if (!ParseOptions(argc, argv, options))
  {
    std::cerr << Usage;
    return 2;
  }
  vtkSmartPointer<vtkPolyData> mesh = LoadMesh(options);
  if (!mesh)
  {
    std::cerr << "benchmark_device: cannot read the mesh " << options.Mesh << "\n";
    return 1;
  }
  std::string error;
  vtkSmartPointer<vtkRenderWindow> window = vtkSlicemapOffscreenWindow::Create(error);
  if (!window)
  {
    std::cerr << "benchmark_device: " << error << "\n";
    return 1;
  }
  vtkNew<vtkSlicemapVoxelizer> voxelizer;
  voxelizer->SetFillRuleToParity();
  voxelizer->SetRenderWindow(window);
  voxelizer->SetInputData(mesh);
  voxelizer->GenerateAdaptiveGridOff(); // a float point a voxel: 12 GiB at 1024^3
  Configure(voxelizer, "solid", 16);
  voxelizer->Update(); // warm-up: shaders and buffers
  double load[1] = { -1.0 };
  getloadavg(load, 1); // the machine's load: llvmpipe's figures move with it
  std::cout << "# Voxelizer benchmark (benchmark_device)\n\n"
            << DescribeContext(window) << "\n\n"
            << std::thread::hardware_concurrency() << " CPU cores, load average " << std::fixed
            << std::setprecision(1) << load[0] << " at the start\n\n"
            << "mesh: " << options.Mesh << ", Loop-subdivided " << options.Subdivisions
            << " times: " << mesh->GetNumberOfPolys() << " triangles; median of " << options.Repeat
            << " runs (min-max) of the 'voxelize' stage, seconds; the other "
            << "stages' medians as the voxelizer reports them (context creation excluded)\n\n"
            << "| mode | grid | voxelize s | stages s | occupied voxels |\n"
            << "|---|---|---:|---|---:|" << std::endl;
  for (int n : options.Sizes)
  {
    for (const std::string& mode : options.Modes)
    {
      if (!RunRow(voxelizer, mode, n, options.Repeat))
      {
        return 1;
      }
    }
  }
  return 0;
}
