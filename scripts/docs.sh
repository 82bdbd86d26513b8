#!/usr/bin/env bash
# Regenerates what the documentation embeds from the program: the key table in
# docs/configuration.md from `repose aor --defaults` (tests/docs_configuration.cmake). Builds
# repose first if it is out of date (the build target `docs`). Run it after changing the key
# table in study/aor/config_keys.cpp; the ctest docs.configuration_matches_defaults fails until
# then. BUILD_DIR (default build) is the configured build directory.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  echo "scripts/docs.sh: $build is not a configured build directory; run scripts/setup.sh" \
    "(or cmake -S . -B $build) first" >&2
  exit 2
fi
cmake --build "$build" --target docs
git --no-pager diff --stat -- docs/configuration.md 2>/dev/null || true
