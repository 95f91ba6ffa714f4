// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer harness of vtkSlicemapOFFReader and its tokenizer (scripts/fuzz.sh
// builds and runs it): each input is written to a file in /dev/shm and read
// with CanReadFile() and the reader, the way a user's file is, so the whole
// path — file loading, NUL termination, header, counts, vertices, faces — is
// under AddressSanitizer and UndefinedBehaviorSanitizer. A refused file is
// fine (the reader reports an error); a crash, hang, overread, leak or huge
// allocation is a finding.
#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapOFFReader.h"

#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace
{
const std::string& InputPath()
{
  static const std::string path = "/dev/shm/slicemap-fuzz-off-" + std::to_string(getpid()) + ".off";
  return path;
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkObject::GlobalWarningDisplayOff(); // refusals are expected, in their thousands
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string& path = InputPath();
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file)
  {
    return 0;
  }
  const bool written = std::fwrite(data, 1, size, file) == size;
  if (std::fclose(file) != 0 || !written)
  {
    return 0;
  }
  vtkSlicemapOFFReader::CanReadFile(path.c_str());
  vtkNew<vtkSlicemapOFFReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  // Every face index the reader accepted must name one of its points.
  vtkPolyData* mesh = reader->GetOutput();
  const vtkIdType points = mesh->GetNumberOfPoints();
  for (vtkCellArray* cells : { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys() })
  {
    vtkDataArray* ids = cells ? cells->GetConnectivityArray() : nullptr;
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfTuples(); ++i)
    {
      const double id = ids->GetComponent(i, 0);
      if (id < 0 || id >= static_cast<double>(points))
      {
        std::fprintf(stderr, "fuzz_off_reader: face index %g of %lld points\n", id,
          static_cast<long long>(points));
        __builtin_trap();
      }
    }
  }
  return 0;
}
