// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapTileSink.h"

vtkSlicemapTileSink::~vtkSlicemapTileSink() = default;
