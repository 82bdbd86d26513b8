# Shared by lammps_lift.sh and lammps_box.sh (sourced).

# The median of the arguments (numbers).
median() { printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }

# Runs LAMMPS on core 0 on input file IN in directory DIR, echoes its loop-time line (to stderr)
# and prints "ATOMS SECONDS" (the atoms and the wall time of the run's loop).
run_lammps() {
  local loop
  loop=$(cd "$1" && taskset -c 0 lmp -in "$2" -log none 2>&1 | grep "Loop time")
  echo "lammps: $loop" >&2
  echo "$(echo "$loop" | sed -E 's/.* with ([0-9]+) atoms/\1/')" \
    "$(echo "$loop" | sed -E 's/Loop time of ([0-9.e+-]+) on.*/\1/')"
}

# The particle-steps per second of a peer_lift / peer_box output line.
repose_rate() { echo "$1" | sed -E 's/.*: ([0-9.e+]+) particle-steps\/s.*/\1/'; }
# The nanoseconds per particle-step of the same line.
repose_ns() { echo "$1" | sed -E 's/.*, ([0-9.]+) ns$/\1/'; }
