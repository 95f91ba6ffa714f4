// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Shared by RenderingSlicemap's C++ tests: the hidden window they render
// into, its pixels, and the comparison of its image with the test's baseline.
#ifndef SlicemapRenderTestWindow_h
#define SlicemapRenderTestWindow_h

#include "vtkSmartPointer.h"

class vtkRenderWindow;
class vtkUnsignedCharArray;

namespace SlicemapRenderTest
{
/// A hidden render window of width x height pixels without multisampling
/// (image tests compare pixels), or nullptr after printing why there is none.
vtkSmartPointer<vtkRenderWindow> MakeWindow(int width, int height);

/// The window's image against the test's baseline (VTK's regression test,
/// threshold 0.05, -V and -T from argv): EXIT_SUCCESS or EXIT_FAILURE.
int CompareWithBaseline(int argc, char* argv[], vtkRenderWindow* window);

/// The window's RGB pixels (rows from the bottom), read without rendering again.
vtkSmartPointer<vtkUnsignedCharArray> Pixels(vtkRenderWindow* window);

/// The pixels where two RGB images of one size differ.
int CountDifferences(vtkUnsignedCharArray* a, vtkUnsignedCharArray* b);
}

#endif
