#!/bin/sh
# Build Slicemap with AddressSanitizer + UndefinedBehaviorSanitizer (and
# LeakSanitizer) in build-sanitize/ and run the C++ tests under them.
#
#   scripts/run-sanitizers.sh [ctest arguments, e.g. -R Random]
#
# Any sanitizer report fails the test that triggered it. Leaks inside the GL
# driver stack (Mesa, LLVM, libglvnd, X11) are suppressed in
# scripts/sanitizer-suppressions.txt; leaks in Slicemap or VTK code are not.
# JOBS (default 2) sets the build parallelism.
set -eu
cd "$(dirname "$0")/.."
root=$(pwd)
build=${SLICEMAP_SANITIZE_BUILD:-"$root/build-sanitize"}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSLICEMAP_SANITIZE=ON -DSLICEMAP_WRAP_PYTHON=OFF
ninja -C "$build" -j "${JOBS:-2}"
ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=1:strict_init_order=1"
UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
LSAN_OPTIONS="suppressions=$root/scripts/sanitizer-suppressions.txt:print_suppressions=0"
export ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS
ctest --test-dir "$build" --output-on-failure -R Cxx "$@"
