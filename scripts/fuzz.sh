#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# Fuzz what reads untrusted files, one target after another (one core):
#   off        Testing/Fuzz/fuzz_off_reader.cxx: vtkSlicemapOFFReader and its
#              tokenizer, built by Debian's clang with
#              -fsanitize=fuzzer,address,undefined
#   ply stl obj Testing/Fuzz/fuzz_meshcheck.py: slicemap.meshcheck's structural
#              checks and VTK's readers behind them (slicemap.scenes.read_mesh),
#              driven by atheris (PyPI) in a venv
# Seeds: Testing/Fuzz/make_seeds.py (the bad-file battery, the regression
# files of Wrapping/Python/Testing/Data/BadFiles, CGAL's test meshes).
#
#   scripts/fuzz.sh [--seconds N (each target, default 240)] [--build-dir build] [TARGET...]
#
# Not run by CI: minutes per target. Installs what it lacks (clang and its
# fuzzer runtime with apt-get, atheris into $SLICEMAP_FUZZ_VENV, default
# /tmp/slicemap-fuzz-venv). Works in BUILD/fuzz/: corpus-TARGET (kept between
# runs), artifacts-TARGET (a crash-, timeout-, leak- or oom- file each finding),
# TARGET.log. Prints the executions run and the findings of each target;
# exits 1 when there are findings.
set -eu
cd "$(dirname "$0")/.."
root=$(pwd)
build=build
seconds=240
targets=
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --build-dir) build=$2; shift 2 ;;
    off|ply|stl|obj) targets="$targets $1"; shift ;;
    *) echo "usage: scripts/fuzz.sh [--seconds N] [--build-dir DIR] [off] [ply] [stl] [obj]" >&2
       exit 2 ;;
  esac
done
targets=${targets:-"off ply stl obj"}
work="$build/fuzz"
venv=${SLICEMAP_FUZZ_VENV:-/tmp/slicemap-fuzz-venv}
python=/usr/bin/python3
# The build's Python package, where its cache says it is (setup.sh: lib/python3.X/dist-packages).
dest=$(sed -n 's/^SLICEMAP_PYTHON_DESTINATION:[A-Z]*=//p' "$build/CMakeCache.txt" 2>/dev/null || true)
export PYTHONPATH="$root/$build/$dest"
if [ ! -f "$build/IO/Geometry/vtkIOSlicemapGeometryModule.h" ] || [ ! -d "$PYTHONPATH/slicemap" ]; then
  echo "fuzz: $build is not a Slicemap build with Python (run scripts/setup.sh)" >&2
  exit 1
fi

runtime=$(ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a 2>/dev/null | head -n 1 || true)
if ! command -v clang++ > /dev/null || [ -z "$runtime" ]; then
  echo "fuzz: installing clang and its fuzzer runtime (apt-get)"
  apt-get install -y --no-install-recommends clang libclang-rt-14-dev
fi
if ! "$venv/bin/python" -c "import atheris" 2> /dev/null; then
  "$python" -m venv --system-site-packages "$venv"
  "$venv/bin/pip" install --only-binary=:all: atheris
fi

mkdir -p "$work"
case " $targets " in
  *" off "*)
    echo "fuzz: building fuzz_off_reader"
    # The reader's sources compiled in, instrumented; VTK itself is Debian's.
    clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined \
      -fno-sanitize-recover=undefined -I/usr/include/vtk-9.1 -IIO/Geometry -I"$build/IO/Geometry" \
      Testing/Fuzz/fuzz_off_reader.cxx IO/Geometry/vtkSlicemapOFFReader.cxx \
      IO/Geometry/vtkSlicemapOFFTokenizer.cxx -o "$work/fuzz_off_reader" \
      -lvtkCommonCore-9.1 -lvtkCommonDataModel-9.1 -lvtkCommonExecutionModel-9.1 \
      -lvtkCommonMisc-9.1 -lvtksys-9.1 ;;
esac
rm -rf "$work/seeds"
"$python" Testing/Fuzz/make_seeds.py "$work/seeds" --meshes "$build/Data/meshes"

# libFuzzer's options: a 10 s hang, a 2 GiB memory or a 1 GiB single
# allocation is a finding; inputs are cut at 64 KiB.
options="-max_len=65536 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1"
status=0
summary=
for target in $targets; do
  corpus="$work/corpus-$target"
  artifacts="$work/artifacts-$target"
  mkdir -p "$corpus" "$artifacts"
  echo "fuzz: $target for $seconds s (log: $work/$target.log)"
  if [ "$target" = off ]; then
    set -- "$work/fuzz_off_reader"
  else
    set -- "$venv/bin/python" Testing/Fuzz/fuzz_meshcheck.py --format "$target"
  fi
  # shellcheck disable=SC2086
  "$@" $options -max_total_time="$seconds" -artifact_prefix="$artifacts/" \
    "$corpus" "$work/seeds/$target" > "$work/$target.log" 2>&1 || true
  runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$work/$target.log" | tail -n 1 |
    awk '{print $2}')
  found=$(ls "$artifacts" | wc -l)
  summary="$summary
  $target: ${runs:-?} executions in $seconds s, $found findings, corpus $(ls "$corpus" | wc -l) inputs"
  if [ "$found" -gt 0 ] || [ -z "$runs" ]; then
    status=1
  fi
done
echo "fuzz: done$summary"
if [ "$status" != 0 ]; then
  echo "fuzz: findings (or a target that did not run): see $work/artifacts-*/ and the logs" >&2
fi
exit "$status"
