// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapExactVoxelizer.h"

#include "vtkObjectFactory.h"
#include "vtkSlicemapExactBackend.h"

vtkStandardNewMacro(vtkSlicemapExactVoxelizer);

vtkSlicemapExactVoxelizer::vtkSlicemapExactVoxelizer()
  : ExactBackend(vtkSmartPointer<vtkSlicemapExactBackend>::New())
{
  this->SetSlicemapBackend(this->ExactBackend);
}

vtkSlicemapExactVoxelizer::~vtkSlicemapExactVoxelizer() = default;

vtkSlicemapForwardBooleanDefinitionMacro(
  vtkSlicemapExactVoxelizer, ExactBackend, UseSideOfTriangleMesh);
vtkSlicemapForwardBooleanDefinitionMacro(
  vtkSlicemapExactVoxelizer, ExactBackend, UseConservativeFilter);

vtkIdType vtkSlicemapExactVoxelizer::GetNumberOfOddColumns()
{
  return this->ExactBackend->GetNumberOfOddColumns();
}

vtkSlicemapExactBackend* vtkSlicemapExactVoxelizer::GetExactBackend()
{
  return this->ExactBackend;
}

void vtkSlicemapExactVoxelizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ExactBackend:\n";
  this->ExactBackend->PrintSelf(os, indent.GetNextIndent());
}
