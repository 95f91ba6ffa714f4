# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""What the pure-Python layer shares about the filters.

- The option names users type, mapped to the wrapped classes' own constants
  (``MODES``, ``FILLS``, ``GRIDS``, ``AXES``, ``ATTRIBUTE_REDUCTIONS``): one
  mapping for the command line, ``slicemap.simple`` and ``slicemap.pyvista``,
  with ``check_choice`` to check a name against one of them. The defaults
  are the filters' own (see vtkSlicemapVoxelizerBase): an option left unset
  is not set here.
- ``update``: run a pipeline with VTK's error messages collected instead of
  printed, and raise them as a typed exception. The C++ filters validate
  their settings and inputs; Python only turns their messages into errors.
- ``CapturedMessages``: the errors and warnings of readers that VTK's own
  readers make inside themselves (a .vtm's pieces), out of reach of ``update``.
- ``check_bounds``: bounds a user gave explicitly must have min < max on
  every axis (the filters read min >= max everywhere as "use the input's
  bounds", so only the caller knows that such bounds were a mistake).
- ``label_options`` / ``set_labels``: a label volume's source, array and
  overlap policy ("priority=3,1,2") checked, then set on a voxelizer.
- ``create_voxelizer``: the one place a backend name ("auto", "gpu",
  "exact") becomes a filter: a vtkSlicemapAutoVoxelizer with that Backend,
  the class ParaView's Voxelize wraps; "auto" picks gpu on a hardware OpenGL
  renderer and exact on a software one (``gl_renderer``, ``choose_backend``).
- ``set_fraction``: the exact volume fractions (``VolumeFraction``) on or off.
- ``set_attributes``: the surface attributes (array names, reduction, fill
  value) checked and set, for every entry point.
"""

import math
import numbers

from vtkmodules.vtkCommonCore import VTK_STRING

from . import vtkSlicemapVoxelizerBase as _Base

MODES = {
    "surface": _Base.SURFACE,
    "solid": _Base.SOLID,
    "conservative": _Base.CONSERVATIVE,
    "auto": _Base.AUTO_MODE,
}  # auto: from the mesh (see vtkSlicemapVoxelizerBase::ModeForMesh)
FILLS = {
    "parity": _Base.PARITY,
    "nonzero": _Base.NONZERO,
    "winding": _Base.WINDING,
}  # FillRule of solid mode
GRIDS = {"uniform": _Base.UNIFORM_GRID, "adaptive": _Base.ADAPTIVE_GRID}
LABELS = {
    "blocks": _Base.LABELS_BLOCKS,
    "array": _Base.LABELS_CELL_ARRAY,
    "component": _Base.LABELS_COMPONENTS,
}  # LabelSource
OVERLAPS = {
    "last": _Base.OVERLAP_LAST,
    "first": _Base.OVERLAP_FIRST,
    "smallest": _Base.OVERLAP_SMALLEST,
    "priority": _Base.OVERLAP_PRIORITY,
}  # OverlapPolicy; "priority=L1,L2,..." names the labels, highest first
AXES = {"x": 0, "y": 1, "z": 2}  # SlicingAxis
ATTRIBUTE_REDUCTIONS = {
    "mean": _Base.ATTRIBUTE_MEAN,
    "max": _Base.ATTRIBUTE_MAX,
    "min": _Base.ATTRIBUTE_MIN,
    "area": _Base.ATTRIBUTE_AREA,
}  # AttributeReduction of the surface attributes
BACKENDS = ("auto", "gpu", "exact")

_renderer = None  # (renderer string, seconds the query took), once per process


def check_choice(value, choices, name):
    """`value` (a name of `choices`, in any case) in lower case; ValueError
    naming `name` and the choices otherwise."""
    if not isinstance(value, str) or value.lower() not in choices:
        raise ValueError(
            f"{name} must be one of "
            + ", ".join(repr(c.capitalize() if len(c) > 1 else c.upper()) for c in choices)
            + f", not {value!r}"
        )
    return value.lower()


def gl_renderer():
    """The OpenGL renderer string of the headless context the GPU voxelizer gets
    (vtkSlicemapOffscreenWindow), and the seconds it took to make that context;
    "" when none can be made. Asked once per process, through
    vtkSlicemapAutoVoxelizer.GetRendererString (the query the C++ auto backend
    makes too), then cached."""
    global _renderer
    if _renderer is None:
        from vtkmodules.vtkCommonCore import vtkObject

        from . import vtkSlicemapAutoVoxelizer

        shown = vtkObject.GetGlobalWarningDisplay()
        vtkObject.GlobalWarningDisplayOff()  # no context is an answer here, not a problem
        try:
            renderer = vtkSlicemapAutoVoxelizer.GetRendererString()
        finally:
            vtkObject.SetGlobalWarningDisplay(shown)
        _renderer = (renderer, vtkSlicemapAutoVoxelizer.GetRendererQuerySeconds())
    return _renderer


def choose_backend(backend="auto"):
    """ "gpu" or "exact" for a BACKENDS name: "auto" is exact on a software
    renderer (Mesa's llvmpipe, softpipe, swrast) or without any OpenGL
    context, else gpu: vtkSlicemapAutoVoxelizer.ChooseBackend decides."""
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {', '.join(BACKENDS)}, not {backend!r}")
    if backend != "auto":
        return backend
    from . import vtkSlicemapAutoVoxelizer as Auto

    gl_renderer()  # the query, with VTK's messages of a failed context silenced
    return "gpu" if Auto.ChooseBackend(Auto.AUTO) == Auto.GPU else "exact"


def backend_of(voxelizer):
    """ "gpu" or "exact": which backend a voxelizer computes with (for a
    vtkSlicemapAutoVoxelizer, the one its next update uses)."""
    from . import vtkSlicemapAutoVoxelizer, vtkSlicemapExactBackend

    if isinstance(voxelizer, vtkSlicemapAutoVoxelizer):
        exact = voxelizer.GetResolvedBackend() == vtkSlicemapAutoVoxelizer.EXACT
        return "exact" if exact else "gpu"
    return "exact" if isinstance(voxelizer.GetSlicemapBackend(), vtkSlicemapExactBackend) else "gpu"


def create_voxelizer(backend="auto", dims=None, mode=None, fill=None, bounds=None):
    """A voxelizer of the backend asked for, not yet connected nor updated.

    Parameters
    ----------
    backend : {"auto", "gpu", "exact"}
        The Backend of the vtkSlicemapAutoVoxelizer returned: "gpu" its
        vtkSlicemapGPUBackend, "exact" its vtkSlicemapExactBackend (CGAL);
        "auto": gpu on a hardware OpenGL renderer, exact on a software one
        (llvmpipe, softpipe, swrast: there the exact backend is faster) or
        when no context can be made, decided at each update.
        ``backend_of`` tells which it chooses.
    dims : 3 ints, optional
        SetDimensions (default: the filter's, from LongestDimension).
    mode : a MODES key, optional
        Default: the filter's (auto).
    fill : a FILLS key, optional
        Default: the filter's (nonzero).
    bounds : 6 floats, optional
        SetModelBounds (check them with ``check_bounds`` first).

    Returns
    -------
    vtkSlicemapAutoVoxelizer

    Examples
    --------
    >>> from slicemap.pipeline import backend_of, create_voxelizer, gl_renderer
    >>> voxelizer = create_voxelizer("auto", dims=(16, 16, 16), mode="solid")
    >>> backend_of(voxelizer) == ("exact" if "llvmpipe" in gl_renderer()[0] else "gpu")
    True
    """
    from . import vtkSlicemapAutoVoxelizer as Auto

    choose_backend(backend)  # checks the name; "auto" asks the renderer now, quietly
    voxelizer = Auto()
    voxelizer.SetBackend({"auto": Auto.AUTO, "gpu": Auto.GPU, "exact": Auto.EXACT}[backend])
    return configure_voxelizer(voxelizer, dims, mode, fill, bounds)


def configure_voxelizer(voxelizer, dims=None, mode=None, fill=None, bounds=None):
    """Set what create_voxelizer sets on `voxelizer` (those given); returns it."""
    if dims is not None:
        voxelizer.SetDimensions(*dims)
    if mode is not None:
        voxelizer.SetMode(MODES[mode])
    if fill is not None:
        voxelizer.SetFillRule(FILLS[fill])
    if bounds is not None:
        voxelizer.SetModelBounds(*bounds)
    return voxelizer


FRACTION = "VolumeFraction"  # the voxelizers' array of volume fractions


def set_fraction(voxelizer, fraction=None, option="VolumeFraction"):
    """Turn the exact volume fractions (GenerateVolumeFraction: the float
    array ``VolumeFraction`` beside Occupancy, solid mode on closed meshes)
    on or off on `voxelizer` when `fraction` (a bool) is given; TypeError
    naming `option` otherwise. Returns it."""
    if fraction is not None:
        if not isinstance(fraction, (bool, int)) or fraction not in (0, 1):
            raise TypeError(f"{option} must be True or False, not {fraction!r}")
        voxelizer.SetGenerateVolumeFraction(bool(fraction))
    return voxelizer


def set_attributes(
    voxelizer,
    names=None,
    reduction=None,
    fill=None,
    options=("Attributes", "AttributeReduction", "AttributeFill"),
):
    """Set the surface attributes on `voxelizer`: `names` (a string or a list
    of strings: point or cell arrays of the input), `reduction` (an
    ATTRIBUTE_REDUCTIONS name) and `fill` (a number), those given; ValueError
    or TypeError naming the option (of `options`, the three's names)
    otherwise. Returns it."""
    names_option, reduction_option, fill_option = options
    if names is not None:
        names = [names] if isinstance(names, str) else list(names)
        if not names or not all(isinstance(n, str) and n for n in names):
            raise TypeError(f"{names_option} must name one or more arrays, not {names!r}")
        voxelizer.RemoveAllAttributeArrays()
        for name in names:
            voxelizer.AddAttributeArray(name)
    if reduction is not None:
        reduction = check_choice(reduction, ATTRIBUTE_REDUCTIONS, reduction_option)
        voxelizer.SetAttributeReduction(ATTRIBUTE_REDUCTIONS[reduction])
    if fill is not None:
        if isinstance(fill, bool) or not isinstance(fill, numbers.Real):
            raise TypeError(f"{fill_option} must be a number, not {fill!r}")
        voxelizer.SetAttributeFillValue(float(fill))
    return voxelizer


def distance_band(band, option="DistanceBand"):
    """`band` (a number of voxels > 0, or "all" / infinity for the whole
    grid) as the float SetDistanceBand takes; ValueError or TypeError naming
    `option` otherwise."""
    if isinstance(band, str) and band.strip().lower() == "all":
        return math.inf
    if isinstance(band, bool) or not isinstance(band, numbers.Real):
        raise TypeError(f"{option} must be a number of voxels or 'all', not {band!r}")
    if not band > 0:  # NaN too
        raise ValueError(f"{option} {band!r} must be > 0 voxels (or 'all': the whole grid)")
    return float(band)


def set_distance(voxelizer, distance=None, band=None, options=("SignedDistance", "DistanceBand")):
    """Ask `voxelizer` for the SignedDistance array (`distance` true) in a
    band of `band` voxels (see distance_band), those given; ValueError or
    TypeError naming the option (of `options`, the two's names) otherwise.
    Returns it."""
    distance_option, band_option = options
    if distance is not None:
        if not isinstance(distance, (bool, int)):
            raise TypeError(f"{distance_option} must be True or False, not {distance!r}")
        if distance and voxelizer.GetMode() in (_Base.SURFACE, _Base.CONSERVATIVE):
            raise ValueError(
                f"{distance_option}: a distance needs a sign, which only a solid gives: "
                "use mode solid (or auto on a closed mesh)"
            )
        if distance and voxelizer.GetGridType() == _Base.ADAPTIVE_GRID:
            raise ValueError(f"{distance_option}: the signed distance needs the uniform grid")
        voxelizer.SetGenerateSignedDistance(bool(distance))
    if band is not None:
        if not voxelizer.GetGenerateSignedDistance():
            raise ValueError(f"{band_option} is the signed distance's: it needs {distance_option}")
        voxelizer.SetDistanceBand(distance_band(band, band_option))
    return voxelizer


class ErrorCollector:
    """Collects the ErrorEvents of a VTK algorithm (and its executive) instead of
    printing them; `messages` holds their text without VTK's file/line prefix.
    `remove()` detaches the observers."""

    event = "ErrorEvent"

    def __init__(self, algorithm, executive=True):
        self.messages = []
        self._observed = [(algorithm, algorithm.AddObserver(self.event, self._on_event))]
        if executive:
            owner = algorithm.GetExecutive()
            self._observed.append((owner, owner.AddObserver(self.event, self._on_event)))

    def _on_event(self, caller, event, calldata=None):
        text = str(calldata) if calldata else event
        # "ERROR: In file, line N\nvtkClass (0x...): message"
        self.messages.append(text.strip().split("): ", 1)[-1].strip())

    _on_event.CallDataType = VTK_STRING

    def remove(self):
        for owner, tag in self._observed:
            owner.RemoveObserver(tag)
        self._observed = []


class WarningCollector(ErrorCollector):
    """Collects the WarningEvents of a VTK algorithm and prints each to stderr
    once, as "slicemap: warning: ..."; `messages` holds their text."""

    event = "WarningEvent"

    def __init__(self, algorithm, echo=True):
        self.echo = echo
        super().__init__(algorithm, executive=False)

    def _on_event(self, caller, event, calldata=None):
        ErrorCollector._on_event(self, caller, event, calldata)
        if self.echo:
            import sys

            print(f"slicemap: warning: {self.messages[-1]}", file=sys.stderr)

    _on_event.CallDataType = VTK_STRING


def _upstream(algorithm):
    """`algorithm` and every algorithm feeding it, each once, downstream first."""
    seen, stack = [], [algorithm]
    while stack:
        current = stack.pop()
        if any(current is other for other in seen):
            continue
        seen.append(current)
        for port in range(current.GetNumberOfInputPorts()):
            for connection in range(current.GetNumberOfInputConnections(port)):
                stack.append(current.GetInputAlgorithm(port, connection))
    return seen


def _name(algorithm):
    # a Python algorithm's VTK class is vtkPythonAlgorithm: name its Python class
    name = algorithm.GetClassName()
    return type(algorithm).__name__ if name == "vtkPythonAlgorithm" else name


def update(
    algorithm,
    port=0,
    error=RuntimeError,
    prefix="",
    run=None,
    scalars=False,
    fallback="no output",
    name=False,
):
    """Update `algorithm` (or call `run`) and raise VTK's first error as `error`.

    The ErrorEvents of `algorithm`, of every algorithm upstream of it and of
    their executives are collected while it runs, not printed.

    Parameters
    ----------
    algorithm : vtkAlgorithm
        What to run.
    port : int
        The output port to update and return.
    error : type or callable
        Makes the exception raised: ``error(prefix + message)``.
    prefix : str
        Put before the message (e.g. ``"voxelization failed: "``).
    run : callable, optional
        Called instead of ``algorithm.Update(port)`` (e.g. a writer's
        ``Write``); a result of 0 is a failure.
    scalars : bool
        An output without point scalars is a failure too.
    fallback : str
        The message of a failure that VTK reported no error for.
    name : bool
        Put the class name of the algorithm that reported the error before
        its message.

    Returns
    -------
    vtkDataObject
        The output data object of `port`.

    Raises
    ------
    error
        With the first message of the most upstream algorithm that reported
        one (the cause), else `fallback` when `run` returned 0, the
        algorithm's error code is set, or (`scalars`) the output has none.
    """
    collectors = [(a, ErrorCollector(a)) for a in _upstream(algorithm)]
    try:
        result = run() if run is not None else algorithm.Update(port)
    finally:
        for _, collector in collectors:
            collector.remove()
    for a, collector in reversed(collectors):  # the most upstream error is the cause
        if collector.messages:
            raise error(prefix + (f"{_name(a)}: " if name else "") + collector.messages[0])
    output = algorithm.GetOutputDataObject(port) if algorithm.GetNumberOfOutputPorts() else None
    if (
        result == 0
        or algorithm.GetErrorCode()
        or (scalars and (output is None or output.GetPointData().GetScalars() is None))
    ):
        raise error(prefix + fallback)
    return output


class CapturedMessages:
    """Within ``with CapturedMessages() as captured:`` every VTK error and
    warning goes into `captured.errors` and `captured.warnings` (their text
    without VTK's file/line prefix) instead of stderr: the messages of the
    readers that composite readers make inside themselves, which no observer
    reaches. It swaps VTK's output window and stderr log for the block."""

    def __enter__(self):
        from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow, vtkStringOutputWindow

        self._previous = vtkOutputWindow.GetInstance()
        self._previous.Register(None)  # kept alive while the string window replaces it
        self._verbosity = vtkLogger.GetCurrentVerbosityCutoff()
        self._window = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(self._window)
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
        self.errors, self.warnings = [], []
        return self

    def __exit__(self, kind, value, traceback):
        from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow

        vtkOutputWindow.SetInstance(self._previous)
        self._previous.UnRegister(None)
        vtkLogger.SetStderrVerbosity(self._verbosity)
        # each message: "ERROR: In FILE, line N\nvtkClass (0x...): text" (or "Generic
        # Warning: In ...\ntext"), a blank line after
        for message in self._window.GetOutput().split("\n\n"):
            head, _, text = message.strip().partition("\n")
            text = text.split("): ", 1)[-1].strip().split("\n")[0]  # no vtkInformation dump
            if head.startswith(("ERROR", "Generic Error")):
                self.errors.append(text)
            elif head.startswith(("Warning", "Generic Warning")):
                self.warnings.append(text)


def check_bounds(bounds, option="ModelBounds", error=ValueError):
    """Refuse explicit bounds (xmin, xmax, ymin, ymax, zmin, zmax) without
    min < max on every axis; return them as 6 floats (None stays None)."""
    if bounds is None:
        return None
    bounds = [float(v) for v in bounds]
    if len(bounds) != 6:
        raise error(f"{option} must have 6 values, not {len(bounds)}")
    for axis, name in enumerate("xyz"):
        if not bounds[2 * axis] < bounds[2 * axis + 1]:
            raise error(
                f"{option}: {name}min {bounds[2 * axis]} must be less than {name}max "
                f"{bounds[2 * axis + 1]}"
            )
    return bounds


def label_options(labels=None, array=None, overlap=None, names=("Labels", "LabelArray", "Overlap")):
    """A label volume's options checked (ValueError or TypeError naming the
    argument by `names`): (source or None, array name or None, policy or
    None, priority list). `labels` True means "array" with an `array`, else
    "blocks"; an `array` alone means "array"."""
    if labels is None or labels is False:
        labels = "array" if array is not None else None
    elif labels is True:
        labels = "array" if array is not None else "blocks"
    source = None if labels is None else check_choice(labels, LABELS, names[0])
    if array is not None and (source != "array" or not isinstance(array, str) or not array):
        raise ValueError(
            f"{names[1]} needs {names[0]}='array' and a cell array's name, not {array!r}"
        )
    if source == "array" and array is None:
        raise ValueError(f"{names[0]}='array' needs {names[1]} (the cell array's name)")
    if overlap is None:
        return source, array, None, []
    if source is None:
        raise ValueError(f"{names[2]} needs {names[0]} (a label volume)")
    if not isinstance(overlap, str):
        raise TypeError(f"{names[2]} must be a string, not {overlap!r}")
    policy, _, listed = overlap.partition("=")
    policy = check_choice(policy.strip(), OVERLAPS, names[2])
    try:
        priority = [int(label) for label in listed.split(",")] if listed.strip() else []
    except ValueError:
        raise ValueError(f"{names[2]} 'priority=' takes labels (integers): {overlap!r}") from None
    if (policy == "priority") != bool(priority):
        raise ValueError(
            f"{names[2]} 'priority=L1,L2,...' lists labels, highest first: {overlap!r}"
        )
    return source, array, policy, priority


def set_labels(voxelizer, source, array, policy, priority):
    """Set label_options' result on `voxelizer` (nothing for no source); returns it."""
    if source is None:
        return voxelizer
    voxelizer.SetLabelSource(LABELS[source])
    if array is not None:
        voxelizer.SetLabelArrayName(array)
    if policy is not None:
        voxelizer.SetOverlapPolicy(OVERLAPS[policy])
    voxelizer.RemoveAllLabelPriorities()
    for label in priority:
        voxelizer.AddLabelPriority(label)
    return voxelizer
