#!/usr/bin/env bash
# Installs Repose's build dependencies (Debian packages) and builds it into build/.
# REPOSE_MPI=ON also installs Open MPI and builds MPI execution (mpirun -n N repose run DESIGN);
# REPOSE_WERROR=ON treats warnings as errors.
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(build-essential cmake ninja-build pkg-config
  libeigen3-dev libgsl-dev libtomlplusplus-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev)
if [ "${REPOSE_MPI:-OFF}" = ON ]; then packages+=(libopenmpi-dev openmpi-bin); fi
if command -v apt-get > /dev/null && [ "$(id -u)" = 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${packages[@]}" > /dev/null
elif command -v apt-get > /dev/null; then
  sudo apt-get update -qq
  sudo apt-get install -y -qq --no-install-recommends "${packages[@]}" > /dev/null
fi
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DREPOSE_WERROR="${REPOSE_WERROR:-OFF}" -DREPOSE_MPI="${REPOSE_MPI:-OFF}" > /dev/null
cmake --build build --parallel "$(nproc)"
