/**
 * @class   vtkSlicemapOffscreenWindow
 * @brief   Makes a hidden render window wherever an OpenGL context can be had.
 *
 * With a display that opens, VTK's own offscreen window (GLX under X or
 * Xvfb); without one, a vtkSlicemapEGLRenderWindow. Filters that own their
 * window call this, so scripts run on servers without a screen.
 */
#ifndef vtkSlicemapOffscreenWindow_h
#define vtkSlicemapOffscreenWindow_h

#include "vtkRenderingSlicemapModule.h" // for export macro
#include "vtkSmartPointer.h"            // for return type

#include <string> // for std::string

class vtkRenderWindow;

class VTKRENDERINGSLICEMAP_EXPORT vtkSlicemapOffscreenWindow
{
public:
  /**
   * An initialized, hidden render window, or nullptr with `error` saying
   * what is missing.
   */
  static vtkSmartPointer<vtkRenderWindow> Create(std::string& error);

  /**
   * True when $DISPLAY names an X server that accepts a connection.
   */
  static bool HasUsableDisplay();
};

#endif
