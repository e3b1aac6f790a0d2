#!/usr/bin/env bash
# Builds and runs Manimo's benchmarks with their references and prints one table
# (bench/bench_table.py). Options:
#   --update-doc      also replace the table in docs/PERFORMANCE.md
#   --quick           1 repetition instead of 3 (a fast look, noisier)
# Environment: MANIMO_BUILD_DIR (default build/), MANIMO_BENCH_OUT (results folder, default
# BUILD/bench-results), MANIMO_BANDAI_DIR (default ../shared/data/bandai), BENCH_FRAMES (300),
# SWISS_SIZES (swiss-roll sizes for the ISOMAP comparison, default 500,1000,2000,4000),
# MANIMO_EDITOR_EXE (the manimo whose --bench-frames is timed; default BUILD/manimo).
# Without the Bandai data, the benchmarks that need it say so and their rows read "skipped".
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MANIMO_BUILD_DIR:-$root/build}"
out="${MANIMO_BENCH_OUT:-$build/bench-results}"
bandai="${MANIMO_BANDAI_DIR:-$root/../shared/data/bandai}"
reps=3
update_doc=""
for a in "$@"; do
  case "$a" in
    --update-doc) update_doc="$root/docs/PERFORMANCE.md" ;;
    --quick) reps=1 ;;
    *) echo "bench.sh: unknown option '$a' (use --update-doc, --quick)" >&2; exit 2 ;;
  esac
done

# Debian's python3-sklearn is under /usr/bin/python3, which may not be first on PATH.
py=python3
for p in /usr/bin/python3 python3; do
  if "$p" -c 'import sklearn, scipy, numpy' 2>/dev/null; then py="$p"; break; fi
done

MANIMO_BUILD_DIR="$build" bash "$root/scripts/build.sh" --target manimo manimo_bench
rm -rf "$out" && mkdir -p "$out"
load() { cut -d' ' -f1-3 /proc/loadavg; }
load_before="$(load)"

echo "== manimo_bench (Google Benchmark, $reps repetitions, medians)" >&2
MANIMO_BENCH_OUT="$out" MANIMO_BANDAI_DIR="$bandai" "$build/bench/manimo_bench" \
  --benchmark_repetitions="$reps" --benchmark_report_aggregates_only="$([ "$reps" -gt 1 ] && echo true || echo false)" \
  --benchmark_out="$out/manimo_bench.json" --benchmark_out_format=json >&2

echo "== Python references ($py)" >&2
"$py" "$root/bench/sklearn_reference.py" "$out" >"$out/reference.json" || cat "$out/reference.json" >&2

echo "== ISOMAP on swiss rolls: manimo embed --from-distances beside scikit-learn ($py)" >&2
"$py" "$root/bench/swiss_roll.py" "$build/manimo" "$out/swiss" --sizes "${SWISS_SIZES:-500,1000,2000,4000}" \
  >"$out/swiss_roll.json" || cat "$out/swiss_roll.json" >&2
rm -f "$out"/swiss/*.npy  # up to 128 MB each

echo "== manimo build, 35 Bandai walks, --samples 2000" >&2
walks=()
[ -d "$bandai" ] && walks=("$bandai"/dataset-2_walk_*.bvh)
if [ "${#walks[@]}" -gt 0 ] && [ -e "${walks[0]}" ]; then
  "$py" "$root/bench/time_command.py" --repeat "$reps" -- \
    "$build/manimo" build "${walks[@]}" -o "$out/walks.space" --samples 2000 >"$out/cli_build.json" || true
else
  echo "{\"skipped\": \"SKIPPED: $bandai is absent; the build benchmark needs the 35 Bandai walks\"}" >"$out/cli_build.json"
fi

echo "== editor frame time" >&2
frames="${BENCH_FRAMES:-300}"
editor="${MANIMO_EDITOR_EXE:-$build/manimo}"
if ! grep -qa -- '--bench-frames' "$editor"; then
  echo "skipped: $editor has no --bench-frames option (an editor built without it)" >"$out/editor_frames.txt"
elif ! command -v xvfb-run >/dev/null; then
  echo "skipped: xvfb-run is not installed" >"$out/editor_frames.txt"
else
  : >"$out/editor_frames.txt"
  : >"$out/editor_frames_step.txt"
  : >"$out/editor_frames_build.txt"
  for _ in $(seq "$reps"); do
    xvfb-run -a -s "-screen 0 1280x800x24" "$editor" --bench-frames "$frames" >>"$out/editor_frames.txt" 2>&1 ||
      echo "skipped: $editor --bench-frames failed" >>"$out/editor_frames.txt"
    # Every frame renders the 3D view again (a 60 fps clip played at 60 Hz): issue 12's 5 ms line.
    xvfb-run -a -s "-screen 0 1280x800x24" "$editor" --bench-frames "$frames" --width 1280 --height 720 \
      --bench-step 0.0166667 >>"$out/editor_frames_step.txt" 2>&1 ||
      echo "skipped: $editor --bench-frames --bench-step failed" >>"$out/editor_frames_step.txt"
    # The same frames while a space builds on the worker thread.
    xvfb-run -a -s "-screen 0 1280x800x24" "$editor" --bench-frames "$frames" --bench-build \
      >>"$out/editor_frames_build.txt" 2>&1 ||
      echo "skipped: $editor --bench-frames --bench-build failed" >>"$out/editor_frames_build.txt"
  done
fi

commit="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
git -C "$root" diff --quiet HEAD -- . ':!docs/PERFORMANCE.md' 2>/dev/null || commit="$commit+uncommitted"
cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
cat >"$out/machine.json" <<JSON
{"date": "$(date -u '+%Y-%m-%d %H:%M UTC')", "cpu": "$cpu", "cores": $(nproc),
 "load_before": "$load_before", "load_after": "$(load)", "commit": "$commit",
 "editor": "$([ -n "${MANIMO_EDITOR_EXE:-}" ] && realpath --relative-to="$root" "$MANIMO_EDITOR_EXE")"}
JSON
if [ -n "$update_doc" ]; then
  "$py" "$root/bench/bench_table.py" "$out" --update-doc "$update_doc"
else
  "$py" "$root/bench/bench_table.py" "$out"
fi
