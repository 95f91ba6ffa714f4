// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicemapVoxelizerBase's solids of a label volume's parts (ComputeSolids):
// each label's triangles with their own points, one backend run over the
// block their bounds reach (ComputeLabel). Small parts run side by side, one
// a thread, on workers: filters with this one's settings and a backend of
// their own each (vtkSlicemapBackend::NewConcurrentBackend), whose messages
// this filter sends on, in label order, once the parts are done. Larger parts
// run one after another on this filter, their loops in parallel.
#include "vtkSlicemapVoxelizerBase.h"

#include "vtkCommand.h"
#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSlicemapBackend.h"
#include "vtkSlicemapBoundaryWinding.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapLabelOverlap.h"
#include "vtkSlicemapVolumeFraction.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace
{
using Base = vtkSlicemapVoxelizerBase;

// The triangles `group` of (points, triangles) with their own points only;
// `map` (all -1, one entry a point) is left so.
void Compact(vtkPoints* points, const std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>& group, std::vector<vtkIdType>& map,
  vtkSmartPointer<vtkPoints>& subPoints, std::vector<vtkIdType>& subTriangles)
{
  subPoints = vtkSmartPointer<vtkPoints>::New();
  subPoints->SetDataType(points->GetDataType());
  subTriangles.resize(3 * group.size());
  std::vector<vtkIdType> used;
  for (size_t g = 0; g < group.size(); ++g)
  {
    for (int c = 0; c < 3; ++c)
    {
      const vtkIdType id = triangles[3 * group[g] + c];
      if (map[id] < 0)
      {
        map[id] = static_cast<vtkIdType>(used.size());
        used.push_back(id);
      }
      subTriangles[3 * g + c] = map[id];
    }
  }
  subPoints->SetNumberOfPoints(static_cast<vtkIdType>(used.size()));
  for (size_t i = 0; i < used.size(); ++i)
  {
    double point[3]; // GetPoint(id) would return a buffer the threads share
    points->GetPoint(used[i], point);
    subPoints->SetPoint(static_cast<vtkIdType>(i), point);
    map[used[i]] = -1;
  }
}

// The voxels of `within` that the bounds of `points` reach, one voxel wider
// on each side (conservative mode's closed boxes, the GPU's dilation).
void BlockExtent(vtkPoints* points, const vtkSlicemapGrid& grid, const int within[6], int extent[6])
{
  double bounds[6];
  points->GetBounds(bounds);
  for (int a = 0; a < 3; ++a)
  {
    const double lo = std::floor((bounds[2 * a] - grid.Bounds[2 * a]) / grid.Spacing(a)) - 1;
    const double hi = std::floor((bounds[2 * a + 1] - grid.Bounds[2 * a]) / grid.Spacing(a)) + 1;
    extent[2 * a] = static_cast<int>(std::max<double>(lo, within[2 * a]));
    extent[2 * a + 1] = static_cast<int>(std::min<double>(hi, within[2 * a + 1]));
  }
}

bool EmptyExtent(const int extent[6])
{
  return extent[0] > extent[1] || extent[2] > extent[3] || extent[4] > extent[5];
}

// Parts run side by side, one a thread, when they are at most a thread's
// share of all the triangles, or this many: the loops inside a part then run
// serially (vtkSMPTools does not nest), which uses the threads better than
// loops in parallel do (1000 parts of 880 triangles ran 7% faster with TBB
// than serially; 10 parts of 100,000 side by side beat one solid of their
// union, docs/benchmark-labels.md). A larger part would keep one thread
// busy alone: it runs on its own, its loops in parallel.
constexpr size_t SMALL_PART_TRIANGLES = 50000;

// "vtkClass (0x...): ", as VTK's message macros begin the text of `object`'s messages.
std::string MessagePrefix(vtkObject* object)
{
  std::ostringstream prefix;
  prefix << object->GetClassName() << " (" << object << "): ";
  return prefix.str();
}
}

// The parts of ComputeSolids: each label's statistics kept, then added up in label order.
class vtkSlicemapVoxelizerBase::LabelParts
{
public:
  LabelParts(Base* filter, vtkPoints* points, const std::vector<vtkIdType>& triangles,
    const std::vector<std::vector<vtkIdType>>& groups, const vtkSlicemapGrid& grid,
    const int within[6], std::vector<vtkSlicemapLabelOverlap::Solid>& solids,
    std::vector<vtkSlicemapFractionPart>& parts)
    : Filter(filter)
    , Points(points)
    , Triangles(triangles)
    , Groups(groups)
    , Grid(grid)
    , Within(within)
    , Solids(solids)
    , Parts(parts)
    , Runs(groups.size())
  {
  }

  // Every label's solid; false (its error sent) when one fails or on abort.
  bool ComputeAll()
  {
    size_t total = 0;
    for (const std::vector<vtkIdType>& group : this->Groups)
    {
      total += group.size();
    }
    const size_t threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
    const size_t limit = std::max(SMALL_PART_TRIANGLES, total / threads);
    std::vector<size_t> small, large;
    for (size_t l = 0; l < this->Groups.size(); ++l)
    {
      // a label without triangles has no voxels
      if (!this->Groups[l].empty())
      {
        (this->Groups[l].size() <= limit ? small : large).push_back(l);
      }
    }
    vtkSmartPointer<vtkSlicemapBackend> probe; // whether the backend's runs go side by side
    probe.TakeReference(this->Filter->SlicemapBackend->NewConcurrentBackend());
    if (!probe || small.size() < 2)
    {
      large.insert(large.end(), small.begin(), small.end());
      std::sort(large.begin(), large.end());
      small.clear();
    }
    const bool ran = this->RunSideBySide(small) && this->RunInTurn(large);
    this->AddUp();
    return ran;
  }

private:
  // A worker's error or warning: VTK's text "<kind>: In <file>, line <n>\n<message>\n\n"
  // taken apart, the message beginning with this filter's prefix instead of the worker's.
  struct Message
  {
    unsigned long Event;
    std::string File;
    int Line = 0;
    std::string Text;
  };

  static constexpr vtkIdType Base::*Counted[] = { &Base::NumberOfOpenEdges,
    &Base::NumberOfNonManifoldEdges, &Base::NumberOfComponents,
    &Base::NumberOfInconsistentComponents, &Base::NumberOfRepairedComponents,
    &Base::NumberOfNonOrientableComponents, &Base::NumberOfFlippedTriangles,
    &Base::NumberOfInwardComponents, &Base::NumberOfReversedComponents,
    &Base::NumberOfBoundaryLoops, &Base::NumberOfWindingSamples };

  // What one label's run left in its filter's members (Ran: none for a label
  // without triangles or voxels).
  struct PartRun
  {
    bool Ran = false;
    std::array<vtkIdType, std::size(Counted)> Counts;
    bool Solid = false;
    bool Winding = false;
    double CapAreaFraction = -1.0;
    std::vector<Message> Messages; // a worker's, to send on
  };

  // A thread's filter for small parts, and the point map Compact needs.
  struct Worker
  {
    vtkSmartPointer<Base> Filter;
    std::vector<vtkIdType> Map;
    PartRun* Current = nullptr; // the run whose messages the worker's filter gives
    std::string Theirs, Ours;   // the messages' prefixes: the worker's, this filter's
    void Keep(vtkObject*, unsigned long event, void* text)
    {
      Message message{ event, "", 0, static_cast<const char*>(text) };
      const std::string all = message.Text;
      const size_t in = all.find(": In "), comma = all.find(", line ", in);
      const size_t newline = all.find('\n', comma);
      if (in != std::string::npos && comma != std::string::npos && newline != std::string::npos)
      {
        message.File = all.substr(in + 5, comma - in - 5);
        message.Line = std::atoi(all.c_str() + comma + 7);
        message.Text = all.substr(newline + 1, all.find_last_not_of('\n') - newline);
      }
      const size_t at = message.Text.find(this->Theirs);
      if (at != std::string::npos)
      {
        message.Text.replace(at, this->Theirs.size(), this->Ours);
      }
      this->Current->Messages.push_back(std::move(message));
    }
  };

  // Label l on `runner` (this filter or a worker's), its statistics kept in Runs[l].
  bool Compute(Base* runner, size_t l, std::vector<vtkIdType>& map)
  {
    vtkSmartPointer<vtkPoints> subPoints;
    std::vector<vtkIdType> subTriangles;
    Compact(this->Points, this->Triangles, this->Groups[l], map, subPoints, subTriangles);
    vtkSlicemapLabelOverlap::Solid& solid = this->Solids[l];
    BlockExtent(subPoints, this->Grid, this->Within, solid.Extent);
    if (EmptyExtent(solid.Extent))
    {
      return true;
    }
    for (vtkIdType Base::*member : Counted)
    {
      runner->*member = -1;
    }
    runner->CapAreaFraction = -1.0;
    if (!runner->ComputeLabel(subPoints, subTriangles, this->Grid, solid.Extent, solid.Planes) ||
      (!this->Parts.empty() && !runner->KeepFractionPart(subPoints, subTriangles, this->Parts[l])))
    {
      return false;
    }
    solid.Count = vtkSlicemapGrid::CountSetBits(
      solid.Planes.data(), static_cast<vtkIdType>(solid.Planes.size()));
    PartRun& run = this->Runs[l];
    run.Ran = true;
    std::transform(std::begin(Counted), std::end(Counted), run.Counts.begin(),
      [runner](vtkIdType Base::*member) { return runner->*member; });
    run.Solid = runner->ResolvedMode == SOLID;
    run.Winding = run.Solid && runner->ResolvedFillRule == WINDING;
    run.CapAreaFraction = runner->CapAreaFraction;
    return true;
  }

  // The small parts, one a thread, on workers; their messages sent on in label order.
  bool RunSideBySide(const std::vector<size_t>& small)
  {
    vtkSMPThreadLocal<Worker> workers;
    std::atomic<bool> failed(false);
    std::atomic<size_t> done(0);
    const std::thread::id main = std::this_thread::get_id();
    vtkSMPTools::For(0, static_cast<vtkIdType>(small.size()), 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        Worker& worker = workers.Local();
        if (!worker.Filter)
        {
          this->StartWorker(worker);
        }
        for (vtkIdType i = begin; i < end && !failed; ++i)
        {
          const size_t l = small[static_cast<size_t>(i)];
          worker.Current = &this->Runs[l];
          if (this->Filter->GetAbortExecute() || !this->Compute(worker.Filter, l, worker.Map))
          {
            failed = true;
          }
          ++done;
          if (std::this_thread::get_id() == main) // observers hear progress on this thread
          {
            this->Filter->UpdateProgress(0.1 + 0.7 * done / this->Groups.size());
          }
        }
      });
    for (Worker& worker : workers)
    {
      for (const auto& stage : worker.Filter->Stages)
      {
        this->Filter->AddStage(stage.first.c_str(), stage.second);
      }
    }
    for (size_t l : small)
    {
      for (const Message& message : this->Runs[l].Messages)
      {
        // as VTK's macros send them: to the filter's observers, else the output window
        if (message.Event == vtkCommand::ErrorEvent)
        {
          vtkOutputWindowDisplayErrorText(
            message.File.c_str(), message.Line, message.Text.c_str(), this->Filter);
        }
        else
        {
          vtkOutputWindowDisplayWarningText(
            message.File.c_str(), message.Line, message.Text.c_str(), this->Filter);
        }
      }
    }
    this->Done = done;
    return !failed;
  }

  // The larger parts one after another on this filter (its loops in parallel).
  bool RunInTurn(const std::vector<size_t>& large)
  {
    if (large.empty()) // (the map: a fresh array of a value a point, its pages faulted in)
    {
      return true;
    }
    std::vector<vtkIdType> map(static_cast<size_t>(this->Points->GetNumberOfPoints()), -1);
    for (size_t l : large)
    {
      this->Filter->ProgressStart = 0.1 + 0.7 * this->Done / this->Groups.size();
      this->Filter->ProgressSpan = 0.7 / this->Groups.size();
      ++this->Done;
      if (this->Filter->GetAbortExecute() || !this->Compute(this->Filter, l, map))
      {
        return false;
      }
    }
    return true;
  }

  // A filter with the settings ComputeLabel reads, a backend of its own, messages kept.
  void StartWorker(Worker& worker)
  {
    Base* filter = this->Filter;
    worker.Filter = vtkSmartPointer<Base>::New();
    Base* copy = worker.Filter;
    vtkSmartPointer<vtkSlicemapBackend> backend;
    backend.TakeReference(filter->SlicemapBackend->NewConcurrentBackend());
    copy->SlicemapBackend = backend;
    copy->Mode = filter->Mode;
    copy->FillRule = filter->FillRule;
    copy->CheckClosed = filter->CheckClosed;
    copy->FuseAxes = filter->FuseAxes;
    copy->GridType = filter->GridType;
    copy->GenerateVolumeFraction = filter->GenerateVolumeFraction;
    worker.Theirs = MessagePrefix(copy);
    worker.Ours = MessagePrefix(filter);
    worker.Map.assign(static_cast<size_t>(this->Points->GetNumberOfPoints()), -1);
    for (unsigned long event : { vtkCommand::ErrorEvent, vtkCommand::WarningEvent })
    {
      copy->AddObserver(event, &worker, &Worker::Keep);
    }
  }

  // The statistics of every label's run added up, as one run of the whole would give them.
  void AddUp()
  {
    std::array<vtkIdType, std::size(Counted)> totals;
    totals.fill(-1);
    bool solid = false, winding = false;
    for (const PartRun& run : this->Runs)
    {
      if (!run.Ran)
      {
        continue;
      }
      for (size_t m = 0; m < totals.size(); ++m)
      {
        if (run.Counts[m] >= 0)
        {
          totals[m] = std::max<vtkIdType>(totals[m], 0) + run.Counts[m];
        }
      }
      solid |= run.Solid;
      winding |= run.Winding;
      if (run.CapAreaFraction >= 0)
      {
        this->Filter->CapAreaFraction = run.CapAreaFraction;
      }
    }
    for (size_t m = 0; m < totals.size(); ++m)
    {
      this->Filter->*Counted[m] = totals[m];
    }
    Base* filter = this->Filter;
    filter->BoundaryWinding.reset();
    filter->ResolvedMode =
      filter->Mode == AUTO_MODE ? (solid ? SOLID : CONSERVATIVE) : filter->Mode;
    filter->ResolvedFillRule = winding ? WINDING : filter->FillRule;
  }

  Base* Filter;
  vtkPoints* Points;
  const std::vector<vtkIdType>& Triangles;
  const std::vector<std::vector<vtkIdType>>& Groups;
  const vtkSlicemapGrid& Grid;
  const int* Within;
  std::vector<vtkSlicemapLabelOverlap::Solid>& Solids;
  std::vector<vtkSlicemapFractionPart>& Parts;
  std::vector<PartRun> Runs;
  size_t Done = 0; // parts finished, for the progress
};

bool vtkSlicemapVoxelizerBase::ComputeSolids(vtkPoints* points,
  const std::vector<vtkIdType>& triangles, const std::vector<std::vector<vtkIdType>>& groups,
  const vtkSlicemapGrid& grid, const int extent[6],
  std::vector<vtkSlicemapLabelOverlap::Solid>& solids, std::vector<vtkSlicemapFractionPart>& parts)
{
  // OVERLAP_SMALLEST compares whole solids, so that pieces agree with the whole
  int whole[6];
  double origin[3], spacing[3];
  grid.GetImageGeometry(whole, origin, spacing);
  const int* within = this->OverlapPolicy == OVERLAP_SMALLEST ? whole : extent;
  // (`parts`: empty without fractions, else one a label)
  return LabelParts(this, points, triangles, groups, grid, within, solids, parts).ComputeAll();
}

bool vtkSlicemapVoxelizerBase::ComputeLabel(vtkSmartPointer<vtkPoints> points,
  std::vector<vtkIdType>& triangles, const vtkSlicemapGrid& grid, const int extent[6],
  std::vector<uint32_t>& planes)
{
  this->NumberOfTriangles = static_cast<vtkIdType>(triangles.size() / 3);
  this->ResolvedMode = this->Mode;
  this->ResolvedFillRule = this->FillRule;
  this->BoundaryWinding.reset();
  this->WeldedIds.clear();
  if (!this->ResolveMode(points, triangles, grid, extent))
  {
    return false;
  }
  const vtkSlicemapGrid block = grid.SubGrid(extent);
  planes.assign(static_cast<size_t>(block.NumberOfPlaneWords()), 0u);
  if (!this->RunBackend([&](vtkSlicemapBackend&)
        { return this->ComputeFusedSlicemap(points, triangles, grid, extent, planes.data()); }))
  {
    return false;
  }
  block.ClearPadding(planes.data());
  return true;
}
