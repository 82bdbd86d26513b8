#!/usr/bin/env bash
# repose aor interrupted by Ctrl-C (SIGINT) and run again with the same command continues from
# DIR/checkpoint: exit code 130 with the checkpoint left, then a result.csv equal to an
# uninterrupted run's (but for the wall time), the same VTK frames and series, and no checkpoint
# left behind. A damaged checkpoint, or one written by another build, is reported and the run
# starts again.
set -euo pipefail
repose=$1 source=$2 work=$3
config=$source/tests/data/tiny_base.toml
# A rest phase that never comes to rest within its 1 s limit: a few seconds of wall time, long
# enough to be interrupted.
sets=(--set solver.rest_time_limit=1 --set solver.rest_speed=1e-9 --vtk-every 20000)
rm -rf "$work"
mkdir -p "$work"
"$repose" aor "$config" "${sets[@]}" --out "$work/reference" --quiet > /dev/null 2>&1
without_wall_time() {  # result.csv without its wall_time_s column
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_time_s") skip = i }
           { line = ""; for (i = 1; i <= NF; i++) if (i != skip) line = line $i ","; print line }' "$1"
}
interrupt_once() {  # runs into $1 and interrupts it once its first checkpoint is there
  "$repose" aor "$config" "${sets[@]}" --out "$1" --quiet --checkpoint-every 0.05 \
    > /dev/null 2> "$1.err" &
  local pid=$! tries=0
  while [ ! -f "$1/checkpoint" ] && kill -0 "$pid" 2> /dev/null; do
    sleep 0.02
    tries=$((tries + 1))
    [ "$tries" -lt 30000 ] || { echo "no checkpoint in $1"; exit 1; }
  done
  kill -INT "$pid"
  local code=0
  wait "$pid" || code=$?
  [ "$code" -eq 130 ] || { echo "SIGINT: expected exit code 130, got $code"; cat "$1.err"; exit 1; }
  [ -f "$1/checkpoint" ] || { echo "SIGINT: no checkpoint left"; exit 1; }
  [ ! -f "$1/result.csv" ] || { echo "SIGINT: a result.csv was written"; exit 1; }
}
mkdir -p "$work/resumed"
interrupt_once "$work/resumed"
"$repose" aor "$config" "${sets[@]}" --out "$work/resumed" --quiet > /dev/null 2> "$work/resumed.err2"
grep -q "resuming from .*checkpoint" "$work/resumed.err2" || { echo "did not resume"; exit 1; }
cmp <(without_wall_time "$work/reference/result.csv") <(without_wall_time "$work/resumed/result.csv")
cmp "$work/reference/profile.csv" "$work/resumed/profile.csv"
diff -r "$work/reference/vtk" "$work/resumed/vtk" > /dev/null ||
  { echo "the VTK frames or series differ"; exit 1; }
[ ! -f "$work/resumed/checkpoint" ] || { echo "the checkpoint was left behind"; exit 1; }
# A damaged checkpoint (cut in half): reported, and the run starts again to the same result.
mkdir -p "$work/damaged"
interrupt_once "$work/damaged"
truncate -s $(($(stat -c %s "$work/damaged/checkpoint") / 2)) "$work/damaged/checkpoint"
"$repose" aor "$config" "${sets[@]}" --out "$work/damaged" --quiet > /dev/null 2> "$work/damaged.err2"
grep -q "warning: ignoring .*checkpoint" "$work/damaged.err2" ||
  { echo "a damaged checkpoint was not reported"; exit 1; }
cmp <(without_wall_time "$work/reference/result.csv") <(without_wall_time "$work/damaged/result.csv")
# Another build's checkpoint (its build line, which is --version's, changed): reported, and the
# run starts again to the same result.
mkdir -p "$work/other_build"
interrupt_once "$work/other_build"
build=$("$repose" --version | sed -E 's/.*\(build ([0-9a-f]+)\)/\1/')
LC_ALL=C grep -aq "^build $build\$" "$work/other_build/checkpoint" ||
  { echo "the checkpoint does not carry the build of --version ($build)"; exit 1; }
LC_ALL=C sed -i "s/^build $build\$/build 0000000000000000/" "$work/other_build/checkpoint"
"$repose" aor "$config" "${sets[@]}" --out "$work/other_build" --quiet > /dev/null \
  2> "$work/other_build.err2"
grep -q "warning: ignoring .*another build of Repose (build 0000000000000000" \
  "$work/other_build.err2" || { echo "another build's checkpoint was not reported"; exit 1; }
cmp <(without_wall_time "$work/reference/result.csv") \
  <(without_wall_time "$work/other_build/result.csv")
echo "repose aor interrupted and resumed (and from a damaged checkpoint or another build's)" \
  "equals the uninterrupted run"
