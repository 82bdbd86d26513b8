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
source bench/peers/peer_common.sh
repose_rates=() lammps_rates=()
for k in $(seq "$repeats"); do
  line=$(taskset -c 0 build/bench/peer_lift "$work" "$steps")
  echo "$line"
  repose_rates+=("$(repose_rate "$line")")
  read -r atoms seconds < <(run_lammps "$work" in.lift)
  lammps_rates+=("$(awk -v n="$atoms" -v s="$steps" -v t="$seconds" 'BEGIN { printf "%.4g", n * s / t }')")
done
r=$(median "${repose_rates[@]}")
l=$(median "${lammps_rates[@]}")
awk -v r="$r" -v l="$l" -v n="$repeats" 'BEGIN {
  printf "median of %d: Repose %.4g, LAMMPS %.4g particle-steps/s; Repose / LAMMPS = %.2f\n", n, r, l, r / l }'
