// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapTileSink.h"

vtkSlicemapTileSink::~vtkSlicemapTileSink() = default;

bool vtkSlicemapTileSink::AcceptsLabels() const
{
  return false;
}

bool vtkSlicemapTileSink::AddLabels(const int[6], vtkDataArray*, std::string& error)
{
  error = "this sink takes packed tiles, not labels";
  return false;
}

const char* vtkSlicemapTileSink::ValuesName() const
{
  return nullptr;
}

bool vtkSlicemapTileSink::AddValues(const int[6], vtkDataArray*, double, std::string& error)
{
  error = "this sink takes packed tiles, not values";
  return false;
}
