# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Helpers the Python tests of several folders share. ctest puts this folder on
PYTHONPATH (slicemap_add_python_tests in CMake/SlicemapTesting.cmake, and
Testing/Install for the pip test)."""

import sys
import urllib.request

SKIP = 77  # the tests' SKIP_RETURN_CODE


def require_pypi(package, why):
    """Exit with SKIP, saying so, unless PyPI's index page of `package` answers
    within 15 s; `why` says what the test gets from there."""
    try:
        urllib.request.urlopen(f"https://pypi.org/simple/{package}/", timeout=15).close()
    except Exception as error:  # noqa: BLE001 - any network failure means skip
        print(f"SKIP: PyPI is unreachable ({error}); {why}")
        sys.exit(SKIP)
