// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapVoxelizer.h"

#include "vtkObjectFactory.h"
#include "vtkSlicemapGPUBackend.h"

vtkStandardNewMacro(vtkSlicemapVoxelizer);

vtkSlicemapVoxelizer::vtkSlicemapVoxelizer()
  : GPUBackend(vtkSmartPointer<vtkSlicemapGPUBackend>::New())
{
  this->SetSlicemapBackend(this->GPUBackend);
}

vtkSlicemapVoxelizer::~vtkSlicemapVoxelizer() = default;

vtkSlicemapGPUBackend* vtkSlicemapVoxelizer::GetGPUBackend()
{
  return this->GPUBackend;
}

void vtkSlicemapVoxelizer::SetRenderWindow(vtkRenderWindow* window)
{
  this->GPUBackend->SetRenderWindow(window);
}

vtkRenderWindow* vtkSlicemapVoxelizer::GetRenderWindow()
{
  return this->GPUBackend->GetRenderWindow();
}

vtkSlicemapGPUVoxelizer* vtkSlicemapVoxelizer::GetGPUVoxelizer()
{
  return this->GPUBackend->GetGPUVoxelizer();
}

void vtkSlicemapVoxelizer::ReleaseGraphicsResources()
{
  this->GPUBackend->ReleaseGraphicsResources();
}

void vtkSlicemapVoxelizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GPUBackend:\n";
  this->GPUBackend->PrintSelf(os, indent.GetNextIndent());
}
