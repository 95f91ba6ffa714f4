// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapOccupancyAllocation.h"

#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <utility>

vtkSlicemapOccupancyAllocation::vtkSlicemapOccupancyAllocation(vtkImageData* output)
{
  auto* kept = vtkUnsignedCharArray::SafeDownCast(output->GetPointData()->GetArray("Occupancy"));
  if (kept && kept->GetReferenceCount() == 1)
  {
    this->Array = kept;
  }
  vtkDataArray* labels = output->GetPointData()->GetArray("Labels");
  if (labels && labels->GetReferenceCount() == 1)
  {
    this->Labels = labels;
  }
}

vtkSlicemapOccupancyAllocation::~vtkSlicemapOccupancyAllocation()
{
  this->Finish();
}

void vtkSlicemapOccupancyAllocation::Start(vtkIdType count)
{
  if (this->Array && this->Array->GetSize() == count)
  {
    this->Array->SetNumberOfValues(count);
    this->Array->Modified();
    return;
  }
  this->Array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  this->Array->SetName("Occupancy");
  this->Array->SetNumberOfValues(count);
  unsigned char* bytes = this->Array->GetPointer(0);
  // 4096: the smallest page size of the platforms VTK runs on
  this->PageToucher = std::thread(
    [bytes, count]()
    {
      for (vtkIdType i = 0; i < count; i += 4096)
      {
        bytes[i] = 0;
      }
    });
}

vtkSmartPointer<vtkDataArray> vtkSlicemapOccupancyAllocation::TakeLabels()
{
  return std::move(this->Labels);
}

vtkUnsignedCharArray* vtkSlicemapOccupancyAllocation::Finish()
{
  if (this->PageToucher.joinable())
  {
    this->PageToucher.join();
  }
  return this->Array;
}
