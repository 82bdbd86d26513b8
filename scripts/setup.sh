#!/usr/bin/env bash
# Installs Repose's build dependencies (Debian packages) and builds it into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
if command -v apt-get > /dev/null && [ "$(id -u)" = 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends \
    build-essential cmake ninja-build pkg-config \
    libeigen3-dev libgsl-dev libtomlplusplus-dev libcli11-dev \
    libgtest-dev libgmock-dev libbenchmark-dev > /dev/null
elif command -v apt-get > /dev/null; then
  sudo apt-get update -qq
  sudo apt-get install -y -qq --no-install-recommends \
    build-essential cmake ninja-build pkg-config \
    libeigen3-dev libgsl-dev libtomlplusplus-dev libcli11-dev \
    libgtest-dev libgmock-dev libbenchmark-dev > /dev/null
fi
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DREPOSE_WERROR="${REPOSE_WERROR:-OFF}" > /dev/null
cmake --build build --parallel "$(nproc)"
