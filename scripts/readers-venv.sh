#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# scripts/readers-venv.sh DIR: a venv at DIR with PyPI's nibabel and SimpleITK
# over Debian's VTK and numpy (scripts/test-venv.sh): the readers 3D Slicer
# and ITK-SNAP stand for, which the label file tests read the volumes back
# with. Debian's numpy is pinned (VTK is built against it; pip would take a
# newer one). Kept when it already imports both.
numpy=$("${PYTHON:-/usr/bin/python3}" -c 'import numpy; print(numpy.__version__)') || exit 1
exec sh "$(dirname "$0")/test-venv.sh" "${1:?usage: readers-venv.sh DIR}" \
  'import nibabel, SimpleITK' 'nibabel>=5,<6' 'SimpleITK>=2.3,<3' "numpy==$numpy"
