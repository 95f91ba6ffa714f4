#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# Build Slicemap with AddressSanitizer + UndefinedBehaviorSanitizer (and
# LeakSanitizer) in build-sanitize/ and run the C++ tests under them.
#
#   scripts/run-sanitizers.sh [ctest arguments, e.g. -R Random]
#
# Any sanitizer report fails the test that triggered it (AddressSanitizer and
# UndefinedBehaviorSanitizer abort, LeakSanitizer exits 23), and the run:
# a report in the tests' log fails it even if a test's status hid it. Nothing
# is suppressed. JOBS (default 2) sets the build parallelism;
# SLICEMAP_SANITIZE_BUILD the build folder (default build-sanitize/).
set -eu
cd "$(dirname "$0")/.."
root=$(pwd)
build=${SLICEMAP_SANITIZE_BUILD:-"$root/build-sanitize"}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSLICEMAP_SANITIZE=ON -DSLICEMAP_WRAP_PYTHON=OFF
ninja -C "$build" -j "${JOBS:-2}"
# Mesa unloads its driver at exit, before LeakSanitizer looks: memory only its
# globals still point to (per-thread GL state) would read as leaked, from an
# "<unknown module>". Keep the driver loaded so those stay reachable.
driver=$(ls /usr/lib/*/dri/swrast_dri.so 2>/dev/null | head -n 1 || true)
if [ -n "$driver" ]; then
  LD_PRELOAD="$driver${LD_PRELOAD:+:$LD_PRELOAD}"
  export LD_PRELOAD
fi
ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=1:strict_init_order=1:verify_asan_link_order=0"
UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export ASAN_OPTIONS UBSAN_OPTIONS
status=0
ctest --test-dir "$build" --output-on-failure -R Cxx "$@" || status=$?
log="$build/Testing/Temporary/LastTest.log"
reports="ERROR: (AddressSanitizer|LeakSanitizer)|runtime error: "
if grep -Eq "$reports" "$log" 2>/dev/null; then
  echo "run-sanitizers: sanitizer reports in $log:"
  grep -E "$reports" "$log" | head -n 20
  status=1
fi
exit "$status"
