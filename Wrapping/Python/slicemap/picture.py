"""Render an occupancy volume to a PNG (offscreen; EGL when there is no display)."""
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D, vtkPolyDataNormals
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkPolyDataMapper,
    vtkRenderer,
    vtkWindowToImageFilter,
)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401


def offscreen_window(width, height):
    """A hidden render window: X (or Xvfb) when $DISPLAY opens, else surfaceless EGL.

    Raises RuntimeError naming what is missing when no OpenGL context can be had.
    """
    from .vtkRenderingSlicemap import vtkSlicemapOffscreenWindow

    window = vtkSlicemapOffscreenWindow.NewRenderWindow()
    if window is None:
        raise RuntimeError("no OpenGL context: no usable X display and no EGL display")
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    return window


def render_volume(image, path, size=(800, 600), azimuth=30.0, elevation=25.0):
    """Contour the "Occupancy" scalars at 0.5 and write a shaded picture to `path`.

    An adaptive grid (a vtkStructuredGrid, whose columns end at the surface so
    that a contour would stay open) is drawn as its occupied voxel centers."""
    actor = vtkActor()
    mapper = vtkPolyDataMapper()
    mapper.ScalarVisibilityOff()
    if image.IsA("vtkImageData"):
        contour = vtkFlyingEdges3D()
        contour.SetInputData(image)
        contour.SetInputArrayToProcess(0, 0, 0, 0, "Occupancy")
        contour.SetValue(0, 0.5)
        normals = vtkPolyDataNormals()
        normals.SetInputConnection(contour.GetOutputPort())
        normals.SetFeatureAngle(60.0)
        mapper.SetInputConnection(normals.GetOutputPort())
    else:
        from vtkmodules.vtkFiltersCore import vtkThresholdPoints

        occupied = vtkThresholdPoints()
        occupied.SetInputData(image)
        occupied.SetInputArrayToProcess(0, 0, 0, 0, "Occupancy")
        occupied.ThresholdByUpper(0.5)
        mapper.SetInputConnection(occupied.GetOutputPort())
        actor.GetProperty().SetRepresentationToPoints()
        actor.GetProperty().SetPointSize(3)
        actor.GetProperty().RenderPointsAsSpheresOn()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.86, 0.62, 0.32)
    actor.GetProperty().SetSpecular(0.3)
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0.12, 0.14, 0.18)
    renderer.SetBackground2(0.32, 0.36, 0.42)
    renderer.GradientBackgroundOn()
    window = offscreen_window(*size)
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    camera = renderer.GetActiveCamera()
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    renderer.ResetCamera()
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    window.Finalize()
