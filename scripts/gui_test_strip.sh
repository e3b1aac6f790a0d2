#!/usr/bin/env bash
# Real-window test: a real shift-drag (xdotool, through XTEST) across the plot of a running
# editor makes a strip: its --log output has `strip from=X,Y to=X,Y count=5`, and an F12
# screenshot shows the plot and the strip's skeletons side by side in the 3D view.
# Run under an X server (CTest wraps it in xvfb-run). Args: MANIMO GUI_PNG_CHECK OUT_DIR SOURCE_DIR
set -euo pipefail
manimo="$1" check="$2" out="$3" source="$4"
rm -rf "$out" && mkdir -p "$out/config"
cd "$out"  # F12 writes its screenshot into the current directory
export XDG_CONFIG_HOME="$out/config" XDG_CACHE_HOME="$out/cache"  # the user's stay untouched
space="$out/walk copy.space"
cp "$source/assets/demo/spaces/walk.space" "$space"
log="$out/strip.log"
"$manimo" --log --width 1280 --height 720 "$space" >"$log" 2>"$out/strip.err" &
pid=$!
stop() { kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; }
trap stop EXIT
wid=$(timeout 30 xdotool search --sync --onlyvisible --name '^Manimo' | head -1) || {
  echo "no editor window appeared"; cat "$out/strip.err"; exit 1; }
for _ in $(seq 1 100); do grep -q "^open " "$log" 2>/dev/null && break; sleep 0.2; done
sleep 1
# Shift held, the button pressed at one end of the line, moved in steps, released at the other.
for attempt in $(seq 1 5); do
  xdotool mousemove --window "$wid" 150 200 keydown --window "$wid" shift
  sleep 0.2
  xdotool mousedown 1
  for x in 190 230 270 310 350 390; do
    xdotool mousemove --window "$wid" "$x" $((200 + (x - 150) / 2))
    sleep 0.05
  done
  sleep 0.2
  xdotool mouseup 1
  sleep 0.2
  xdotool keyup --window "$wid" shift
  for _ in $(seq 1 30); do grep -q "^strip " "$log" && break 2; sleep 0.1; done
done
if ! grep -Eq '^strip from=[-+0-9.eE]+,[-+0-9.eE]+ to=[-+0-9.eE]+,[-+0-9.eE]+ count=5$' "$log"; then
  echo "no 'strip from=X,Y to=X,Y count=5' line after a shift-drag in the plot; log was:"
  cat "$log"; cat "$out/strip.err"; exit 1
fi
grep -E '^strip ' "$log" | head -1
if grep -q "^synthesize " "$log"; then
  echo "the shift-drag also synthesised single motions; log was:"; cat "$log"; exit 1
fi
sleep 0.5  # let the strip play a few frames
xdotool mousemove --window "$wid" 900 300 keydown --window "$wid" F12
sleep 0.3
xdotool keyup --window "$wid" F12
for _ in $(seq 1 50); do grep -q "^screenshot path=" "$log" && break; sleep 0.1; done
shot=$(grep -m1 "^screenshot path=" "$log" | sed 's/^screenshot path=//') || true
[ -n "$shot" ] || { echo "F12 did not log 'screenshot path=...'; log was:"; cat "$log"; exit 1; }
# Key 3 over the 3D view: the side view of the strip (the paper's Fig. 11), then F12 again.
sleep 1.1  # screenshots are named by the second: the next one gets its own name
xdotool mousemove --window "$wid" 900 300 key --window "$wid" 3
for _ in $(seq 1 30); do grep -q "^view side strip$" "$log" && break; sleep 0.1; done
grep -q "^view side strip$" "$log" || { echo "key 3 did not log 'view side strip'"; cat "$log"; exit 1; }
sleep 0.5
xdotool keydown --window "$wid" F12
sleep 0.3
xdotool keyup --window "$wid" F12
for _ in $(seq 1 50); do [ "$(grep -c "^screenshot path=" "$log")" -ge 2 ] && break; sleep 0.1; done
side=$(grep "^screenshot path=" "$log" | sed -n 2p | sed 's/^screenshot path=//') || true
[ -n "$side" ] || { echo "the second F12 did not log 'screenshot path=...'"; cat "$log"; exit 1; }
stop
trap - EXIT
case "$shot" in /*) ;; *) shot="$out/$shot" ;; esac
echo "F12 screenshot: $shot"
# The plot has points and the line; the 3D view shows orange skeletons across its width.
"$check" "$shot" size 1280 720 \
  busy plot 0.03 0.15 0.42 0.55 0.02 \
  hue skeletons 0.46 0.05 0.99 0.75 15 45 0.004
case "$side" in /*) ;; *) side="$out/$side" ;; esac
echo "F12 screenshot of the side view: $side"
"$check" "$side" size 1280 720 \
  hue skeletons 0.46 0.05 0.99 0.75 15 45 0.004
