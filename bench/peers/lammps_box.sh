#!/usr/bin/env bash
# Repose against LAMMPS on settling boxes of several sizes (the scaling target of the benchmark
# suite: cost per particle-step from 3,000 to 1,000,000 disks): the same disks, contact model,
# time step and steps in both codes (bench/peers/peer_box.cpp), one core each, run alternately;
# prints each code's nanoseconds per particle-step (median of the repeats), their ratio, and each
# code's cost relative to its own at the smallest size. Needs Debian's lammps package and
# build/bench/peer_box.
#
#   bash bench/peers/lammps_box.sh [REPEATS] [N:STEPS ...]
#       # default 3 repeats of 3000:2000 100000:400 1000000:200
set -euo pipefail
cd "$(dirname "$0")/../.."
repeats=${1:-3}
shift || true
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(3000:2000 100000:400 1000000:200)
command -v lmp > /dev/null || { echo "LAMMPS (lmp) not found: apt-get install lammps" >&2; exit 2; }
[ -x build/bench/peer_box ] || { echo "build/bench/peer_box not built" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source bench/peers/peer_common.sh
rows=()
for c in "${cases[@]}"; do
  n=${c%%:*} steps=${c##*:}
  repose_ns=() lammps_ns=()
  for k in $(seq "$repeats"); do
    line=$(taskset -c 0 build/bench/peer_box "$work" "$n" "$steps")
    echo "$line"
    repose_ns+=("$(repose_ns "$line")")
    read -r atoms seconds < <(run_lammps "$work" in.box)
    lammps_ns+=("$(awk -v n="$atoms" -v s="$steps" -v t="$seconds" 'BEGIN { printf "%.4g", t * 1e9 / (n * s) }')")
  done
  rows+=("$n $steps $(median "${repose_ns[@]}") $(median "${lammps_ns[@]}")")
done
printf '%s\n' "${rows[@]}" | awk -v reps="$repeats" '
  NR == 1 { r0 = $3; l0 = $4
            printf "medians of %d, ns per particle-step:\n", reps
            printf "%10s %7s %8s %8s %16s %17s %18s\n", "disks", "steps", "Repose", "LAMMPS",
                   "LAMMPS / Repose", "Repose vs first", "LAMMPS vs first" }
  { printf "%10d %7d %8.1f %8.1f %16.2f %17.2f %18.2f\n", $1, $2, $3, $4, $4 / $3, $3 / r0, $4 / l0 }'
