#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for a bounded time on its corpus, after
# replaying every saved crash case (regressions/<target>/). Usage:
#   run_fuzz.sh SRC_DIR BUILD_DIR SECONDS_PER_TARGET
# The long run (documented in docs/fuzzing.md) is the same script with a larger budget.
set -euo pipefail
src=$1; build=$2; secs=${3:-12}
here="$src/tests/fuzz"
CXX=$(command -v clang++-14 || command -v clang++ || true)
[ -n "$CXX" ] || { echo "run_fuzz: clang++ not found (scripts/install-deps.sh installs it)"; exit 1; }
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j "$(nproc)" >/dev/null
# Third-party leaks only, each explained in the file.
export LSAN_OPTIONS="suppressions=$here/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
status=0
for bin in "$build"/fuzz_*; do
  [ -x "$bin" ] || continue
  name=$(basename "$bin"); target=${name#fuzz_}
  corpus="$here/corpus/$target"; regress="$here/regressions/$target"
  work="$build/corpus-$target"; mkdir -p "$work"
  if compgen -G "$regress/*" >/dev/null; then
    echo "run_fuzz: $name replaying $(ls "$regress" | wc -l) regression case(s)"
    "$bin" -runs=0 "$regress"/* >"$build/$name.regress.log" 2>&1 || { echo "run_fuzz: $name regression FAILED"; tail -30 "$build/$name.regress.log"; status=1; }
  fi
  # Inputs long enough to reach the depth limits (60,000-level JSON is ~120 KB, a 10,000-deep
  # glTF node chain ~150 KB) and to hold the SPK seed kernel.
  case $target in
    scenario|model|mesh) max_len=262144 ;;
    spk) max_len=65536 ;;
    *) max_len=16384 ;;
  esac
  echo "run_fuzz: $name for ${secs}s (max_len $max_len)"
  if ! "$bin" -max_total_time="$secs" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$build/$name-" "$work" "$corpus" >"$build/$name.log" 2>&1; then
    echo "run_fuzz: $name found a crash:"; tail -40 "$build/$name.log"; status=1
  else
    execs=$(grep -E "stat::number_of_executed_units" "$build/$name.log" | awk '{print $2}')
    echo "run_fuzz: $name: ${execs:-?} executions in ${secs}s, $(grep -E "cov:" "$build/$name.log" | tail -1 | grep -oE "cov: [0-9]+ ft: [0-9]+")"
  fi
done
exit $status
