// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapAutoVoxelizer.h"

#include "vtkObjectFactory.h"
#include "vtkSlicemapExactBackend.h"
#include "vtkSlicemapGPUBackend.h"

#include <algorithm>
#include <cctype>
#include <string>

vtkStandardNewMacro(vtkSlicemapAutoVoxelizer);

vtkSlicemapAutoVoxelizer::vtkSlicemapAutoVoxelizer()
  : GPUBackend(vtkSmartPointer<vtkSlicemapGPUBackend>::New())
  , ExactBackend(vtkSmartPointer<vtkSlicemapExactBackend>::New())
{
}

vtkSlicemapAutoVoxelizer::~vtkSlicemapAutoVoxelizer() = default;

const char* vtkSlicemapAutoVoxelizer::GetBackendAsString()
{
  return this->Backend == GPU ? "GPU" : (this->Backend == EXACT ? "Exact" : "Auto");
}

const char* vtkSlicemapAutoVoxelizer::GetRendererString()
{
  return vtkSlicemapGPUBackend::GetRendererString();
}

double vtkSlicemapAutoVoxelizer::GetRendererQuerySeconds()
{
  return vtkSlicemapGPUBackend::GetRendererQuerySeconds();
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
  if (IsSoftwareRenderer(GetRendererString()))
  {
    vtkSlicemapGPUBackend::ReleaseRendererQueryWindow(); // no GPU work to keep it for
    return EXACT;
  }
  return GPU;
}

vtkSlicemapGPUBackend* vtkSlicemapAutoVoxelizer::GetGPUBackend()
{
  return this->GPUBackend;
}

vtkSlicemapExactBackend* vtkSlicemapAutoVoxelizer::GetExactBackend()
{
  return this->ExactBackend;
}

vtkSlicemapForwardBooleanDefinitionMacro(
  vtkSlicemapAutoVoxelizer, ExactBackend, UseSideOfTriangleMesh);
vtkSlicemapForwardBooleanDefinitionMacro(
  vtkSlicemapAutoVoxelizer, ExactBackend, UseConservativeFilter);

vtkMTimeType vtkSlicemapAutoVoxelizer::GetMTime()
{
  return std::max(
    { this->Superclass::GetMTime(), this->GPUBackend->GetMTime(), this->ExactBackend->GetMTime() });
}

int vtkSlicemapAutoVoxelizer::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const bool queried = this->Backend == AUTO && !vtkSlicemapGPUBackend::HasRendererQuery();
  this->LastBackend = ChooseBackend(this->Backend);
  // the backend object of this update; not Modified(): the choice is no option
  if (this->LastBackend == GPU)
  {
    this->SlicemapBackend = this->GPUBackend;
  }
  else
  {
    this->SlicemapBackend = this->ExactBackend;
  }
  const int done = this->Superclass::RequestData(request, inputVector, outputVector);
  if (queried) // the process's one renderer query (a context made) was this update's
  {
    this->AddStage("renderer query", GetRendererQuerySeconds(), true);
  }
  return done;
}

void vtkSlicemapAutoVoxelizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Backend: " << this->GetBackendAsString() << "\n";
  os << indent << "LastBackend: "
     << (this->LastBackend == GPU ? "GPU" : (this->LastBackend == EXACT ? "Exact" : "(none)"))
     << "\n";
  os << indent << "GPUBackend:\n";
  this->GPUBackend->PrintSelf(os, indent.GetNextIndent());
  os << indent << "ExactBackend:\n";
  this->ExactBackend->PrintSelf(os, indent.GetNextIndent());
}
