#!/usr/bin/env bash
# Sanitizer builds (CI stages):
#   bash scripts/sanitize.sh address   # ASan + UBSan (build-asan/): the unit tests, the command
#                                      # line's short tests and the runner's scenarios
#   bash scripts/sanitize.sh thread    # TSan (build-tsan/): the runner's thread-pool tests and
#                                      # the engine's threads (Threads.*)
# Any report fails (no recovery; leaks too). The sanitizers make the engine about 7 times
# slower, so the regular build alone runs: the AOR physics scenarios (AorScenario.*,
# Calibration.*: 190 s of test time normally); the command-line runs of whole studies and
# calibrations (cli.hertz_calibrate, cli.kill_and_resume, cli.aor_interrupt_and_resume) and of
# the documentation's examples (label docs), the same code as the short cli tests on more steps;
# the fuzz corpus replays (label fuzz: scripts/fuzz.sh runs those readers under ASan + UBSan
# itself). SANITIZE_ALL=1 builds and runs the whole suite. Run scripts/setup.sh first for the
# dependencies.
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:?usage: scripts/sanitize.sh address|thread}
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
case "$kind" in
  address)
    cmake -S . -B build-asan "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DREPOSE_LTO=ON -DREPOSE_SANITIZE=address,undefined -DREPOSE_BUILD_BENCH=OFF \
      -DREPOSE_WERROR="${REPOSE_WERROR:-OFF}" > /dev/null
    # Only what the tests below run: the calibration agreement and joint calibration executables
    # and the fuzz replayers are left out, each an instrumented link-time-optimised link of
    # minutes. shear_tests stays: its tests are discovered at build time, and an unbuilt one
    # would leave a shear_tests_NOT_BUILT test that fails.
    targets=()
    if [ "${SANITIZE_ALL:-0}" != 1 ]; then
      targets=(--target repose engine_tests study_tests scenario_tests shear_tests)
    else
      targets=(--target all slow_tests)
    fi
    cmake --build build-asan --parallel "$(nproc)" "${targets[@]}"
    cd build-asan
    if [ "${SANITIZE_ALL:-0}" = 1 ]; then
      ctest --output-on-failure --parallel "$(nproc)" --timeout 1800
    else
      ctest --output-on-failure --parallel "$(nproc)" --timeout 900 -LE 'scenario|docs|fuzz|slow' \
        -E '^cli[.](hertz_calibrate|kill_and_resume|aor_interrupt_and_resume)$'
      tests/scenario_tests --gtest_filter='StudyRunner.ManyShortJobs*:StudyRunner.ResumesAndRefusesAnotherStudysDirectory:StudyRunner.AFailedJob*:StudyRunner.ABlownUp*'
    fi
    ;;
  thread)
    cmake -S . -B build-tsan "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DREPOSE_LTO=ON -DREPOSE_SANITIZE=thread -DREPOSE_BUILD_BENCH=OFF \
      -DREPOSE_WERROR="${REPOSE_WERROR:-OFF}" > /dev/null
    cmake --build build-tsan --parallel "$(nproc)" --target scenario_tests engine_tests
    build-tsan/tests/engine_tests --gtest_filter='Threads.*'
    build-tsan/tests/scenario_tests \
      --gtest_filter='StudyRunner.ManyShortJobs*'
    ;;
  *)
    echo "unknown sanitizer '$kind': address or thread" >&2
    exit 2
    ;;
esac
