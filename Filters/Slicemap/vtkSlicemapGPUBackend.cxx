// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapGPUBackend.h"

#include "vtkCommand.h"
#include "vtkDataArrayRange.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapGPUVoxelizer.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapOffscreenWindow.h"
#include "vtkTimerLog.h"

#include <functional>
#include <limits>
#include <mutex>
#include <sstream>

vtkStandardNewMacro(vtkSlicemapGPUBackend);

namespace
{
// The process's renderer query and its one shared hidden window: the
// query's, kept for the first backend without a window, or the first such
// backend's, which a later query reads. Guarded by the GPU core's graphics lock.
struct RendererQuery
{
  bool Done = false;
  std::string Renderer;
  double Seconds = 0.0;
  vtkSmartPointer<vtkRenderWindow> Spare; // the query's window, until a backend takes it
  vtkWeakPointer<vtkRenderWindow> Shared; // the first hidden window a backend took or made
};

RendererQuery& TheQuery()
{
  static RendererQuery query; // destroyed at exit, with a window nobody took
  return query;
}

// The renderer string from VTK's capability report of `window` (made current there).
std::string RendererOf(vtkRenderWindow* window)
{
  std::istringstream report(window->ReportCapabilities());
  window->ReleaseCurrent(); // any thread may use it next
  for (std::string line; std::getline(report, line);)
  {
    const std::string::size_type colon = line.find(':');
    if (line.find("renderer string") != std::string::npos && colon != std::string::npos)
    {
      const std::string::size_type begin = line.find_first_not_of(" \t", colon + 1);
      return begin == std::string::npos ? "" : line.substr(begin);
    }
  }
  return "";
}

// The query, made once (the caller holds the graphics lock): on the shared
// window when a backend has one, else on a hidden window kept as the spare.
RendererQuery& QueryRenderer()
{
  RendererQuery& query = TheQuery();
  if (!query.Done)
  {
    const double start = vtkTimerLog::GetUniversalTime();
    if (!query.Shared)
    {
      std::string error; // "" is the answer when no context can be made
      query.Spare = vtkSlicemapOffscreenWindow::Create(error);
    }
    vtkRenderWindow* window = query.Shared ? query.Shared.Get() : query.Spare.Get();
    query.Renderer = window ? RendererOf(window) : "";
    query.Seconds = vtkTimerLog::GetUniversalTime() - start;
    query.Done = true;
  }
  return query;
}

int CoreMode(int mode)
{
  return mode == vtkSlicemapModes::SOLID
    ? vtkSlicemapGPUVoxelizer::SOLID
    : (mode == vtkSlicemapModes::CONSERVATIVE ? vtkSlicemapGPUVoxelizer::CONSERVATIVE
                                              : vtkSlicemapGPUVoxelizer::SURFACE);
}
}

const char* vtkSlicemapGPUBackend::GetRendererString()
{
  std::lock_guard<std::recursive_mutex> lock(vtkSlicemapGPUVoxelizer::GetGraphicsMutex());
  return QueryRenderer().Renderer.c_str();
}

double vtkSlicemapGPUBackend::GetRendererQuerySeconds()
{
  std::lock_guard<std::recursive_mutex> lock(vtkSlicemapGPUVoxelizer::GetGraphicsMutex());
  return QueryRenderer().Seconds;
}

bool vtkSlicemapGPUBackend::HasRendererQuery()
{
  std::lock_guard<std::recursive_mutex> lock(vtkSlicemapGPUVoxelizer::GetGraphicsMutex());
  return TheQuery().Done;
}

void vtkSlicemapGPUBackend::ReleaseRendererQueryWindow()
{
  std::lock_guard<std::recursive_mutex> lock(vtkSlicemapGPUVoxelizer::GetGraphicsMutex());
  TheQuery().Spare = nullptr;
}

vtkSlicemapGPUBackend::vtkSlicemapGPUBackend()
  : GPU(vtkSmartPointer<vtkSlicemapGPUVoxelizer>::New())
{
  // the core's progress per tile and pass becomes the run's
  this->GPU->AddObserver(vtkCommand::ProgressEvent, this, &vtkSlicemapGPUBackend::CoreProgress);
}

void vtkSlicemapGPUBackend::CoreProgress(vtkObject*, unsigned long, void* done)
{
  if (!this->ReportProgress(*static_cast<double*>(done)))
  {
    this->GPU->AbortExecuteOn();
  }
}

vtkSlicemapGPUBackend::~vtkSlicemapGPUBackend()
{
  std::lock_guard<std::recursive_mutex> lock(vtkSlicemapGPUVoxelizer::GetGraphicsMutex());
  this->ReleaseGraphicsResources();
  this->GPU->SetRenderWindow(nullptr);
  this->RenderWindow = nullptr;
  this->OwnedRenderWindow = nullptr; // an owned window is destroyed under the lock
}

void vtkSlicemapGPUBackend::SetRenderWindow(vtkRenderWindow* window)
{
  if (window == this->RenderWindow)
  {
    return;
  }
  std::lock_guard<std::recursive_mutex> lock(vtkSlicemapGPUVoxelizer::GetGraphicsMutex());
  this->ReleaseGraphicsResources();
  this->RenderWindow = window;
  this->OwnedRenderWindow = nullptr;
  this->OwnsRenderWindow = false;
  this->GPU->SetRenderWindow(window);
  this->Modified();
}

vtkRenderWindow* vtkSlicemapGPUBackend::GetRenderWindow()
{
  return this->RenderWindow;
}

vtkSlicemapGPUVoxelizer* vtkSlicemapGPUBackend::GetGPUVoxelizer()
{
  return this->GPU;
}

void vtkSlicemapGPUBackend::ReleaseGraphicsResources()
{
  if (this->RenderWindow)
  {
    this->GPU->ReleaseGraphicsResources(this->RenderWindow);
  }
}

bool vtkSlicemapGPUBackend::AcquireWindow()
{
  // the renderer query's window when no backend took it yet, else a new one
  RendererQuery& query = TheQuery();
  vtkSmartPointer<vtkRenderWindow> window = std::move(query.Spare);
  std::string error;
  if (!window)
  {
    window = vtkSlicemapOffscreenWindow::Create(error);
  }
  if (!window)
  {
    vtkErrorWithObjectMacro(this->GetMessenger(), "Cannot voxelize on the GPU: " << error);
    return false;
  }
  if (!query.Shared)
  {
    query.Shared = window; // a later renderer query reads this one
  }
  this->OwnedRenderWindow = window;
  this->RenderWindow = window;
  this->OwnsRenderWindow = true;
  this->GPU->SetRenderWindow(window);
  return true;
}

bool vtkSlicemapGPUBackend::PrepareGeometry(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid,
  std::vector<float>& columnPoints, std::vector<unsigned int>& indices)
{
  double windowSeconds = 0.0;
  if (!this->RenderWindow)
  {
    const double t0 = vtkTimerLog::GetUniversalTime();
    if (!this->AcquireWindow())
    {
      return false;
    }
    windowSeconds = vtkTimerLog::GetUniversalTime() - t0;
  }
  this->AddStage("context", windowSeconds, true);
  this->GPU->SetFillRule(this->FillRule); // used in solid mode only
  this->GPU->SetBoundaryWinding(this->GetBoundaryWinding(), grid.Axis);
  const vtkIdType numPoints = points->GetNumberOfPoints();
  if (numPoints > static_cast<vtkIdType>(std::numeric_limits<unsigned int>::max()))
  {
    vtkErrorWithObjectMacro(this->GetMessenger(),
      "The GPU voxelizer takes at most 2^32 - 1 points, the input has " << numPoints << ".");
    return false;
  }

  // Column space (vtkSlicemapGrid::ColumnCoordinate): u, v in pixels, z in
  // slices from the grid's corner, so precision does not depend on where the
  // grid sits, and a vertex compares with centers and faces as in double.
  const double t1 = vtkTimerLog::GetUniversalTime();
  const int axes[3] = { grid.AxisU(), grid.AxisV(), grid.Axis };
  columnPoints.resize(3 * numPoints);
  indices.assign(triangles.begin(), triangles.end());
  auto coords = vtk::DataArrayTupleRange<3>(points->GetData());
  vtkSMPTools::For(0, numPoints,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const auto p = coords[i];
        for (int c = 0; c < 3; ++c)
        {
          columnPoints[3 * i + c] = grid.ColumnCoordinate(axes[c], static_cast<double>(p[axes[c]]));
        }
      }
    });
  this->AddStage("transform", vtkTimerLog::GetUniversalTime() - t1);
  return true;
}

void vtkSlicemapGPUBackend::FinishGPUWork()
{
  if (this->OwnsRenderWindow && this->RenderWindow)
  {
    // leave no context current in this thread: the next run may come from another
    this->RenderWindow->ReleaseCurrent();
  }
  this->AddStage("context", this->GPU->GetContextSeconds(), true);
  this->AddStage("upload", this->GPU->GetUploadSeconds());
  this->AddStage("render", this->GPU->GetRenderSeconds());
  this->AddStage("readback", this->GPU->GetReadbackSeconds());
}

bool vtkSlicemapGPUBackend::RunGPU(vtkPoints* points, const std::vector<vtkIdType>& triangles,
  const vtkSlicemapGrid& grid, const std::function<bool(const GPUGeometry&)>& draw)
{
  // All GL work of the process is serialized (see vtkSlicemapGPUVoxelizer).
  std::lock_guard<std::recursive_mutex> lock(vtkSlicemapGPUVoxelizer::GetGraphicsMutex());
  std::vector<float> columnPoints;
  std::vector<unsigned int> indices;
  if (!this->PrepareGeometry(points, triangles, grid, columnPoints, indices))
  {
    return false;
  }
  const GPUGeometry geometry = { columnPoints.data(), points->GetNumberOfPoints(), indices.data(),
    static_cast<vtkIdType>(indices.size() / 3) };
  const bool ok = draw(geometry);
  this->FinishGPUWork();
  return ok;
}

bool vtkSlicemapGPUBackend::ComputeSlicemap(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  uint32_t* planes)
{
  // the block in column space: columns u, v and slices
  const int axes[3] = { grid.AxisU(), grid.AxisV(), grid.Axis };
  int window[6];
  for (int c = 0; c < 3; ++c)
  {
    window[2 * c] = extent[2 * axes[c]];
    window[2 * c + 1] = extent[2 * axes[c] + 1];
  }
  return this->RunGPU(points, triangles, grid,
    [&](const GPUGeometry& g)
    {
      return this->GPU->Voxelize(g.Points, g.NumberOfPoints, g.Triangles, g.NumberOfTriangles,
        grid.NU(), grid.NV(), grid.NS(), CoreMode(this->Mode), planes, window);
    });
}

bool vtkSlicemapGPUBackend::ComputeSlicemapTiles(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, vtkSlicemapTileSink* sink)
{
  return this->RunGPU(points, triangles, grid,
    [&](const GPUGeometry& g)
    {
      return this->GPU->VoxelizeTiles(g.Points, g.NumberOfPoints, g.Triangles, g.NumberOfTriangles,
        grid.NU(), grid.NV(), grid.NS(), CoreMode(this->Mode), sink);
    });
}

double vtkSlicemapGPUBackend::TileBytesHeld(const vtkSlicemapGrid& grid, vtkIdType maximumTileWords)
{
  return vtkSlicemapGPUVoxelizer::GetTileBytes(grid.NU(), grid.NV(), grid.NS(), maximumTileWords);
}

bool vtkSlicemapGPUBackend::ComputeAdaptiveSlicemap(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, bool computeRanges,
  double* nearDepths, double* farDepths, uint32_t* planes)
{
  const vtkIdType numColumns = static_cast<vtkIdType>(grid.NU()) * grid.NV();
  const double lower = grid.Bounds[2 * grid.Axis], spacing = grid.Spacing(grid.Axis);
  // ranges in column space (slices of the uniform grid from its lower face)
  std::vector<float> ranges(2 * numColumns);
  return this->RunGPU(points, triangles, grid,
    [&](const GPUGeometry& g)
    {
      if (computeRanges)
      {
        if (!this->GPU->ComputeColumnRanges(g.Points, g.NumberOfPoints, g.Triangles,
              g.NumberOfTriangles, grid.NU(), grid.NV(), ranges.data()))
        {
          return false;
        }
        this->AddStage("upload", this->GPU->GetUploadSeconds());
        this->AddStage("ranges", this->GPU->GetRenderSeconds() + this->GPU->GetReadbackSeconds());
        this->AddStage("context", this->GPU->GetContextSeconds(), true);
        const double inf = std::numeric_limits<double>::infinity();
        for (vtkIdType c = 0; c < numColumns; ++c)
        {
          const bool crossed = ranges[2 * c] <= ranges[2 * c + 1];
          nearDepths[c] = crossed ? lower + ranges[2 * c] * spacing : inf;
          farDepths[c] = crossed ? lower + ranges[2 * c + 1] * spacing : -inf;
        }
      }
      else
      {
        for (vtkIdType c = 0; c < numColumns; ++c)
        {
          ranges[2 * c] = static_cast<float>((nearDepths[c] - lower) / spacing);
          ranges[2 * c + 1] = static_cast<float>((farDepths[c] - lower) / spacing);
        }
      }
      return this->GPU->VoxelizeAdaptive(g.Points, g.NumberOfPoints, g.Triangles,
        g.NumberOfTriangles, grid.NU(), grid.NV(), grid.NS(),
        this->Mode == vtkSlicemapModes::SOLID ? vtkSlicemapGPUVoxelizer::SOLID
                                              : vtkSlicemapGPUVoxelizer::SURFACE,
        ranges.data(), planes);
    });
}

void vtkSlicemapGPUBackend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RenderWindow: " << this->RenderWindow.Get() << "\n";
  os << indent << "OwnsRenderWindow: " << this->OwnsRenderWindow << "\n";
  os << indent << "GPUVoxelizer:\n";
  this->GPU->PrintSelf(os, indent.GetNextIndent());
}
