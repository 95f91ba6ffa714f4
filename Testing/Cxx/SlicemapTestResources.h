// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Resident memory for the resource tests (header only): what a process holds
// once freed heap is given back.
#ifndef SlicemapTestResources_h
#define SlicemapTestResources_h

#include <malloc.h>
#include <unistd.h>

#include <fstream>

namespace SlicemapTest
{
#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer's quarantine holds freed memory (up to 256 MiB): resident
// memory is not checked there; LeakSanitizer checks for leaks instead.
constexpr bool CheckResident = false;
#else
constexpr bool CheckResident = true;
#endif

/// Resident memory in MiB, after malloc_trim (freed heap given back: what stays is in use).
inline double ResidentMiB()
{
  malloc_trim(0);
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}
}

#endif
