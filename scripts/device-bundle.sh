#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# Build the voxelizer benchmark that travels to a machine without VTK: a
# self-contained folder (at most 50 MiB) with
#   bin/benchmark_device   Testing/Benchmarks/benchmark_device.cxx, stripped
#   lib/                   every shared library it needs that a stock x86-64
#                          glibc distribution lacks (VTK's, the project's, and
#                          their dependencies: the ldd closure), stripped
#   share/bunny00.off      the benchmark's mesh (CGAL's, 2.5 MB)
#   run.sh                 sets LD_LIBRARY_PATH and runs the benchmark
#   MANIFEST               each library's origin and size, the glibc it needs
# Left out, to come from the machine: glibc (libc, libm, libpthread, libdl,
# librt, the dynamic loader), the C++ runtime (libstdc++, libgcc_s: Debian 12's
# needs glibc 2.36, so it could not help a system whose own is older), OpenGL
# and EGL (libGL, libEGL, libGLX, libOpenGL, libGLdispatch: glvnd dispatches to
# the machine's driver) and GPU vendor libraries. MANIFEST names the glibc and
# libstdc++ versions needed (Debian 12, Ubuntu 22.04 and newer have them).
#
#   scripts/device-bundle.sh [--build-dir build] [--output build/device-bundle] [--no-build]
#
# The build folder must be a test build (setup.sh's): the benchmark and the
# mesh are made with the tests. --no-build takes the benchmark as built.
set -eu
cd "$(dirname "$0")/.."
build=build
output=
rebuild=1
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build=$2; shift 2 ;;
    --output) output=$2; shift 2 ;;
    --no-build) rebuild=0; shift ;;
    *) echo "usage: scripts/device-bundle.sh [--build-dir DIR] [--output DIR] [--no-build]" >&2
       exit 2 ;;
  esac
done
output=${output:-"$build/device-bundle"}
limit_mib=50
program="$build/bin/benchmark_device"
mesh="$build/Data/meshes/bunny00.off"
if [ "$rebuild" = 1 ]; then
  cmake --build "$build" --target benchmark_device
fi
for needed in "$program" "$mesh"; do
  if [ ! -f "$needed" ]; then
    echo "device-bundle: $needed is missing: build the tests first (scripts/setup.sh)" >&2
    exit 1
  fi
done

rm -rf "$output"
mkdir -p "$output/bin" "$output/lib" "$output/share"
cp "$program" "$output/bin/"
cp "$mesh" "$output/share/"

# The ldd closure, less what the target machine provides.
system_library() {
  case "$1" in
    ld-linux*|libc.so*|libm.so*|libpthread.so*|libdl.so*|librt.so*|libutil.so*|libmvec.so*) return 0 ;;
    libstdc++.so*|libgcc_s.so*) return 0 ;;
    libGL.so*|libEGL.so*|libGLX.so*|libGLX_*|libEGL_*|libOpenGL.so*|libGLdispatch.so*) return 0 ;;
    libnvidia*|libcuda*|libdrm*|libgbm*) return 0 ;;
  esac
  return 1
}
: > "$output/MANIFEST.libs"
ldd "$program" | awk '$2 == "=>" && $3 ~ /^\// { print $1, $3 }' | sort -u |
while read -r name path; do
  if ! system_library "$name"; then
    cp -L "$path" "$output/lib/$name"
    echo "$name $(readlink -f "$path")" >> "$output/MANIFEST.libs"
  fi
done
if ldd "$program" | grep -q "not found"; then
  echo "device-bundle: the benchmark has unresolved libraries:" >&2
  ldd "$program" | grep "not found" >&2
  exit 1
fi
find "$output/bin" "$output/lib" -type f -exec strip --strip-unneeded {} +

glibc=$(find "$output/bin" "$output/lib" -type f -exec objdump -T {} + 2>/dev/null |
  grep -o 'GLIBC_[0-9][0-9.]*' | sort -t. -k1,1 -k2,2n -k3,3n -u | tail -n 1)
glibcxx=$(find "$output/bin" "$output/lib" -type f -exec objdump -T {} + 2>/dev/null |
  grep -o 'GLIBCXX_[0-9][0-9.]*' | sort -t. -k1,1 -k2,2n -k3,3n -u | tail -n 1)
{
  echo "benchmark_device bundle, made by scripts/device-bundle.sh on $(uname -m)"
  echo "commit: $(git rev-parse HEAD 2>/dev/null || echo unknown)"
  echo "needs: $glibc and $glibcxx or newer; libEGL.so.1, libOpenGL.so.0, libGLX.so.0 and libGL.so.1 (glvnd) with an EGL driver"
  echo "libraries (name, origin, bytes stripped):"
  while read -r name origin; do
    echo "  $name $origin $(stat -c %s "$output/lib/$name")"
  done < "$output/MANIFEST.libs"
} > "$output/MANIFEST"
rm "$output/MANIFEST.libs"

cat > "$output/run.sh" <<'EOF'
#!/bin/sh
# Run the voxelizer benchmark with the bundled libraries; the arguments go to
# benchmark_device (--sizes, --modes, --repeat, --mesh, --subdivisions).
# Needs only the system's glibc, libEGL/libOpenGL (glvnd) and an EGL driver:
# no X server ($DISPLAY is ignored), no VTK.
here=$(cd "$(dirname "$0")" && pwd)
program="$here/bin/benchmark_device"
unset DISPLAY
LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export LD_LIBRARY_PATH
# Say what the machine lacks (a library, or too old a glibc or libstdc++:
# see MANIFEST) rather than fail in the dynamic loader's words only.
if LD_TRACE_LOADED_OBJECTS=1 "$program" 2>&1 | grep -q "not found"; then
  echo "run.sh: this machine lacks what the bundle needs ($(sed -n 3p "$here/MANIFEST")):" >&2
  LD_TRACE_LOADED_OBJECTS=1 "$program" 2>&1 | grep "not found" >&2
  exit 127
fi
exec "$program" "$@"
EOF
chmod +x "$output/run.sh"

bytes=$(du -sb "$output" | cut -f1)
mib=$(awk "BEGIN { printf \"%.1f\", $bytes / 1048576 }")
echo "device-bundle: $output, $mib MiB ($bytes bytes), $(ls "$output/lib" | grep -c '\.so') libraries; $(sed -n 3p "$output/MANIFEST")"
if [ "$bytes" -gt $((limit_mib * 1048576)) ]; then
  echo "device-bundle: over the $limit_mib MiB limit" >&2
  exit 1
fi
