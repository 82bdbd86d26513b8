#!/usr/bin/env bash
# A study killed with SIGKILL at several points (while jobs run, while results are written) and
# run again ends with the same runs.csv as an uninterrupted run, with no job lost or duplicated.
set -euo pipefail
repose=$1 source=$2 work=$3
design=$source/tests/data/tiny_study.toml
rm -rf "$work"
mkdir -p "$work"
"$repose" run "$design" --jobs 1 --out "$work/reference" --quiet > /dev/null
for delay in 0.3 0.8 1.1 1.6; do
  "$repose" run "$design" --jobs 1 --out "$work/killed" --quiet > /dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2> /dev/null || true
  wait "$pid" 2> /dev/null || true
  echo "killed after ${delay} s: $(ls "$work/killed/runs" 2> /dev/null | grep -c '\.csv$' || true) jobs finished"
done
"$repose" run "$design" --jobs 2 --out "$work/killed" --quiet
cmp "$work/reference/runs.csv" "$work/killed/runs.csv"
[ -f "$work/killed/report.md" ] || { echo "the finished study has no report.md"; exit 1; }
rows=$(($(wc -l < "$work/killed/runs.csv") - 1))
[ "$rows" -eq 8 ] || { echo "expected 8 jobs, runs.csv has $rows"; exit 1; }
dupes=$(cut -d, -f1,2 "$work/killed/runs.csv" | sort | uniq -d | wc -l)
[ "$dupes" -eq 0 ] || { echo "duplicated jobs in runs.csv"; exit 1; }
if ls "$work/killed/runs" | grep -q '\.tmp'; then echo "temporary files left"; exit 1; fi
# Ctrl-C (SIGINT): exit code 130, finished jobs kept, and the run resumes to the same runs.csv.
"$repose" run "$design" --jobs 1 --out "$work/interrupted" --quiet > /dev/null 2>&1 &
pid=$!
sleep 1.2
kill -INT "$pid"
code=0
wait "$pid" || code=$?
[ "$code" -eq 130 ] || { echo "SIGINT: expected exit code 130, got $code"; exit 1; }
kept=$(($(wc -l < "$work/interrupted/runs.csv") - 1))
[ "$kept" -ge 1 ] && [ "$kept" -lt 8 ] || { echo "SIGINT: runs.csv lists $kept jobs"; exit 1; }
"$repose" run "$design" --jobs 2 --out "$work/interrupted" --quiet > /dev/null
cmp "$work/reference/runs.csv" "$work/interrupted/runs.csv"
echo "runs.csv after kills, an interrupt and resumes equals the uninterrupted run"
