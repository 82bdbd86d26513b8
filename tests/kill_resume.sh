#!/usr/bin/env bash
# A study killed with SIGKILL at several points (right after a job's result was written, a moment
# later while the next jobs run or write, at the start) and run again ends with the same runs.csv
# as an uninterrupted run, with no job lost or duplicated. The killed runs take checkpoints every
# 0.1 s, so most kills leave running jobs' checkpoints, which the next run resumes from: the
# resumed jobs must end bit for bit as the uninterrupted ones. The kills wait for finished jobs, not
# for fixed times, so the test holds however slow the build (sanitizers) or machine.
set -euo pipefail
repose=$1 source=$2 work=$3
design=$source/tests/data/tiny_study.toml
rm -rf "$work"
mkdir -p "$work"
"$repose" run "$design" --jobs 1 --out "$work/reference" --quiet > /dev/null
finished() { ls "$1/runs" 2> /dev/null | grep -c '\.csv$' || true; }
checkpoints() { ls "$1/runs" 2> /dev/null | grep -c '\.checkpoint$' || true; }
resumed=0
# Waits (up to 10 minutes) until DIR holds at least N finished jobs or the process has ended.
wait_for() {
  local dir=$1 n=$2 pid=$3 tries=0
  while [ "$(finished "$dir")" -lt "$n" ] && kill -0 "$pid" 2> /dev/null; do
    sleep 0.02
    tries=$((tries + 1))
    [ "$tries" -lt 30000 ] || { echo "no progress in $dir"; exit 1; }
  done
}
# Kill points: after 1 job, 0.05 s after the 3rd, right at the start, after the 5th plus 0.2 s.
for point in "1 0" "3 0.05" "0 0.1" "5 0.2"; do
  read -r n delay <<< "$point"
  "$repose" run "$design" --jobs 2 --out "$work/killed" --quiet --checkpoint-every 0.1 \
    > /dev/null 2>&1 &
  pid=$!
  wait_for "$work/killed" "$n" "$pid"
  sleep "$delay"
  kill -9 "$pid" 2> /dev/null || true
  wait "$pid" 2> /dev/null || true
  echo "killed at $n job(s) + ${delay} s: $(finished "$work/killed") jobs finished," \
    "$(checkpoints "$work/killed") checkpoint(s)"
  resumed=$((resumed + $(checkpoints "$work/killed")))
done
[ "$resumed" -gt 0 ] || { echo "no kill left a checkpoint to resume from"; exit 1; }
"$repose" run "$design" --jobs 2 --out "$work/killed" --quiet
cmp "$work/reference/runs.csv" "$work/killed/runs.csv"
[ -f "$work/killed/report.md" ] || { echo "the finished study has no report.md"; exit 1; }
rows=$(($(wc -l < "$work/killed/runs.csv") - 1))
[ "$rows" -eq 8 ] || { echo "expected 8 jobs, runs.csv has $rows"; exit 1; }
dupes=$(cut -d, -f1,2 "$work/killed/runs.csv" | sort | uniq -d | wc -l)
[ "$dupes" -eq 0 ] || { echo "duplicated jobs in runs.csv"; exit 1; }
if ls "$work/killed/runs" | grep -q '\.tmp'; then echo "temporary files left"; exit 1; fi
# Ctrl-C (SIGINT) while the second job runs (its first periodic checkpoint is there): exit code
# 130, finished jobs kept, the running job's checkpoint rewritten where Ctrl-C stopped it (within
# a check interval or at its end: steps_into_check > 0; periodic ones are taken at 0), and the
# run resumes to the same runs.csv.
"$repose" run "$design" --jobs 1 --out "$work/interrupted" --quiet --checkpoint-every 0.05 \
  > /dev/null 2>&1 &
pid=$!
wait_for "$work/interrupted" 1 "$pid"
tries=0
while [ "$(checkpoints "$work/interrupted")" -eq 0 ] && kill -0 "$pid" 2> /dev/null; do
  sleep 0.02
  tries=$((tries + 1))
  [ "$tries" -lt 30000 ] || { echo "no checkpoint of the second job"; exit 1; }
done
kill -INT "$pid"
code=0
wait "$pid" || code=$?
[ "$code" -eq 130 ] || { echo "SIGINT: expected exit code 130, got $code"; exit 1; }
kept=$(($(wc -l < "$work/interrupted/runs.csv") - 1))
[ "$kept" -ge 1 ] && [ "$kept" -lt 8 ] || { echo "SIGINT: runs.csv lists $kept jobs"; exit 1; }
[ "$(checkpoints "$work/interrupted")" -eq 1 ] || { echo "SIGINT: no checkpoint of the running job"; exit 1; }
into=$(grep -a -m1 '^steps_into_check ' "$work"/interrupted/runs/*.checkpoint | cut -d' ' -f2)
[ "$into" -gt 0 ] || { echo "SIGINT: the checkpoint is not where Ctrl-C stopped the job"; exit 1; }
# A damaged checkpoint (here cut in half) is reported and its job starts again.
cp -r "$work/interrupted" "$work/damaged"
for f in "$work"/damaged/runs/*.checkpoint; do truncate -s $(($(stat -c %s "$f") / 2)) "$f"; done
"$repose" run "$design" --jobs 2 --out "$work/damaged" --quiet > /dev/null 2> "$work/damaged.err"
grep -q "warning: ignoring .*checkpoint" "$work/damaged.err" ||
  { echo "a damaged checkpoint was not reported"; cat "$work/damaged.err"; exit 1; }
cmp "$work/reference/runs.csv" "$work/damaged/runs.csv"
"$repose" run "$design" --jobs 2 --out "$work/interrupted" --quiet > /dev/null
cmp "$work/reference/runs.csv" "$work/interrupted/runs.csv"
[ "$(checkpoints "$work/interrupted")" -eq 0 ] || { echo "checkpoints left after the study ended"; exit 1; }
echo "runs.csv after kills, an interrupt, a damaged checkpoint and resumes equals the uninterrupted run"
