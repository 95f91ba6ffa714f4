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


def assert_doctests_pass(test, module, at_least=1):
    """Run the examples in `module`'s docstrings: `test` (a unittest.TestCase)
    fails unless at least `at_least` of them ran and none failed."""
    import doctest

    result = doctest.testmod(module)
    test.assertGreaterEqual(result.attempted, at_least)
    test.assertEqual(result.failed, 0)


def gpu_exact_arguments(mesh, out, backend):
    """The `slicemap` arguments of the check that the GPU and exact backends
    agree (solid, 97 x 64 x 80 voxels along y, --stats), which the command-line
    test runs on the build and the pip test on the installed package."""
    grid = ["--dims", "97", "64", "80", "--mode", "solid", "--axis", "y"]
    return ["voxelize", mesh, "-o", out, *grid, "--backend", backend, "--stats"]
