// vtkSlicemapTransmittanceImpl.glsl: put by vtkSlicemapTransmittancePass in
// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// place of VTK's Light::Impl tag (kept below, for VTK's light code). In place
// of the Slicemap::Impl tag the pass sets, for each switched-on light i with
// a slicemap j, float smT<i> = smLight<j>(vertexVC); VTK's light code then
// multiplies lightColor<i> by it.
//VTK::Slicemap::Impl
//VTK::Light::Impl
