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


# Label colours: a qualitative palette (ColorBrewer's Set1 and Dark2, the
# yellow left out: it vanishes in the highlights), label id modulo its size.
LABEL_COLORS = (
    (0.894, 0.102, 0.110),
    (0.216, 0.494, 0.722),
    (0.302, 0.686, 0.290),
    (0.596, 0.306, 0.639),
    (1.000, 0.498, 0.000),
    (0.651, 0.337, 0.157),
    (0.969, 0.506, 0.749),
    (0.106, 0.620, 0.467),
    (0.851, 0.373, 0.008),
    (0.459, 0.439, 0.702),
    (0.400, 0.651, 0.118),
    (0.600, 0.600, 0.600),
)


def label_lookup_table(largest):
    """Colours for labels 0 .. `largest` (LABEL_COLORS cycled; 0 unused)."""
    from vtkmodules.vtkCommonCore import vtkLookupTable

    table = vtkLookupTable()
    table.SetNumberOfTableValues(largest + 1)
    table.SetTableRange(0, largest)
    for label in range(largest + 1):
        table.SetTableValue(label, *LABEL_COLORS[label % len(LABEL_COLORS)], 1.0)
    return table


def _padded(image, name):
    """`image` with `name` as its only point array, one empty voxel around it
    so that flat (single-slice) volumes and shapes touching the border close."""
    from vtkmodules.vtkCommonDataModel import vtkImageData

    only = vtkImageData()  # the pad keeps only the active scalars
    only.ShallowCopy(image)
    only.GetPointData().SetActiveScalars(name)
    pad = vtkImageConstantPad()
    pad.SetInputData(only)
    extent = image.GetExtent()
    pad.SetOutputWholeExtent(
        extent[0] - 1, extent[1] + 1, extent[2] - 1, extent[3] + 1, extent[4] - 1, extent[5] + 1
    )
    pad.SetConstant(0)
    return pad


def _label_surfaces(image, pad, mapper):
    """The boundary of each label of "Labels" (vtkDiscreteFlyingEdges3D, from
    `pad`: _padded's), coloured by label into `mapper`; the contour filter."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkFiltersGeneral import vtkDiscreteFlyingEdges3D

    ids = numpy.unique(vtk_to_numpy(image.GetPointData().GetArray("Labels")))
    ids = ids[ids != 0]
    source = vtkDiscreteFlyingEdges3D()
    source.SetInputConnection(pad.GetOutputPort())
    source.SetInputArrayToProcess(0, 0, 0, 0, "Labels")
    source.ComputeScalarsOn()  # each surface point's label, for the colours
    for i, label in enumerate(ids):
        source.SetValue(i, float(label))
    largest = int(ids.max()) if ids.size else 0
    mapper.SetLookupTable(label_lookup_table(largest))
    mapper.SetScalarRange(0, largest)
    mapper.SetScalarModeToUsePointData()
    mapper.SetColorModeToMapScalars()  # (unsigned char labels are no colours)
    mapper.ScalarVisibilityOn()
    return source


def render_volume(image, path, size=(800, 600), azimuth=30.0, elevation=25.0):
    """Write a shaded picture of the "Occupancy" scalars to `path`.

    A vtkImageData is contoured at 0.5, with one empty voxel around it so that
    flat (single-slice) volumes and shapes touching the border close; one
    with "Labels" is drawn as each label's own boundary in its colour
    (LABEL_COLORS by id). An adaptive grid (a vtkStructuredGrid, whose columns
    end at the surface so a contour would stay open) is drawn as its occupied
    voxel centers. Raises PictureError when no GL context can be had or
    writing fails.
    """
    from .pipeline import update

    actor = vtkActor()
    mapper = vtkPolyDataMapper()
    mapper.ScalarVisibilityOff()
    if image.IsA("vtkImageData"):
        labels = image.GetPointData().GetArray("Labels") is not None
        # (kept here: a connection does not keep its producer alive)
        pad = _padded(image, "Labels" if labels else "Occupancy")
        if labels:
            source = _label_surfaces(image, pad, mapper)
        else:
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
