#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# scripts/pyvista-venv.sh DIR: a venv at DIR with PyVista 0.43.10 over Debian's
# VTK 9.1 and numpy (--system-site-packages; --no-deps, since PyPI's pyvista
# would pull a PyPI VTK wheel that does not match). platformdirs is pooch's one
# dependency that Debian 12 lacks. Kept when it already imports pyvista 0.43.10.
# When PyPI cannot be reached, DIR.unavailable says why (the tests skip with it)
# and the status is 0; any other failure is an error.
set -u
dir=${1:?usage: pyvista-venv.sh DIR}
python=${PYTHON:-/usr/bin/python3}
rm -f "$dir.unavailable"
if "$dir/bin/python" -c 'import pyvista, sys; sys.exit(pyvista.__version__ != "0.43.10")' \
    2>/dev/null; then
  exit 0
fi
rm -rf "$dir"
"$python" -m venv --system-site-packages "$dir" || exit 1
if ! log=$("$dir/bin/pip" install --quiet --disable-pip-version-check --no-deps \
    pyvista==0.43.10 scooby pooch platformdirs 2>&1); then
  if "$python" -c 'import socket; socket.create_connection(("pypi.org", 443), 10)' \
      2>/dev/null; then
    echo "$log" >&2
    exit 1
  fi
  echo "PyPI (pypi.org) is unreachable: pip install pyvista==0.43.10 failed" > "$dir.unavailable"
  rm -rf "$dir"
  echo "pyvista-venv.sh: $(cat "$dir.unavailable")" >&2
fi
exit 0
