#!/usr/bin/env bash
# Real-window test: the editor draws its first frames on the demo library, writes a
# screenshot through its own --screenshot path, and the PNG shows the plot's points and, in
# the 3D view, the skeleton of the first clip the editor previews on opening a space (blue,
# render::kPreviewColor; the synthesised orange one is checked by gui_test_click.sh).
# Run under an X server (CTest wraps it in xvfb-run). Args: MANIMO GUI_PNG_CHECK OUT_DIR
set -euo pipefail
manimo="$1" check="$2" out="$3"
mkdir -p "$out"
png="$out/editor.png"
rm -f "$png"
mkdir -p "$out/config"
export XDG_CONFIG_HOME="$out/config"  # leave the user's settings alone
rm -rf "$out/cache"
export XDG_CACHE_HOME="$out/cache"  # an empty cache: the demo must open its shipped spaces
"$manimo" --log --width 1280 --height 720 --screenshot "$png" >"$out/screenshot.log" 2>"$out/screenshot.err" || {
  echo "manimo --screenshot failed:"; cat "$out/screenshot.err"; exit 1; }
grep -q "^screenshot path=$png\$" "$out/screenshot.log" || { echo "no 'screenshot path=' log line"; cat "$out/screenshot.log"; exit 1; }
# The three demo spaces open prebuilt (assets/demo/spaces, no build at all) and the log says
# when all are there. Wall time depends on the machine's other load, so it is printed, and
# the CPU-independent promise (nothing is built) is what is checked.
n_open=$(grep -c "^open path=.*/demo/spaces/.*\.space\$" "$out/screenshot.log" || true)
[ "$n_open" = 3 ] || { echo "expected 3 prebuilt spaces opened, got $n_open"; cat "$out/screenshot.log"; exit 1; }
! grep -q "^build " "$out/screenshot.log" || { echo "a demo space was built"; cat "$out/screenshot.log"; exit 1; }
grep "^ready spaces=3 seconds=" "$out/screenshot.log" || { echo "no 'ready spaces=3' log line"; cat "$out/screenshot.log"; exit 1; }
# Regions as fractions of the window; see ui/panels/editor.cpp's default layout (plot left, view right).
"$check" "$png" size 1280 720 \
  busy plot 0.03 0.15 0.42 0.55 0.02 \
  busy view 0.48 0.10 0.97 0.70 0.10 \
  hue skeleton 0.46 0.05 0.99 0.75 195 225 0.002
