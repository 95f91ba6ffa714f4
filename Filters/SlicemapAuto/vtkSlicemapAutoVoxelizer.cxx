#include "vtkSlicemapAutoVoxelizer.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapOffscreenWindow.h"
#include "vtkSlicemapVoxelizer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkSlicemapAutoVoxelizer);

namespace
{
struct RendererQuery
{
  std::string Renderer;
  double Seconds = 0.0;
};

std::atomic<bool> RendererQueried(false); // whether QueryRenderer() has run

// The renderer string of a hidden context, made once per process (a static
// local: thread-safe initialization) and parsed from VTK's capability report.
const RendererQuery& QueryRenderer()
{
  static const RendererQuery query = [] {
    RendererQuery result;
    const double start = vtkTimerLog::GetUniversalTime();
    std::string error;
    vtkSmartPointer<vtkRenderWindow> window = vtkSlicemapOffscreenWindow::Create(error);
    if (window)
    {
      std::istringstream report(window->ReportCapabilities());
      for (std::string line; std::getline(report, line);)
      {
        const std::string::size_type colon = line.find(':');
        if (line.find("renderer string") != std::string::npos && colon != std::string::npos)
        {
          const std::string::size_type begin = line.find_first_not_of(" \t", colon + 1);
          result.Renderer = begin == std::string::npos ? "" : line.substr(begin);
          break;
        }
      }
      window->Finalize();
    }
    result.Seconds = vtkTimerLog::GetUniversalTime() - start;
    RendererQueried = true;
    return result;
  }();
  return query;
}
}

vtkSlicemapAutoVoxelizer::vtkSlicemapAutoVoxelizer() = default;

vtkSlicemapAutoVoxelizer::~vtkSlicemapAutoVoxelizer() = default;

const char* vtkSlicemapAutoVoxelizer::GetBackendAsString()
{
  return this->Backend == GPU ? "GPU" : (this->Backend == EXACT ? "Exact" : "Auto");
}

const char* vtkSlicemapAutoVoxelizer::GetRendererString()
{
  return QueryRenderer().Renderer.c_str();
}

double vtkSlicemapAutoVoxelizer::GetRendererQuerySeconds()
{
  return QueryRenderer().Seconds;
}

bool vtkSlicemapAutoVoxelizer::IsSoftwareRenderer(const char* renderer)
{
  std::string name = renderer ? renderer : "";
  std::transform(name.begin(), name.end(), name.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name.empty() || name.find("llvmpipe") != std::string::npos ||
    name.find("softpipe") != std::string::npos || name.find("swrast") != std::string::npos;
}

int vtkSlicemapAutoVoxelizer::ChooseBackend(int backend)
{
  if (backend == GPU || backend == EXACT)
  {
    return backend;
  }
  return IsSoftwareRenderer(GetRendererString()) ? EXACT : GPU;
}

vtkSlicemapVoxelizerBase* vtkSlicemapAutoVoxelizer::GetLastVoxelizer()
{
  if (this->LastBackend == GPU)
  {
    return this->GPUVoxelizer;
  }
  return this->LastBackend == EXACT ? this->ExactVoxelizer.Get() : nullptr;
}

bool vtkSlicemapAutoVoxelizer::ComputeSlicemap(
  vtkPoints*, const std::vector<vtkIdType>&, const vtkSlicemapGrid&, const int[6], uint32_t*)
{
  vtkErrorMacro("ComputeSlicemap is the backends' (RequestData delegates to one).");
  return false;
}

bool vtkSlicemapAutoVoxelizer::ComputeAdaptiveSlicemap(vtkPoints*, const std::vector<vtkIdType>&,
  const vtkSlicemapGrid&, bool, double*, double*, uint32_t*)
{
  vtkErrorMacro("ComputeAdaptiveSlicemap is the backends' (RequestData delegates to one).");
  return false;
}

vtkSlicemapVoxelizerBase* vtkSlicemapAutoVoxelizer::ConfigureBackend(int backend)
{
  vtkSlicemapVoxelizerBase* filter = nullptr;
  if (backend == GPU)
  {
    if (!this->GPUVoxelizer)
    {
      this->GPUVoxelizer = vtkSmartPointer<vtkSlicemapVoxelizer>::New();
    }
    filter = this->GPUVoxelizer;
  }
  else
  {
    if (!this->ExactVoxelizer)
    {
      this->ExactVoxelizer = vtkSmartPointer<vtkSlicemapExactVoxelizer>::New();
    }
    this->ExactVoxelizer->SetUseSideOfTriangleMesh(this->UseSideOfTriangleMesh);
    this->ExactVoxelizer->SetUseConservativeFilter(this->UseConservativeFilter);
    filter = this->ExactVoxelizer;
  }
  if (!filter->HasObserver(vtkCommand::ProgressEvent))
  {
    filter->AddObserver(vtkCommand::ProgressEvent, this, &vtkSlicemapAutoVoxelizer::ForwardProgress);
    filter->AddObserver(vtkCommand::ErrorEvent, this, &vtkSlicemapAutoVoxelizer::ForwardMessage);
    filter->AddObserver(vtkCommand::WarningEvent, this, &vtkSlicemapAutoVoxelizer::ForwardMessage);
    // Its executive's "returned failure" repeats what this filter's own executive reports.
    filter->GetExecutive()->AddObserver(
      vtkCommand::ErrorEvent, this, &vtkSlicemapAutoVoxelizer::IgnoreMessage);
  }
  filter->SetDimensions(this->Dimensions);
  filter->SetLongestDimension(this->LongestDimension);
  filter->SetModelBounds(this->ModelBounds);
  filter->SetBoundsPadding(this->BoundsPadding);
  filter->SetMode(this->Mode);
  filter->SetFillRule(this->FillRule);
  filter->SetSlicingAxis(this->SlicingAxis);
  filter->SetGenerateOccupancy(this->GenerateOccupancy);
  filter->SetGeneratePackedSlicemap(this->GeneratePackedSlicemap);
  filter->SetFuseAxes(this->FuseAxes);
  filter->SetCheckClosed(this->CheckClosed);
  filter->SetGridType(this->GridType);
  filter->SetGenerateAdaptiveGrid(this->GenerateAdaptiveGrid);
  filter->SetColumnRanges(this->ColumnNear, this->ColumnFar);
  filter->SetTileSink(this->TileSink);
  return filter;
}

int vtkSlicemapAutoVoxelizer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  if (!input)
  {
    vtkErrorMacro("The input is not a vtkPolyData.");
    return 0;
  }
  const bool queried = this->Backend == AUTO && !RendererQueried;
  this->LastBackend = ChooseBackend(this->Backend);
  vtkSlicemapVoxelizerBase* backend = this->ConfigureBackend(this->LastBackend);
  const bool done = this->UpdateBackend(backend, input, outputVector);
  if (queried) // the process's one renderer query (a context made and dropped) was this update's
  {
    this->AddStage("renderer query", GetRendererQuerySeconds(), true);
  }
  return done ? 1 : 0;
}

bool vtkSlicemapAutoVoxelizer::UpdateBackend(
  vtkSlicemapVoxelizerBase* backend, vtkPolyData* input, vtkInformationVector* outputVector)
{
  // A shallow copy: the backend runs as a pipeline of its own, apart from this one's.
  vtkNew<vtkPolyData> scene;
  scene->ShallowCopy(input);
  backend->SetInputData(scene);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int updated = 0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    int extent[6];
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
    updated = backend->UpdateExtent(extent);
  }
  else
  {
    updated = backend->GetExecutive()->Update();
  }
  backend->SetInputData(nullptr); // hold no input between updates
  backend->SetTileSink(nullptr);  // the sink lives for one update (see SetTileSink)
  vtkImageData::GetData(outputVector, 0)->ShallowCopy(backend->GetOutput(0));
  vtkImageData::GetData(outputVector, 1)->ShallowCopy(backend->GetPackedOutput());
  if (vtkStructuredGrid* adaptive = vtkStructuredGrid::GetData(outputVector, 2))
  {
    adaptive->ShallowCopy(backend->GetAdaptiveOutput());
  }
  this->CopyStatistics(backend);
  return updated != 0;
}

void vtkSlicemapAutoVoxelizer::CopyStatistics(vtkSlicemapVoxelizerBase* backend)
{
  this->NumberOfOpenEdges = backend->GetNumberOfOpenEdges();
  this->NumberOfNonManifoldEdges = backend->GetNumberOfNonManifoldEdges();
  this->NumberOfComponents = backend->GetNumberOfComponents();
  this->NumberOfInconsistentComponents = backend->GetNumberOfInconsistentComponents();
  this->NumberOfInwardComponents = backend->GetNumberOfInwardComponents();
  this->NumberOfReversedComponents = backend->GetNumberOfReversedComponents();
  this->NumberOfTriangles = backend->GetNumberOfTriangles();
  this->NumberOfOccupiedVoxels = backend->GetNumberOfOccupiedVoxels();
  this->SolidVolume = backend->GetSolidVolume();
  this->ResolvedMode = backend->GetResolvedMode();
  backend->GetResolvedDimensions(this->ResolvedDimensions);
  backend->GetGridBounds(this->GridBounds);
  backend->GetComputedExtent(this->ComputedExtent);
  this->Stages.clear();
  this->ExcludedSeconds = 0.0;
  for (int i = 0; i < backend->GetNumberOfStages(); ++i)
  {
    this->Stages.emplace_back(backend->GetStageName(i), backend->GetStageSeconds(i));
  }
}

void vtkSlicemapAutoVoxelizer::ForwardProgress(vtkObject* caller, unsigned long, void*)
{
  auto* backend = static_cast<vtkSlicemapVoxelizerBase*>(caller);
  this->UpdateProgress(backend->GetProgress());
  if (this->AbortExecute) // perhaps set by an observer of the progress just reported
  {
    backend->AbortExecuteOn(); // the backend stops when this report returns
  }
}

void vtkSlicemapAutoVoxelizer::ForwardMessage(vtkObject*, unsigned long event, void* callData)
{
  // "ERROR: In file, line N\nvtkClass (0x...): message": keep the message
  std::string text = callData ? static_cast<const char*>(callData) : "";
  const std::string::size_type named = text.find("): ");
  if (named != std::string::npos)
  {
    text = text.substr(named + 3);
  }
  text.erase(text.find_last_not_of(" \t\n") + 1);
  if (event == vtkCommand::ErrorEvent)
  {
    vtkErrorMacro(<< text);
  }
  else
  {
    vtkWarningMacro(<< text);
  }
}

void vtkSlicemapAutoVoxelizer::IgnoreMessage(vtkObject*, unsigned long, void*) {}

void vtkSlicemapAutoVoxelizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Backend: " << this->GetBackendAsString() << "\n";
  os << indent << "LastBackend: "
     << (this->LastBackend == GPU ? "GPU" : (this->LastBackend == EXACT ? "Exact" : "(none)"))
     << "\n";
  os << indent << "UseSideOfTriangleMesh: " << this->UseSideOfTriangleMesh << "\n";
  os << indent << "UseConservativeFilter: " << this->UseConservativeFilter << "\n";
}
