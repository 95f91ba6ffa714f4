# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Run a test command while holding a connection to the X server.

An X server started by xvfb-run resets when its last client leaves and refuses
connections meanwhile. ParaView probes OpenGL with a window it closes again,
and under mpiexec every rank does so at its own time: a rank that connects
during the reset another rank's probe caused aborts ("bad X server
connection"). Holding one connection for the whole test keeps the server
from resetting.

Usage: python3 with_display.py COMMAND [ARG...]  (exits with COMMAND's status)"""

import ctypes
import os
import subprocess
import sys
import time


def hold_display(tries=25, wait=0.2):
    """A connection to the X server, tried again while it refuses (the previous
    test's last client may just have left: the server is resetting)."""
    x11 = ctypes.CDLL("libX11.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    for _ in range(tries):
        display = x11.XOpenDisplay(None)
        if display:
            return display
        time.sleep(wait)
    raise SystemExit(f"cannot connect to the X server DISPLAY={os.environ['DISPLAY']}")


def main(command):
    if os.environ.get("DISPLAY"):
        hold_display()
    return subprocess.call(command)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    sys.exit(main(sys.argv[1:]))
