#!/usr/bin/env bash
# The first-use tour, scripted with real mouse and keyboard events (xdotool) on a real
# editor window: eight screenshots written to OUT_DIR (docs/tour/ when run by hand) and
# shown in docs/editor.md. Each step waits for the editor's --log line, not for a fixed time.
# Usage (under an X server): gui_test_tour.sh MANIMO GUI_PNG_CHECK WORK_DIR OUT_DIR BANDAI_DIR ASSETS
set -euo pipefail
manimo="$1" check="$2" work="$3" shots="$4" bandai="$5" assets="$6"
rm -rf "$work" && mkdir -p "$work" "$shots"
export XDG_CONFIG_HOME="$work/config" XDG_CACHE_HOME="$work/cache"
cd "$work"  # F12 writes its screenshots here
pid=""
stop() { [ -n "$pid" ] && { kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; }; pid=""; }
trap stop EXIT
wait_log() {  # PATTERN [TENTHS]: waits until the log has a line matching PATTERN
  for _ in $(seq 1 "${2:-300}"); do grep -Eq "$1" "$log" 2>/dev/null && return 0; sleep 0.1; done
  echo "no log line matching '$1'; log was:"; cat "$log"; cat "$log.err" 2>/dev/null; exit 1
}
start() {  # W H [ARGS...]: a fresh editor session with its own log
  local w="$1" h="$2"; shift 2
  stop
  log="$work/session$((++session)).log"
  "$manimo" --log --width "$w" --height "$h" "$@" >"$log" 2>"$log.err" &
  pid=$!
  wid=$(timeout 60 xdotool search --sync --onlyvisible --name '^Manimo' | head -1) || {
    echo "no editor window appeared"; cat "$log.err"; exit 1; }
}
key() {  # KEY...: held 0.25 s, as a person presses it (ImGui samples keys once a frame)
  xdotool keydown --window "$wid" "$@"; sleep 0.25; xdotool keyup --window "$wid" "$@"
}
click() {  # X Y BUTTON
  xdotool mousemove --window "$wid" "$1" "$2"; sleep 0.2
  xdotool mousedown --window "$wid" "$3"; sleep 0.25; xdotool mouseup --window "$wid" "$3"
}
shot() {  # NAME: F12, then the PNG the editor wrote is copied to OUT_DIR/NAME.png
  local n; n=$(grep -c "^screenshot path=" "$log" || true)
  xdotool mousemove --window "$wid" 5 5
  key F12
  for _ in $(seq 1 100); do
    [ "$(grep -c "^screenshot path=" "$log" || true)" -gt "$n" ] && break; sleep 0.1; done
  local path; path=$(grep "^screenshot path=" "$log" | tail -1 | sed 's/^screenshot path=//')
  [ -n "$path" ] || { echo "F12 wrote no screenshot for $1"; cat "$log"; exit 1; }
  case "$path" in /*) ;; *) path="$work/$path" ;; esac
  cp "$path" "$shots/$1.png"
  echo "$1: $shots/$1.png"
}
session=0

# 1. First start: the demo library opens with the hint in the view.
start 1280 720
wait_log '^ready spaces=3 ' 1200
sleep 0.5
shot 1-first-start
# 2. A click in the plot synthesises and plays.
click 300 300 1
wait_log '^synthesize '
sleep 0.7
shot 2-click
# 3. A drag keeps synthesising.
before=$(grep -c '^synthesize ' "$log")
xdotool mousemove --window "$wid" 300 300 mousedown --window "$wid" 1
for x in $(seq 305 5 380); do xdotool mousemove --window "$wid" "$x" $((300 + (x - 300) / 3)); sleep 0.05; done
sleep 0.3
xdotool mouseup --window "$wid" 1
[ "$(grep -c '^synthesize ' "$log")" -gt "$before" ] || { echo "the drag did not synthesise"; exit 1; }
sleep 0.5
shot 3-drag
# 4. Right-click near a sample previews it beside the synthesis.
for y in $(seq 220 30 400); do
  for x in $(seq 100 40 500); do
    click "$x" "$y" 3
    grep -q '^preview ' "$log" && break 2
  done
done
grep -q '^preview ' "$log" || { echo "no right-click preview"; cat "$log"; exit 1; }
sleep 0.7
shot 4-preview
# 6. Export: Ctrl+E writes the synthesised motion.
key ctrl+e
wait_log '^export path='
sleep 0.3
shot 6-export
# 5. The Bandai walks: a space built from them (manimo build) opened in the editor.
if ls "$bandai"/dataset-2_walk_*.bvh >/dev/null 2>&1; then
  "$manimo" build "$bandai"/dataset-2_walk_*.bvh -o "$work/bandai-walks.space" --samples 300 \
    >"$work/bandai.json" 2>"$work/bandai.err" || { cat "$work/bandai.err"; exit 1; }
  start 1280 720 "$work/bandai-walks.space"
  wait_log '^open '
  sleep 1.5
  click 300 300 1
  wait_log '^synthesize '
  sleep 0.7
  shot 5-bandai-build
else
  echo "SKIPPED step 5: $bandai is absent"
fi
# 7. 800 x 600.
start 800 600
wait_log '^ready spaces=3 ' 1200
click 180 260 1
wait_log '^synthesize '
sleep 0.5
shot 7-800x600
# 8. A 3-D space: two axis selectors under the plot.
"$manimo" build "$assets/demo/walk" -o "$work/walk3d.space" --dims 3 --samples 200 \
  >/dev/null 2>"$work/walk3d.err" || { cat "$work/walk3d.err"; exit 1; }
start 1280 720 "$work/walk3d.space"
wait_log '^open '
sleep 1
click 300 300 1
wait_log '^synthesize '
sleep 0.5
shot 8-3d-space
stop
for f in "$shots"/*.png; do "$check" "$f" busy all 0 0 1 1 0.02 >/dev/null; done
echo "tour: $(ls "$shots"/*.png | wc -l) screenshots in $shots"
