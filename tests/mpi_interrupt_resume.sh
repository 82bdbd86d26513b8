#!/usr/bin/env bash
# Interrupted on every rank and resumed with other rank counts (the MPI build):
#   1. mpirun -np 2, SIGTERM to both ranks (as Slurm's time limit sends it to every task) while
#      each runs a job: exit code 130, both jobs checkpointed (rank 1's written by rank 0);
#   2. mpirun -np 2 again: both jobs resume from those checkpoints (whichever rank takes them),
#      then SIGUSR1 to mpirun (Open MPI forwards it to the ranks; Slurm's --signal=B:USR1):
#      130 again, the jobs checkpointed later in simulated time than they resumed from;
#   3. a local run (no mpirun) resumes them and is stopped by SIGUSR1 too;
#   4. mpirun -np 1 resumes and finishes the study.
# runs.csv must be byte-identical to an uninterrupted local run's; ranks.csv and stderr must say
# which jobs each session resumed from which checkpoint time (the time each checkpoint file
# holds, and the one the session before reported when it stopped them).
set -euo pipefail
mpiexec=$1 flags=$2 repose=$3 source=$4 work=$5
design=$source/tests/data/long_study.toml
rm -rf "$work"
mkdir -p "$work"
read -r -a mpiflags <<< "$flags"
dir=$work/study
"$repose" run "$design" --jobs 2 --out "$work/reference" --quiet > /dev/null

checkpoints() { ls "$dir/runs" 2> /dev/null | grep -c '\.checkpoint$' || true; }
# "JOB@T" for each checkpoint file (T: its simulated time, %.6f as ranks.csv writes it), sorted.
checkpoint_notes() {
  local f t
  for f in "$dir"/runs/*.checkpoint; do
    t=$(grep -a -m1 '^time_s ' "$f" | cut -d' ' -f2)
    printf '%s@%.6f\n' "$(basename "$f" .checkpoint)" "$t"
  done | sort
}
# Column C of ranks.csv (4 resumed, 5 checkpointed), every rank's notes, one a line, sorted.
ranks_notes() { tail -n +2 "$dir/ranks.csv" | cut -d, -f"$1" | tr ' ' '\n' | sed '/^$/d' | sort; }
fail() { echo "$*"; exit 1; }
# The repose processes mpirun $1 started (its children; from /proc, without procps).
ranks_of() {
  local stat pid comm state ppid rest
  for stat in /proc/[0-9]*/stat; do
    read -r pid comm state ppid rest < "$stat" 2> /dev/null || continue
    if [ "$ppid" = "$1" ] && [ "$comm" = "(repose)" ]; then echo "$pid"; fi
  done
}
# Waits (up to 5 minutes) until the test in $1 holds while process $2 runs.
wait_until() {
  local tries=0
  until eval "$1"; do
    kill -0 "$2" 2> /dev/null || fail "the run ended before: $1"
    sleep 0.05
    tries=$((tries + 1))
    [ "$tries" -lt 6000 ] || fail "timed out waiting for: $1"
  done
}
# Both checkpoints rewritten since the marker file (each job has gone on from where it resumed).
both_rewritten() { [ "$(find "$dir/runs" -name '*.checkpoint' -newer "$work/marker" | wc -l)" -ge 2 ]; }
# Waits for process $1 and checks its exit code is 130 (interrupted, resumable).
expect_interrupted() {
  local code=0
  wait "$1" || code=$?
  [ "$code" -eq 130 ] || { cat "$work/$2.err"; fail "$2: exit code $code, expected 130"; }
}
# The jobs resumed now (ranks.csv, and the "resumes from its checkpoint" lines of stderr) are those
# the session before stopped, at the same simulated times, and none started again.
check_resumed() {
  local session=$1 expected=$2 said
  said=$(sed -n 's/^\(run_[0-9_rep]*\) resumes from its checkpoint.*t = \([0-9.]*\) s.*/\1@\2/p' \
    "$work/$session.err" | sort)
  [ "$said" = "$expected" ] || fail "$session resumed (stderr) '$said', expected '$expected'"
  if [ -f "$dir/ranks.csv" ] && [ "$session" != local ]; then
    [ "$(ranks_notes 4)" = "$expected" ] ||
      fail "$session resumed (ranks.csv) '$(ranks_notes 4)', expected '$expected'"
  fi
  if grep -q "starts again" "$work/$session.err"; then fail "$session restarted a job"; fi
}
# Each job checkpointed later in simulated time than the checkpoint it resumed from.
check_later() {
  local before=$1 after=$2 job t0 t1
  while IFS=@ read -r job t0; do
    t1=$(sed -n "s/^$job@//p" <<< "$after")
    [ -n "$t1" ] || continue
    awk -v a="$t0" -v b="$t1" 'BEGIN { exit !(b > a) }' ||
      fail "$job: checkpointed at t = $t1 s after resuming from t = $t0 s"
  done <<< "$before"
}

# 1. mpirun -np 2, SIGTERM to both ranks once each runs a job with a checkpoint.
"$mpiexec" "${mpiflags[@]}" -np 2 "$repose" run "$design" --jobs 1 --out "$dir" \
  --checkpoint-every 0.2 > "$work/first.out" 2> "$work/first.err" &
pid=$!
wait_until '[ "$(checkpoints)" -ge 2 ]' "$pid"
mapfile -t ranks < <(ranks_of "$pid")
[ "${#ranks[@]}" -eq 2 ] || fail "expected 2 ranks under mpirun, found ${#ranks[@]}"
kill -TERM "${ranks[@]}"
expect_interrupted "$pid" first
[ "$(checkpoints)" -eq 2 ] || fail "SIGTERM: $(checkpoints) checkpoints, expected 2"
first=$(checkpoint_notes)
[ "$(ranks_notes 5)" = "$first" ] ||
  fail "SIGTERM: ranks.csv says checkpointed '$(ranks_notes 5)', the files hold '$first'"
grep -q " stopped on rank 1, checkpointed at t = " "$work/first.err" ||
  fail "SIGTERM: rank 1's job was not checkpointed: $(cat "$work/first.err")"
echo "SIGTERM on both ranks: exit code 130, checkpointed $(echo $first)"

# 2. mpirun -np 2 resumes both jobs; SIGUSR1 to mpirun once both have checkpointed again.
touch "$work/marker"
"$mpiexec" "${mpiflags[@]}" -np 2 "$repose" run "$design" --jobs 1 --out "$dir" \
  --checkpoint-every 0.2 > "$work/second.out" 2> "$work/second.err" &
pid=$!
wait_until both_rewritten "$pid"
kill -USR1 "$pid"
expect_interrupted "$pid" second
check_resumed second "$first"
second=$(checkpoint_notes)
[ "$(ranks_notes 5)" = "$second" ] ||
  fail "SIGUSR1: ranks.csv says checkpointed '$(ranks_notes 5)', the files hold '$second'"
check_later "$first" "$second"
echo "-np 2 resumed $(echo $first); SIGUSR1 to mpirun: checkpointed $(echo $second)"

# 3. A local run resumes them; SIGUSR1 stops it too.
touch "$work/marker"
"$repose" run "$design" --jobs 2 --out "$dir" --checkpoint-every 0.2 > "$work/local.out" \
  2> "$work/local.err" &
pid=$!
wait_until both_rewritten "$pid"
kill -USR1 "$pid"
expect_interrupted "$pid" local
check_resumed local "$second"
third=$(checkpoint_notes)
check_later "$second" "$third"
echo "local run resumed $(echo $second); SIGUSR1: checkpointed $(echo $third)"

# 4. mpirun -np 1 resumes and finishes.
code=0
"$mpiexec" "${mpiflags[@]}" -np 1 "$repose" run "$design" --jobs 2 --out "$dir" \
  > "$work/last.out" 2> "$work/last.err" || code=$?
[ "$code" -eq 0 ] || { cat "$work/last.err"; fail "-np 1: exit code $code"; }
check_resumed last "$third"
cmp "$work/reference/runs.csv" "$dir/runs.csv"
[ "$(checkpoints)" -eq 0 ] || fail "checkpoints left after the study ended"
echo "-np 1 resumed $(echo $third) and finished: runs.csv equals the uninterrupted run's"
