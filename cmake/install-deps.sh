#!/usr/bin/env bash
# Installs the Debian packages this project needs, only those that are missing.
# Usage: cmake/install-deps.sh [--with-figures]
set -euo pipefail
pkgs=(build-essential cmake libeigen3-dev libsundials-dev catch2 nlohmann-json3-dev)
# The Python package geomech (python/README.md; skipped with -DGEO_PYTHON=OFF): pybind11 and
# numpy to build it, scipy (calibration), dask + distributed (studies), pytest (its tests).
pkgs+=(pybind11-dev python3-dev python3-numpy python3-scipy python3-dask python3-distributed
       python3-pytest)
if [[ "${1:-}" == "--with-figures" ]]; then pkgs+=(python3-matplotlib); fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if ((${#missing[@]} == 0)); then exit 0; fi
echo "install-deps: installing ${missing[*]} (libsundials-dev pulls in ~145 packages; a few minutes)"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
