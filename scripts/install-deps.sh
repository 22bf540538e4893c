#!/usr/bin/env bash
# Installs the Debian packages the toolkit needs to build, test and benchmark.
# Idempotent: when every package is already installed it does nothing (no apt-get update).
# Uses sudo only when not running as root.
set -euo pipefail

packages=(
  g++               # the compiler (C++20)
  cmake             # build system (presets need >= 3.21)
  ninja-build       # the generator the presets use
  lld               # a faster linker (used when present: RL_USE_LLD)
  pkg-config
  libeigen3-dev     # vectors, matrices, sparse LU
  libfmt-dev        # formatting
  libgtest-dev      # unit tests
  libgmock-dev
  libcli11-dev      # lesson command lines
  libbenchmark-dev  # Google Benchmark
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
