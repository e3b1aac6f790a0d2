#!/usr/bin/env bash
# Real-window test: keys tapped faster than a frame (xdotool key --delay 0: press and release
# in one event batch) still act. ImGui 1.86 reads key state once a frame, so before the key
# latch (app/platform/key_latch.h) a tapped Ctrl+O did nothing, the path typed next went to
# the plot's shortcuts, and a tapped Enter in the path field did not open it.
# Args: MANIMO WORK_DIR ASSETS_DIR
set -euo pipefail
manimo="$1" work="$2" assets="$3"
rm -rf "$work" && mkdir -p "$work/clips"
export XDG_CONFIG_HOME="$work/config" XDG_CACHE_HOME="$work/cache"
cp "$assets"/demo/walk/walk_normal_1.bvh "$assets"/demo/walk/walk_normal_2.bvh "$work/clips/"
cd "$work"
log="$work/keys.log"
"$manimo" --log --width 1280 --height 720 >"$log" 2>"$log.err" &
pid=$!
stop() { kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; }
trap stop EXIT
wid=$(timeout 60 xdotool search --sync --onlyvisible --name '^Manimo' | head -1) || {
  echo "no editor window appeared"; cat "$log.err"; exit 1; }
for _ in $(seq 1 1200); do grep -q '^ready ' "$log" && break; sleep 0.1; done
grep -q '^ready ' "$log" || { echo "the editor never logged ready"; cat "$log"; exit 1; }
sleep 0.5
tap() { xdotool key --window "$wid" --delay 0 "$@"; sleep 0.4; }
expect_open() {  # PATH: waits for its 'open path=' line
  for _ in $(seq 1 50); do grep -qxF "open path=$1" "$log" && return 0; sleep 0.1; done
  echo "no 'open path=$1' line: $2; log was:"; cat "$log"; exit 1
}
# 1. Ctrl+O tapped opens the file dialog with its field focused; the path and a tapped Enter open it.
xdotool mousemove --window "$wid" 300 300  # over the plot: its shortcuts must not take the typing
tap ctrl+o
# The dialog opens on the next frame; on a loaded machine (other builds sharing the 2 cores)
# a frame can take longer than tap's 0.4 s, and typing before it opened went to the plot.
sleep 1.2
xdotool type --window "$wid" --delay 30 "$work/clips/walk_normal_1.bvh"
sleep 0.3
tap Return
expect_open "$work/clips/walk_normal_1.bvh" "tapped Ctrl+O, typed a path, tapped Enter"
if grep -q '^pin \|nothing to pin' "$log"; then
  echo "the typed path reached the plot's shortcuts:"; cat "$log"; exit 1
fi
# 2. The Library tab's path field (it shows the path just opened): click it, select all
# (a tapped Ctrl+A), type, tap the keypad's Enter.
xdotool mousemove --window "$wid" 150 640 click 1
sleep 1.2  # the click's frame focuses the field (late on a loaded machine, as for Ctrl+O above)
tap ctrl+a
sleep 0.8  # and the next one selects all: typing earlier was inserted into the old path
xdotool type --window "$wid" --delay 30 "$work/clips"
sleep 0.3
tap KP_Enter
expect_open "$work/clips" "typed in the Library path field, tapped keypad Enter"
echo "tapped keys: Ctrl+O, Enter and keypad Enter acted"
