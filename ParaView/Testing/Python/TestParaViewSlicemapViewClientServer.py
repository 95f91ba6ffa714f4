# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvpython connected to a pvserver: the "Render View (Slicemap)" with
transmittance shadows rendered by the client (the geometry delivered to it,
ParaView's choice for small data) and by the server (remote rendering, the
image sent back), each against Testing/Data/Baseline/TestParaViewSlicemapViewShadows.png.
The plugin is loaded on both sides, as the GUI does for a plugin required on
the server.

Usage: python3 TestParaViewSlicemapViewClientServer.py PVSERVER PVPYTHON PLUGIN OUTPUT_DIR
starts pvserver on a free port, runs this script in pvpython as its client
(`client PORT PLUGIN OUTPUT_DIR`), and stops the server when the client is done."""

import os
import socket
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def free_port():
    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        return probe.getsockname()[1]


def drive(pvserver, pvpython, plugin, output):
    """The server, then the client; the client's exit status."""
    port = free_port()
    server = subprocess.Popen(
        [pvserver, f"--server-port={port}"], stdout=subprocess.PIPE, text=True
    )
    try:
        for line in server.stdout:
            if line.startswith("Accepting connection"):
                break
        else:
            raise SystemExit(f"pvserver ended without accepting a connection on port {port}")
        script = os.path.abspath(__file__)
        return subprocess.call([pvpython, script, "client", str(port), plugin, output])
    finally:
        server.stdout.close()
        server.wait(timeout=60)  # it ends with its client


def client(port, plugin, output):
    from paraview import simple
    from TestParaViewSlicemapView import SIZE, check, matches, screenshot

    sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "Examples", "ParaView"))
    from slicemap_view import shadow_scene, slicemap_view

    simple.Connect("localhost", int(port))
    simple.LoadPlugin(plugin, remote=False, ns=globals())
    simple.LoadPlugin(plugin, remote=True, ns=globals())
    try:
        for where, threshold in (("client", 1e9), ("server", 0)):
            view = slicemap_view("transmittance")
            view.ViewSize = SIZE
            view.RemoteRenderThreshold = threshold
            shadow_scene(view)
            picture = screenshot(view, output, f"slicemap-view-rendered-by-{where}")
            shown = matches(picture, "TestParaViewSlicemapViewShadows", output)
            check(shown, f"the render by the {where} differs from the baseline")
    except SystemExit as failure:  # said first: pvpython 5.11 crashes after a SystemExit
        print(failure, file=sys.stderr, flush=True)
        raise


if __name__ == "__main__":
    if len(sys.argv) == 5 and sys.argv[1] == "client":
        client(*sys.argv[2:])
    elif len(sys.argv) == 5:
        sys.exit(drive(*sys.argv[1:]))
    else:
        raise SystemExit(__doc__)
