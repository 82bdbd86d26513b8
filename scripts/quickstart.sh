#!/usr/bin/env bash
# Sets up and builds Repose (scripts/setup.sh), runs the quick-start study (designs/quickstart.toml:
# the paper's L8 study scaled to take about a minute on 2 cores) into results/quickstart/, and
# prints its report (range analysis and ANOVA). Running it again resumes (finished jobs are kept).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
./build/study/repose run designs/quickstart.toml --out results/quickstart "$@"
cat results/quickstart/report.md
