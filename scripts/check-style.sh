#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
# Checks what CI and pre-commit check, on the files git tracks:
# - C++ formatted by clang-format 14 with the repository's .clang-format
#   (VTK's style);
# - Python clean under ruff (check and format; configuration in
#   pyproject.toml), with the ruff version pinned below (the same as in
#   .pre-commit-config.yaml);
# - no misspelling codespell knows (.codespellrc);
# - an SPDX licence line in every source file.
# Installs clang-format-14 and codespell from Debian and ruff into a venv
# (SLICEMAP_STYLE_VENV, default build-style-venv/) when missing. Exits 1 at
# the end when any check failed, naming the files.
set -eu
cd "$(dirname "$0")/.."
RUFF_VERSION=0.17.8
venv=${SLICEMAP_STYLE_VENV:-build-style-venv}

scripts/apt-install.sh check-style clang-format-14 codespell python3-venv
if ! "$venv/bin/ruff" --version 2>/dev/null | grep -qx "ruff $RUFF_VERSION"; then
  /usr/bin/python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet --disable-pip-version-check "ruff==$RUFF_VERSION"
fi

status=0
fail() {
  echo "check-style: $1" >&2
  status=1
}

unformatted=$(git ls-files '*.cxx' '*.h' | while read -r f; do
  clang-format-14 --dry-run -Werror "$f" >/dev/null 2>&1 || echo "$f"
done)
[ -z "$unformatted" ] || fail "not formatted by clang-format-14 (run it with -i):
$unformatted"

"$venv/bin/ruff" check --quiet . || fail "ruff check found problems (above)"
"$venv/bin/ruff" format --check --quiet . || fail "ruff format would change the files above"

# shellcheck disable=SC2046 # file names split into arguments
codespell $(git ls-files | grep -v -e '\.png$' -e '/Testing/Data/') ||
  fail "codespell found misspellings (above)"

unlicensed=$(git ls-files '*.cxx' '*.h' '*.glsl' '*.py' '*.sh' '*.cmake' '*.xml' '*.in' \
    'CMakeLists.txt' '.ci/run' | grep -v '/Testing/Data/' | while read -r f; do
  grep -q 'SPDX-License-Identifier: BSD-3-Clause' "$f" || echo "$f"
done)
[ -z "$unlicensed" ] || fail "no SPDX-License-Identifier line:
$unlicensed"

[ "$status" -eq 0 ] && echo "check-style: clang-format, ruff, codespell and SPDX lines clean"
exit "$status"
