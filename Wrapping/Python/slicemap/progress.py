# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""A progress bar on stderr for VTK algorithms (the command line's and
``slicemap.pyvista``'s ``progress_bar``)."""

import sys


class Progress:
    """A progress bar on stderr driven by VTK ProgressEvents."""

    def __init__(self, label, enabled):
        self.label = label
        self.enabled = enabled and sys.stderr.isatty()
        self.last = -1

    def attach(self, algorithm):
        """Observe `algorithm`'s progress; returns the observer's tag."""
        return algorithm.AddObserver("ProgressEvent", self._update)

    def _update(self, caller, event):
        percent = int(100 * caller.GetProgress())
        if self.enabled and percent != self.last:
            self.last = percent
            bar = "#" * (percent // 4)
            sys.stderr.write(f"\r{self.label} [{bar:<25}] {percent:3d}%")
            if percent >= 100:
                sys.stderr.write("\n")
            sys.stderr.flush()
