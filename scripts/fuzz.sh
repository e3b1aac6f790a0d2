#!/usr/bin/env bash
# Runs the libFuzzer targets (tests/fuzz/) for SECONDS each (default 60) on copies of their
# committed seed corpora, in the clang ASan + UBSan build (build-asan, configured here if
# needed). Usage: bash scripts/fuzz.sh [SECONDS] [TARGET...]   (targets: bvh space cli)
# A crash, leak, timeout or over-limit allocation stops that target, leaves its input in
# build-asan/fuzz/artifacts/TARGET/, and makes the script exit 1 after the others ran.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(bvh space cli)
build="${MANIMO_ASAN_BUILD_DIR:-$root/build-asan}"

bash "$root/scripts/sanitize_configure.sh" "$build"
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=()
for t in "${targets[@]}"; do
  work="$build/fuzz/corpus/$t"
  artifacts="$build/fuzz/artifacts/$t"
  mkdir -p "$work" "$artifacts"
  echo "fuzz: $t for ${seconds} s (seeds: tests/fuzz/corpus/$t, $(ls "$root/tests/fuzz/corpus/$t" | wc -l) files)"
  # Per input: 5 s and 2 GB under the sanitizers (the release limits are 2 s and 1 GB).
  if ! "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$artifacts/" "$work" "$root/tests/fuzz/corpus/$t" \
      > "$build/fuzz/$t.log" 2>&1; then
    failed+=("$t")
    tail -n 40 "$build/fuzz/$t.log"
  fi
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$build/fuzz/$t.log" | tr '\n' ' '
  echo
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (inputs in $build/fuzz/artifacts/)" >&2
  exit 1
fi
echo "fuzz: all targets ran ${seconds} s without a finding"
