#!/usr/bin/env bash
# Runs the libFuzzer targets (tests/fuzz/) for SECONDS each (default 60), one after another,
# on a working corpus grown from their committed seeds, in the clang ASan + UBSan + libFuzzer
# build (build-fuzz/, configured by scripts/sanitize_configure.sh).
# Usage: bash scripts/fuzz.sh [SECONDS] [TARGET...]   (targets: bvh space cli)
# A crash, leak, sanitizer report, timeout or over-limit allocation stops that target,
# leaves its input in build-fuzz/fuzz/artifacts/TARGET/, and makes the script exit 1 after
# the others ran. Reproduce one: build-fuzz/tests/fuzz/fuzz_TARGET FILE
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(bvh space cli)
for t in "${targets[@]}"; do
  case "$t" in bvh | space | cli) ;; *) echo "fuzz: no target '$t' (bvh, space, cli)" >&2; exit 2 ;; esac
done
build="${MANIMO_FUZZ_BUILD_DIR:-$root/build-fuzz}"

bash "$root/scripts/install-deps.sh"
bash "$root/scripts/sanitize_configure.sh" fuzz "$build"
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=()
for t in "${targets[@]}"; do
  work="$build/fuzz/corpus/$t"
  artifacts="$build/fuzz/artifacts/$t"
  mkdir -p "$work" "$artifacts"
  echo "fuzz: $t for ${seconds} s (seeds: tests/fuzz/corpus/$t, $(ls "$root/tests/fuzz/corpus/$t" | wc -l) files)"
  # Per input: 30 s and 2 GB. The release limits are 2 s and 1 GB, but this build runs 2-3
  # times slower under the sanitizers and on a shared machine a slow second is not a finding
  # (a 5 s limit stopped a run on an input that takes 0.13 s of CPU); a real hang still
  # stops the run, and the slowest inputs are checked against 2 s with the release binary
  # (scripts/audit_inputs.sh).
  if ! "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$artifacts/" "$work" "$root/tests/fuzz/corpus/$t" \
      > "$build/fuzz/$t.log" 2>&1; then
    failed+=("$t")
    tail -n 40 "$build/fuzz/$t.log"
  fi
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb|^stat::new_units_added' \
    "$build/fuzz/$t.log" | tr '\n' ' '
  echo
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (inputs in $build/fuzz/artifacts/)" >&2
  exit 1
fi
echo "fuzz: all targets ran ${seconds} s without a finding"
