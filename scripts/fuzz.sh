#!/usr/bin/env bash
# Fuzzes the input readers with libFuzzer (clang, ASan + UBSan): each target for FUZZ_SECONDS
# (default 60) from the shipped files and tests/fuzz_corpus/<target>/. A crash, a hang (10 s),
# more than 2 GiB, or a sanitizer report fails; the input is left in build-fuzz/artifacts/ and
# belongs in tests/fuzz_corpus/<target>/ once fixed. Needs clang and libclang-rt-14-dev.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-60}
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DREPOSE_FUZZ=ON -DREPOSE_BUILD_TESTS=OFF -DREPOSE_BUILD_BENCH=OFF > /dev/null
cmake --build build-fuzz --parallel "$(nproc)"
mkdir -p build-fuzz/artifacts
declare -A seeds=(
  [config]="designs/quick.toml designs/pa3200_base.toml designs/quickstart_base.toml designs/quick_calibration_base.toml tests/data/tiny_base.toml"
  [design]="designs/pa3200_l8.toml designs/quickstart.toml"
  [array_csv]=""
  [responses]="designs/pa3200_table8.csv"
  [checkpoint]=""
)
status=0
for target in config design array_csv responses checkpoint; do
  corpus=build-fuzz/corpus/$target
  mkdir -p "$corpus"
  cp tests/fuzz_corpus/$target/* "$corpus"/
  for f in ${seeds[$target]}; do cp "$f" "$corpus"/; done
  log=build-fuzz/fuzz_$target.log
  if ! build-fuzz/fuzz/fuzz_$target -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=4096 -print_final_stats=1 -artifact_prefix=build-fuzz/artifacts/${target}- \
      "$corpus" > "$log" 2>&1; then
    echo "fuzz_$target FAILED:"; grep -E "ERROR|SUMMARY|runtime error|Test unit written" "$log" || tail -30 "$log"
    status=1
  fi
  echo "fuzz_$target: $(grep -m1 -o 'Done [0-9]* runs in [0-9]* second(s)' "$log" || echo 'no summary')"
done
exit $status
