# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""`pip install .` into a virtual environment that sees Debian's VTK
(--system-site-packages): the build (scikit-build-core, CMake) must give a
working `import slicemap` and `slicemap` command. Skipped (exit 77) only when
PyPI, where pip gets scikit-build-core, cannot be reached."""

import json
import os
import shutil
import subprocess
import sys

from slicemap_testing import gpu_exact_arguments, require_pypi

SOURCE, WORK, BUILD_DIR, MESH = sys.argv[1:5]


def run(*args, env=None, timeout=1200):
    result = subprocess.run(args, capture_output=True, text=True, env=env, timeout=timeout)
    if result.returncode != 0:
        sys.exit(f"FAILED: {' '.join(args)}\n{result.stdout[-6000:]}\n{result.stderr[-6000:]}")
    return result.stdout


def main():
    require_pypi("scikit-build-core", "pip cannot get scikit-build-core")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    env["CMAKE_BUILD_PARALLEL_LEVEL"] = "2"
    venv = os.path.join(WORK, "venv")
    shutil.rmtree(venv, ignore_errors=True)
    run("/usr/bin/python3", "-m", "venv", "--system-site-packages", venv, env=env)
    python = os.path.join(venv, "bin", "python")
    # build-dir kept in the build tree: later runs rebuild incrementally.
    run(python, "-m", "pip", "install", "--config-settings=build-dir=" + BUILD_DIR, SOURCE, env=env)
    where = run(
        python, "-c", "import slicemap, slicemap.simple\nprint(slicemap.__file__)", env=env
    ).strip()
    if not where.startswith(venv):
        sys.exit(f"FAILED: slicemap imported from {where}, not from the venv {venv}")
    command = os.path.join(venv, "bin", "slicemap")
    counts = {}
    for backend in ("gpu", "exact"):
        volume = os.path.join(WORK, f"pip-{backend}.vdb")
        out = run(command, *gpu_exact_arguments(MESH, volume, backend), env=env)
        counts[backend] = json.loads(out.strip().splitlines()[-1])["occupied_voxels"]
    if counts["gpu"] != counts["exact"] or counts["gpu"] < 100000:
        sys.exit(f"FAILED: voxel counts {counts}")
    print(f"pip-installed slicemap at {where}: {counts}")
    shutil.rmtree(venv, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
