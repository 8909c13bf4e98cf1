#!/usr/bin/env bash
# Fuzz the input readers with libFuzzer (clang, AddressSanitizer + UBSan): configure a clang build
# in build-fuzz with BEVELRIG_FUZZ=ON, build the harnesses of tests/fuzz, and run each for SECONDS
# (default 20) on a copy of its seed corpus tests/fuzz/corpus/<harness>/ (the repository is not
# modified). Fails (exit 1) on any crash, sanitizer report, leak, timeout or out-of-memory, and
# prints the reproducer's path and the command that replays it.
#
#   tools/run-fuzz.sh [SECONDS]          every harness, SECONDS each
#   FUZZ_ONLY=fuzz_set tools/run-fuzz.sh 600     one harness
#   FUZZ_KEEP=DIR tools/run-fuzz.sh 600  keep the grown corpora in DIR/<harness>/
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-20}
if ! [[ $secs =~ ^[0-9]+$ ]] || [ "$secs" -lt 1 ]; then
  echo "usage: tools/run-fuzz.sh [SECONDS]   (SECONDS a positive integer, default 20)" >&2
  exit 2
fi
command -v clang >/dev/null || { echo "run-fuzz: clang not found (bash tools/install-deps.sh)" >&2; exit 2; }

dir=build-fuzz
# warnings are not errors here: this step looks for crashes (run-tests.sh holds the -Werror builds;
# clang -Wall -Wextra was clean when this was written)
harnesses=(${FUZZ_ONLY:-fuzz_scene fuzz_set fuzz_bump fuzz_deviation fuzz_pattern fuzz_shard})
echo "== fuzz build ($dir, clang)"
cmake -S . -B "$dir" -DCMAKE_C_COMPILER=clang -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBEVELRIG_FUZZ=ON \
  -DBEVELRIG_SANITIZE=OFF -DBEVELRIG_WERROR=OFF -DBEVELRIG_BUILD_TESTS=OFF -DBEVELRIG_BUILD_BENCH=OFF \
  >/dev/null
cmake --build "$dir" -j"$(nproc)" --target fuzz >/dev/null

work=$(mktemp -d "${TMPDIR:-/tmp}/bevelrig-fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
art=$PWD/$dir/fuzz-artifacts # crash reproducers stay here after the run
fail=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for h in "${harnesses[@]}"; do
  case $h in
    fuzz_scene | fuzz_set) dict=tests/fuzz/scene.dict ;;
    fuzz_bump) dict=tests/fuzz/bump.dict ;;
    fuzz_deviation) dict=tests/fuzz/deviation.dict ;;
    fuzz_pattern) dict=tests/fuzz/pattern.dict ;;
    fuzz_shard) dict=tests/fuzz/shard.dict ;;
    *) echo "run-fuzz: unknown harness $h" >&2; exit 2 ;;
  esac
  mkdir -p "$work/$h" "$art/$h"
  cp tests/fuzz/corpus/"$h"/* "$work/$h"/
  log=$work/$h.log
  echo "== $h: ${secs} s"
  set +e
  "$dir/tests/fuzz/$h" "$work/$h" -dict="$dict" -max_total_time="$secs" -rss_limit_mb=2048 \
    -timeout=10 -artifact_prefix="$art/$h/" -print_final_stats=1 >"$log" 2>&1
  rc=$?
  set -e
  grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 || true
  if [ "$rc" != 0 ]; then
    fail=1
    echo "FAIL: $h exited with $rc; the end of its log:"
    tail -n 60 "$log"
    repro=$(grep -oE "Test unit written to [^ ]+" "$log" | tail -1 | sed 's/Test unit written to //')
    if [ -n "$repro" ]; then
      echo "reproducer: $repro"
      echo "replay:     $dir/tests/fuzz/$h $repro"
    fi
  fi
  if [ -n "${FUZZ_KEEP:-}" ]; then
    mkdir -p "$FUZZ_KEEP/$h"
    cp "$work/$h"/* "$FUZZ_KEEP/$h"/
  fi
done
[ "$fail" = 0 ] && echo "== fuzz: no crash in ${#harnesses[@]} harnesses"
exit "$fail"
