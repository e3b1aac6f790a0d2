#!/usr/bin/env bash
# Real-window test: `cmake --install` into a temporary prefix, the build tree's copy of the
# assets out of reach, and the installed editor opens the demo library from its own
# share/manimo/assets (its --log names the files); MANIMO_ASSETS overrides that place.
# Run under an X server (CTest wraps it in xvfb-run). Args: BUILD_DIR OUT_DIR
set -euo pipefail
build="$1" out="$2"
rm -rf "$out" && mkdir -p "$out"
prefix="$out/prefix"
cmake --install "$build" --prefix "$prefix" >"$out/install.log"
[ -x "$prefix/bin/manimo" ] || { echo "no $prefix/bin/manimo after cmake --install"; exit 1; }
[ -d "$prefix/share/manimo/assets/demo" ] || { echo "no demo library under $prefix/share/manimo/assets"; exit 1; }
run_editor() {  # LOG [ENV...]: runs the installed editor until it logs `ready spaces=3`
  local log="$1"; shift
  mkdir -p "$out/config" "$out/cache"
  env "$@" XDG_CONFIG_HOME="$out/config" XDG_CACHE_HOME="$out/cache" \
    "$prefix/bin/manimo" --log --width 800 --height 600 >"$log" 2>"$log.err" &
  local pid=$!
  for _ in $(seq 1 600); do grep -q "^ready " "$log" 2>/dev/null && break; sleep 0.1; done
  kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true
  grep -q "^ready spaces=3 " "$log" || { echo "the installed editor did not log 'ready spaces=3':"; cat "$log" "$log.err"; exit 1; }
}
run_editor "$out/installed.log" -u MANIMO_ASSETS
grep -m1 "^open " "$out/installed.log"
grep -q "^open path=$prefix/share/manimo/assets/demo/" "$out/installed.log" || {
  echo "the installed editor did not open its own assets:"; cat "$out/installed.log"; exit 1; }
# The environment variable wins: a copy of the assets elsewhere.
cp -r "$prefix/share/manimo/assets" "$out/elsewhere"
rm -rf "$out/cache"
run_editor "$out/override.log" MANIMO_ASSETS="$out/elsewhere"
grep -q "^open path=$out/elsewhere/demo/" "$out/override.log" || {
  echo "MANIMO_ASSETS was not used:"; cat "$out/override.log"; exit 1; }
echo "installed editor opened $prefix/share/manimo/assets; MANIMO_ASSETS=$out/elsewhere honoured"
