#!/usr/bin/env bash
# Installs the Debian packages lumbricus needs, and only those that are missing.
# Idempotent: when everything is present it only runs dpkg queries (well under a second).
# Usage: scripts/install-deps.sh [extra-package ...]
set -euo pipefail
# Python bindings (python/): pybind11 and numpy for Debian's python3, pytest for their tests,
# scipy for python/benchmarks, matplotlib for python/examples; nlohmann-json for vehicle files;
# gnuplot-nox for the figure tools' --png; doxygen for the API reference. .ci/run passes
# clang-14 libclang-rt-14-dev (the compiler of its sanitizer pass and its sanitizer runtimes).
packages=(cmake make g++ libeigen3-dev libboost-dev doctest-dev libbenchmark-dev gnuplot-nox doxygen
          python3-dev python3-numpy pybind11-dev python3-pybind11 python3-pytest python3-scipy
          python3-matplotlib nlohmann-json3-dev "$@")
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "lumbricus: installing missing Debian packages: ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
