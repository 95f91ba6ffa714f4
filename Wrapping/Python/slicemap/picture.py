"""Render an occupancy volume to a PNG (offscreen; EGL when there is no display)."""
import ctypes
import ctypes.util
import os

from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D, vtkPolyDataNormals
from vtkmodules.vtkImagingCore import vtkImageConstantPad
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkPolyDataMapper,
    vtkRenderer,
    vtkRenderWindow,
    vtkWindowToImageFilter,
)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401


class PictureError(RuntimeError):
    """The picture could not be rendered or written."""


def has_usable_display():
    """True when $DISPLAY names an X server that accepts a connection (VTK's X
    window aborts the process when it does not)."""
    if not os.environ.get("DISPLAY"):
        return False
    name = ctypes.util.find_library("X11")
    if not name:
        return False
    xlib = ctypes.CDLL(name)
    xlib.XOpenDisplay.restype = ctypes.c_void_p
    xlib.XOpenDisplay.argtypes = [ctypes.c_char_p]
    xlib.XCloseDisplay.argtypes = [ctypes.c_void_p]
    display = xlib.XOpenDisplay(None)
    if not display:
        return False
    xlib.XCloseDisplay(display)
    return True


def offscreen_window(width, height):
    """A hidden render window: X (or Xvfb) when $DISPLAY opens, else surfaceless EGL."""
    if has_usable_display():
        window = vtkRenderWindow()
    else:
        from .vtkRenderingSlicemap import vtkSlicemapEGLRenderWindow

        window = vtkSlicemapEGLRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    return window


def render_volume(image, path, size=(800, 600), azimuth=30.0, elevation=25.0):
    """Contour the "Occupancy" scalars at 0.5 and write a shaded picture to `path`.

    Raises PictureError when no GL context can be had or writing fails.
    """
    from .scenes import ErrorCollector

    # One empty voxel around: flat (single-slice) volumes contour too, and
    # shapes touching the border are closed.
    pad = vtkImageConstantPad()
    pad.SetInputData(image)
    extent = image.GetExtent()
    pad.SetOutputWholeExtent(extent[0] - 1, extent[1] + 1, extent[2] - 1, extent[3] + 1,
                             extent[4] - 1, extent[5] + 1)
    pad.SetConstant(0)
    contour = vtkFlyingEdges3D()
    contour.SetInputConnection(pad.GetOutputPort())
    failures = ErrorCollector(contour)
    contour.SetInputArrayToProcess(0, 0, 0, 0, "Occupancy")
    contour.SetValue(0, 0.5)
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(contour.GetOutputPort())
    normals.SetFeatureAngle(60.0)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(normals.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.86, 0.62, 0.32)
    actor.GetProperty().SetSpecular(0.3)
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0.12, 0.14, 0.18)
    renderer.SetBackground2(0.32, 0.36, 0.42)
    renderer.GradientBackgroundOn()
    window = offscreen_window(*size)
    if hasattr(window, "GetLastError"):  # the EGL window: fail clearly, not in Render()
        window.Initialize()
        if not window.IsInitialized():
            raise PictureError(f"no OpenGL context to render it: {window.GetLastError()}")
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    camera = renderer.GetActiveCamera()
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    renderer.ResetCamera()
    window.Render()
    if failures.messages:
        raise PictureError("contouring the volume failed: " + failures.messages[0])
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    errors = ErrorCollector(writer)
    writer.Write()
    window.Finalize()
    if errors.messages or writer.GetErrorCode():
        raise PictureError("writing failed: " + (errors.messages[0] if errors.messages
                                                 else "write error"))
