# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Render an occupancy volume to a PNG (offscreen; EGL when there is no display)."""

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D, vtkPolyDataNormals, vtkThresholdPoints
from vtkmodules.vtkImagingCore import vtkImageConstantPad
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkPolyDataMapper,
    vtkRenderer,
    vtkWindowToImageFilter,
)


class PictureError(RuntimeError):
    """The picture could not be rendered or written."""


def offscreen_window(width, height):
    """A hidden render window: X (or Xvfb) when $DISPLAY opens, else surfaceless EGL.

    Raises PictureError naming what is missing when no OpenGL context can be had.
    """
    from .vtkRenderingSlicemapCore import vtkSlicemapOffscreenWindow

    window = vtkSlicemapOffscreenWindow.NewRenderWindow()
    if window is None:
        raise PictureError(
            "no OpenGL context: no usable X display ($DISPLAY) and no EGL "
            "display (install Mesa's libegl1 and libgl1-mesa-dri)"
        )
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    return window


def png_writer(window, path):
    """A PNG writer to `path` of what `window` shows (grabbed now); call Write()."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    return writer


def render_volume(image, path, size=(800, 600), azimuth=30.0, elevation=25.0):
    """Write a shaded picture of the "Occupancy" scalars to `path`.

    A vtkImageData is contoured at 0.5, with one empty voxel around it so that
    flat (single-slice) volumes and shapes touching the border close. An
    adaptive grid (a vtkStructuredGrid, whose columns end at the surface so a
    contour would stay open) is drawn as its occupied voxel centers.
    Raises PictureError when no GL context can be had or writing fails.
    """
    from .pipeline import update

    actor = vtkActor()
    mapper = vtkPolyDataMapper()
    mapper.ScalarVisibilityOff()
    if image.IsA("vtkImageData"):
        from vtkmodules.vtkCommonDataModel import vtkImageData

        occupancy = vtkImageData()  # the pad keeps only the active scalars (Labels, if any)
        occupancy.ShallowCopy(image)
        occupancy.GetPointData().SetActiveScalars("Occupancy")
        pad = vtkImageConstantPad()
        pad.SetInputData(occupancy)
        extent = image.GetExtent()
        pad.SetOutputWholeExtent(
            extent[0] - 1, extent[1] + 1, extent[2] - 1, extent[3] + 1, extent[4] - 1, extent[5] + 1
        )
        pad.SetConstant(0)
        source = vtkFlyingEdges3D()
        source.SetInputConnection(pad.GetOutputPort())
        source.SetInputArrayToProcess(0, 0, 0, 0, "Occupancy")
        source.SetValue(0, 0.5)
        normals = vtkPolyDataNormals()
        normals.SetInputConnection(source.GetOutputPort())
        normals.SetFeatureAngle(60.0)
        mapper.SetInputConnection(normals.GetOutputPort())
    else:
        source = vtkThresholdPoints()
        source.SetInputData(image)
        source.SetInputArrayToProcess(0, 0, 0, 0, "Occupancy")
        source.ThresholdByUpper(0.5)
        mapper.SetInputConnection(source.GetOutputPort())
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
    try:
        update(source, run=window.Render, error=PictureError, prefix="drawing the volume failed: ")
        writer = png_writer(window, path)
        update(
            writer,
            run=writer.Write,
            error=PictureError,
            prefix="writing failed: ",
            fallback="write error",
        )
    finally:
        window.Finalize()
