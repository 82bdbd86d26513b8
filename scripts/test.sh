#!/usr/bin/env bash
# Sets up and builds Repose (scripts/setup.sh), then runs the test suite with ctest, less the
# tests labelled slow (the calibrations' end-to-end checks, minutes each): REPOSE_SLOW=1 runs
# them too, and CI runs them once in a stage of their own (ctest -L slow).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cd build
if [ "${REPOSE_SLOW:-0}" = 1 ]; then
  cmake --build . --parallel "$(nproc)" --target slow_tests
  ctest --output-on-failure --parallel "$(nproc)" --timeout 1200
else
  ctest --output-on-failure --parallel "$(nproc)" --timeout 600 -LE slow
fi
