#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# scripts/pyvista-venv.sh DIR: a venv at DIR with PyVista 0.43.10 over Debian's
# VTK 9.1 and numpy (scripts/test-venv.sh; --no-deps, since PyPI's pyvista
# would pull a PyPI VTK wheel that does not match). platformdirs is pooch's one
# dependency that Debian 12 lacks. Kept when it already imports pyvista 0.43.10.
exec sh "$(dirname "$0")/test-venv.sh" "${1:?usage: pyvista-venv.sh DIR}" \
  'import pyvista, sys; sys.exit(pyvista.__version__ != "0.43.10")' \
  --no-deps pyvista==0.43.10 scooby pooch platformdirs
