#!/usr/bin/env bash
# Sets up and builds Repose (scripts/setup.sh), then runs the quick angle-of-repose test
# (designs/quick.toml, about 10 s) and writes its results to results/quick/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
./build/study/repose aor designs/quick.toml --out results/quick "$@"
