#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# scripts/test-venv.sh DIR PROBE PIP-ARGUMENTS...: a venv at DIR over Debian's
# VTK and numpy (--system-site-packages) with `pip install PIP-ARGUMENTS...`;
# kept when the Python code PROBE already succeeds in it. When PyPI cannot be
# reached, DIR.unavailable says why (the tests skip with it) and the status is
# 0; any other failure is an error.
set -u
dir=${1:?usage: test-venv.sh DIR PROBE PIP-ARGUMENTS...}
probe=${2:?usage: test-venv.sh DIR PROBE PIP-ARGUMENTS...}
shift 2
python=${PYTHON:-/usr/bin/python3}
rm -f "$dir.unavailable"
if "$dir/bin/python" -c "$probe" 2>/dev/null; then
  exit 0
fi
rm -rf "$dir"
"$python" -m venv --system-site-packages "$dir" || exit 1
if ! log=$("$dir/bin/pip" install --quiet --disable-pip-version-check "$@" 2>&1); then
  if "$python" -c 'import socket; socket.create_connection(("pypi.org", 443), 10)' \
      2>/dev/null; then
    echo "$log" >&2
    exit 1
  fi
  echo "PyPI (pypi.org) is unreachable: pip install $* failed" > "$dir.unavailable"
  rm -rf "$dir"
  echo "$(basename "$dir"): $(cat "$dir.unavailable")" >&2
fi
exit 0
