#!/usr/bin/env bash
# Write failures: a results directory that cannot be created, and a disk that fills up in the
# middle of a study (simulated with a file-size limit, RLIMIT_FSIZE, since CI runs as root where
# permissions do not stop writes): one clear error, exit code 1, the results written before kept
# intact, and the study completes to the same runs.csv once writing works again.
set -euo pipefail
repose=$1 source=$2 work=$3
design=$source/tests/data/tiny_study.toml
rm -rf "$work"
mkdir -p "$work"
"$repose" run "$design" --jobs 2 --out "$work/reference" --quiet > /dev/null

# A directory below a regular file cannot be created.
touch "$work/plain_file"
code=0
"$repose" run "$design" --out "$work/plain_file/study" --quiet > /dev/null 2> "$work/err1" || code=$?
[ "$code" -eq 1 ] || { echo "unwritable directory: expected exit code 1, got $code"; exit 1; }
grep -q "cannot create the results directory $work/plain_file/study" "$work/err1" ||
  { echo "unwritable directory: unclear error:"; cat "$work/err1"; exit 1; }
[ "$(grep -c . "$work/err1")" -le 2 ] || { echo "more than one error:"; cat "$work/err1"; exit 1; }

# A full disk: a finished study loses three jobs, then is resumed where no file may grow past
# 2 KiB: the three job results (about 0.7 KiB each) are written, runs.csv (about 2.8 KiB) is not.
cp -r "$work/reference" "$work/full"
rm "$work/full/runs/run_0002_rep_01.csv" "$work/full/runs/run_0003_rep_02.csv" \
  "$work/full/runs/run_0004_rep_01.csv"
before=$(cat "$work/full/runs.csv")
code=0
(
  trap '' XFSZ  # write(2) then fails with EFBIG instead of the process being killed
  ulimit -f 2
  exec "$repose" run "$design" --jobs 2 --out "$work/full" --quiet
) > /dev/null 2> "$work/err2" || code=$?
[ "$code" -eq 1 ] || { echo "full disk: expected exit code 1, got $code"; cat "$work/err2"; exit 1; }
grep -q "cannot write $work/full/runs.csv: write: File too large" "$work/err2" ||
  { echo "full disk: unclear error:"; cat "$work/err2"; exit 1; }
[ "$before" = "$(cat "$work/full/runs.csv")" ] || { echo "full disk: runs.csv was changed"; exit 1; }
[ "$(ls "$work/full/runs" | grep -c '\.csv$')" -eq 8 ] || { echo "full disk: jobs lost"; exit 1; }
if ls "$work/full/runs" | grep -q '\.tmp'; then echo "full disk: temporary files left"; exit 1; fi
"$repose" run "$design" --jobs 2 --out "$work/full" --quiet > /dev/null
cmp "$work/reference/runs.csv" "$work/full/runs.csv"
echo "write failures: clear errors, nothing lost, the resumed study equals the reference"
