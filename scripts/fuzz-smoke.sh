#!/usr/bin/env bash
# The fuzz smoke run: builds the fuzz preset (clang and libFuzzer, packages-fuzz.txt) and runs
# each target for a short seeded run on its seed corpus. Exits non-zero when a target finds a
# crash, a leak, a timeout or too much memory; what it found is kept in build-fuzz/fuzz/run/TARGET/found.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/setup.sh packages-fuzz.txt
nice cmake --preset fuzz
nice cmake --build --preset fuzz

bin=build-fuzz/fuzz
# New inputs go to the first folder (run/TARGET/corpus). A fixed number of runs from a fixed seed,
# so that a run here repeats in CI; the time cap only guards a slow machine.
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
smoke() {
  local name=$1 runs=$2 max_len=$3
  shift 3
  local dir=$bin/run/$name
  rm -rf "$dir" && mkdir -p "$dir/corpus" "$dir/found"
  local result=nothing began=$SECONDS
  if ! "$bin/$name" -seed=1 -runs="$runs" -max_total_time=90 -max_len="$max_len" -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$PWD/$dir/found/" \
      "$dir/corpus" "$@" >"$dir/log.txt" 2>&1; then
    result="a problem: $(ls "$dir/found" | tr '\n' ' ')(see $dir/log.txt)"
    status=1
  fi
  local execs
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log.txt")
  echo "fuzz-smoke: $name: ${execs:-?} executions in $((SECONDS - began)) s, found $result"
}
smoke scene_fuzzer 800000 4096 -dict=fuzz/scene.dict "$bin/corpus/scene" fuzz/seeds/scene
smoke lesson_fuzzer 12000 65536 "$bin/corpus/lesson"
smoke cli_fuzzer 10000 1024 -close_fd_mask=3 "$bin/corpus/cli"
exit $status
