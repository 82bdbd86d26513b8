#!/usr/bin/env bash
# Repose against LAMMPS on scenario 1 (the lift phase of the paper's AOR test, about 3,000 disks
# of 20-100 um): the same disks, stiffnesses, friction, rolling resistance, damping, time step and
# step count, one core each, run after one another; prints both particle-steps per second and the
# ratio. Needs Debian's lammps package (apt-get install lammps) and build/bench/peer_lift.
#
#   bash bench/peers/lammps_lift.sh [STEPS] [REPEATS]     # default 20000 steps, 3 repeats
set -euo pipefail
cd "$(dirname "$0")/../.."
steps=${1:-20000}
repeats=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
command -v lmp > /dev/null || { echo "LAMMPS (lmp) not found: apt-get install lammps" >&2; exit 2; }
repose_rates=() lammps_rates=()
for k in $(seq "$repeats"); do
  line=$(taskset -c 0 build/bench/peer_lift "$work" "$steps")
  echo "$line"
  repose_rates+=("$(echo "$line" | sed -E 's/.*: ([0-9.e+]+) particle-steps\/s/\1/')")
  loop=$(cd "$work" && taskset -c 0 lmp -in in.lift -log none 2>&1 | grep "Loop time")
  echo "lammps: $loop"
  atoms=$(echo "$loop" | sed -E 's/.* with ([0-9]+) atoms/\1/')
  seconds=$(echo "$loop" | sed -E 's/Loop time of ([0-9.e+-]+) on.*/\1/')
  lammps_rates+=("$(awk -v n="$atoms" -v s="$steps" -v t="$seconds" 'BEGIN { printf "%.4g", n * s / t }')")
done
median() { printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
r=$(median "${repose_rates[@]}")
l=$(median "${lammps_rates[@]}")
awk -v r="$r" -v l="$l" -v n="$repeats" 'BEGIN {
  printf "median of %d: Repose %.4g, LAMMPS %.4g particle-steps/s; Repose / LAMMPS = %.2f\n", n, r, l, r / l }'
