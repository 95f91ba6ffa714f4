#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# scripts/igl-venv.sh DIR: a venv at DIR with PyPI's libigl over Debian's VTK
# and numpy (scripts/test-venv.sh), the reference of the winding tests and
# benchmark (igl.winding_number, igl.fast_winding_number). Kept when it
# already imports igl.
exec sh "$(dirname "$0")/test-venv.sh" "${1:?usage: igl-venv.sh DIR}" 'import igl' libigl
