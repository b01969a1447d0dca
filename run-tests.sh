#!/usr/bin/env bash
# Builds the project and runs the whole test suite with ctest.
# Installs missing Debian packages first (apt-get; sudo when not root).
# Environment: BUILD_DIR (default build), CMAKE_ARGS (extra configure arguments), GEO_CCACHE=0
# (do not use ccache even when it is installed).
set -euo pipefail
cd "$(dirname "$0")"
bash cmake/install-deps.sh --with-figures
build="${BUILD_DIR:-build}"
jobs="$(nproc)"
launcher=""
# ccache, when installed, speeds up rebuilds (content-hashed: results are the same); GEO_CCACHE=0
# turns it off.
if [[ "${GEO_CCACHE:-1}" != 0 ]] && command -v ccache >/dev/null 2>&1; then
  launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
fi
# shellcheck disable=SC2086
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release $launcher ${CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j"$jobs"
ctest --test-dir "$build" --output-on-failure -j"$jobs"
