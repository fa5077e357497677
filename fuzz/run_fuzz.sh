#!/usr/bin/env bash
# Builds the deck fuzzer (fuzz/CMakeLists.txt, clang + libFuzzer + ASan/UBSan) into
# build/fuzz/obj when needed, replays the committed seed corpus fuzz/corpus/, then fuzzes for
# SECONDS (default 60) with the dictionary fuzz/deck.dict. Everything it writes stays under
# build/fuzz/: new corpus entries in build/fuzz/corpus/, crash, timeout and out-of-memory
# inputs in build/fuzz/crashes/, the full libFuzzer log in build/fuzz/fuzz.log; the committed
# corpus is only read. Exits non-zero when an input crashes (a bug: docs/building.md).
# usage: fuzz/run_fuzz.sh [seconds]        (the long campaign: fuzz/run_fuzz.sh 1800)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
# (0 would mean "no limit" to libFuzzer.)
case "$seconds" in ''|*[!0-9]*|0) echo "run_fuzz.sh: seconds must be a whole number >= 1, not '$seconds'" >&2; exit 2 ;; esac
out=build/fuzz
mkdir -p "$out/corpus" "$out/crashes"
if ! command -v clang++ > /dev/null || [ -z "$(clang++ -print-file-name=libclang_rt.fuzzer-x86_64.a 2>/dev/null | grep /)" ]; then
  echo "run_fuzz.sh: FAIL: needs clang++ with libFuzzer (Debian: apt-get install clang libclang-rt-14-dev)" >&2
  exit 1
fi

cmake -S fuzz -B "$out/obj" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ > "$out/configure.log" 2>&1 \
  || { cat "$out/configure.log" >&2; exit 1; }
cmake --build "$out/obj" -j"${PBXSHOCK_JOBS:-2}" > "$out/build.log" 2>&1 || { tail -50 "$out/build.log" >&2; exit 1; }
fuzzer=$out/obj/deck_fuzzer

# Leaks inside third-party libraries are suppressed as in the sanitize flavour.
export LSAN_OPTIONS=suppressions=$PWD/sanitize/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}

# 1. Every committed seed once: each must give an InputError or a valid RunConfig.
if ! "$fuzzer" fuzz/corpus/* > "$out/replay.log" 2>&1; then
  tail -60 "$out/replay.log" >&2
  echo "run_fuzz.sh: FAIL: a seed of fuzz/corpus crashes (log: $out/replay.log)"
  exit 1
fi
echo "run_fuzz.sh: corpus replay: $(ls fuzz/corpus | wc -l) seeds, no crash"

# 2. Timed fuzzing. New inputs go to the first corpus directory only (build/fuzz/corpus).
status=0
"$fuzzer" "$out/corpus" fuzz/corpus -dict=fuzz/deck.dict -max_total_time="$seconds" \
  -artifact_prefix="$out/crashes/" -timeout=10 -rss_limit_mb=4096 -max_len=8192 \
  -print_final_stats=1 > "$out/fuzz.log" 2>&1 || status=$?
# The last coverage line (#runs, cov:, ft:, corp:) and libFuzzer's final statistics.
grep -E '^#[0-9]+' "$out/fuzz.log" | tail -1 || true
grep -E '^stat::' "$out/fuzz.log" || true
if [ "$status" -ne 0 ]; then
  grep -n -m1 -E 'ERROR: |BUG: |deadly signal|==[0-9]+==' "$out/fuzz.log" >&2 || true
  tail -60 "$out/fuzz.log" >&2
  echo "run_fuzz.sh: FAIL: an input crashed while fuzzing; it is in $out/crashes/ (log: $out/fuzz.log, exit $status)"
  exit 1
fi
echo "run_fuzz.sh: PASS: ${seconds} s of fuzzing, no crash (corpus: $(ls "$out/corpus" | wc -l) entries in $out/corpus)"
